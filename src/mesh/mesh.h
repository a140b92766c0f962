// A triangle mesh as plain data: what every mesh reader produces and every mesh tool consumes.
// Triangles index into `positions`; they run counter-clockwise seen from outside.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/math.h"

namespace strahl {

struct Mesh {
    std::vector<Vec3> positions;
    /// One per position, as the file gave them (not normalised), or empty: STL has none, and
    /// OBJ normals that do not map one-to-one onto positions are dropped.
    std::vector<Vec3> normals;
    std::vector<std::array<std::int32_t, 3>> triangles;
    /// The file it was read from, for messages; empty for generated meshes.
    std::string source;
};

}  // namespace strahl

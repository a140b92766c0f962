// Joining vertices that sit at exactly the same position. STL stores every corner of every
// triangle, so triangles that meet in space share no vertex index until they are welded, and
// edge-based analysis (src/mesh/mesh_analysis.h) would see every edge as open.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"

namespace strahl {

/// For each position, the index of the first position exactly equal to it (0 and -0 count as
/// equal), numbered as the positions that are kept; `kept` is how many are.
struct WeldMap {
    std::vector<std::int32_t> index;
    std::size_t kept = 0;
};

WeldMap weld_map(const std::vector<Vec3>& positions);

/// Merges every group of exactly equal positions into the first of them and renumbers the
/// triangles; kept vertices keep their order and their normal. Returns how many vertices
/// were removed. Nearly equal positions stay apart: welding with a tolerance would close
/// gaps that are really there.
std::size_t weld_vertices(Mesh& mesh);

}  // namespace strahl

// Polygons become triangle fans: (v0, v1, v2), (v0, v2, v3), ... keeps the polygon's winding and
// is exact for convex polygons, which is what mesh files hold in practice.
#pragma once

#include <cstdint>
#include <span>

#include "mesh/mesh.h"

namespace strahl {

inline void add_fan(Mesh& mesh, std::span<const std::int32_t> corners) {
    for (std::size_t i = 1; i + 1 < corners.size(); ++i)
        mesh.triangles.push_back({corners[0], corners[i], corners[i + 1]});
}

}  // namespace strahl

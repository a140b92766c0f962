// The cheap record a nearest-hit search carries: where along the ray, which primitive, which
// part of it. Shading data (point, normal, material) is computed once, for the winning hit only.
#pragma once

#include <cstdint>

namespace strahl {

/// Which face of a primitive was hit: a cylinder's or cone's side or one of its caps, or one
/// of a box's six faces (at the low or the high end of an axis), so shading can project the
/// point onto that face exactly.
enum class Part : std::uint8_t {
    surface = 0,
    cap_base = 1,
    cap_top = 2,
    face_x_lo = 3,
    face_x_hi = 4,
    face_y_lo = 5,
    face_y_hi = 6,
    face_z_lo = 7,
    face_z_hi = 8,
};

struct Hit {
    double t = 0.0;
    int prim = -1;  ///< index into Scene::primitives; set by the scene-level query
    Part part = Part::surface;
    /// Which element of a compound shape the hit lies on: the leaf of a CSG solid (index into
    /// CsgTree::leaves) or the triangle of a mesh (TriangleMesh); -1 for every other shape.
    std::int32_t element = -1;
};
static_assert(sizeof(Hit) <= 24, "the nearest-hit search copies Hits in its inner loop");

}  // namespace strahl

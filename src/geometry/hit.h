// The cheap record a nearest-hit search carries: where along the ray, which primitive, which
// part of it. Shading data (point, normal, material) is computed once, for the winning hit only.
#pragma once

#include <cstdint>

namespace strahl {

/// Which face of a primitive was hit (a cylinder's side or one of its caps).
enum class Part : std::uint8_t { surface = 0, cap_base = 1, cap_top = 2 };

struct Hit {
    double t = 0.0;
    int prim = -1;  ///< index into Scene::primitives; set by the scene-level query
    Part part = Part::surface;
};

}  // namespace strahl

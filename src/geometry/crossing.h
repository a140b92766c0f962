// Where a whole line crosses the boundary of a solid: the answer to the second question every
// shape answers, used by volume mode, CSG and the ray explainer.
#pragma once

#include <vector>

#include "geometry/hit.h"

namespace strahl {

enum class CrossingKind : std::uint8_t {
    enter,  ///< the line goes from outside to inside
    exit,   ///< from inside to outside
    touch,  ///< grazes the surface without changing sides (a tangent)
};

/// One boundary crossing along the infinite line origin + t·dir. A line that lies inside an
/// unbounded solid (an infinite cylinder along its axis, a half-space parallel to its plane)
/// enters at t = -inf and leaves at t = +inf.
struct Crossing {
    double t = 0.0;
    CrossingKind kind = CrossingKind::touch;
    Part part = Part::surface;
    std::int16_t leaf = -1;  ///< the CSG leaf it lies on, as Hit::leaf (here to keep 16 bytes)
    int prim = -1;           ///< set by the scene-level query
};
static_assert(sizeof(Crossing) <= 16, "volume mode sorts millions of crossings");

/// Crossings are appended to a caller-owned list, so tight loops reuse one allocation.
/// Each shape appends its own crossings in increasing t.
using CrossingList = std::vector<Crossing>;

const char* to_string(CrossingKind kind);

}  // namespace strahl

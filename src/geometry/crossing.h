// Where a whole line crosses the boundary of a solid: the answer to the second question every
// shape answers, used by volume mode, CSG and the ray explainer.
#pragma once

#include <algorithm>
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
    std::int32_t element = -1;  ///< the CSG leaf or mesh triangle it lies on, as Hit::element
    int prim = -1;              ///< set by the scene-level query
    /// A mesh triangle met exactly on its edge or corner, which the triangles sharing it report
    /// too: one crossing told several times (geometry/triangle_mesh.cpp merges them).
    bool on_border = false;
};
static_assert(sizeof(Crossing) <= 24, "volume mode sorts millions of crossings");

/// Crossings are appended to a caller-owned list, so tight loops reuse one allocation.
/// Each shape appends its own crossings in increasing t.
using CrossingList = std::vector<Crossing>;

const char* to_string(CrossingKind kind);

/// Sorts crossings by `before`, keeping the order of ties. Lists of a few crossings are the rule
/// (volume mode sorts millions of them): insertion sort, stable and allocation-free, beats
/// std::stable_sort's buffer there.
template <class Before>
void stable_sort_crossings(CrossingList& list, Before before) {
    if (list.size() > 64) {
        std::stable_sort(list.begin(), list.end(), before);
        return;
    }
    for (size_t i = 1; i < list.size(); ++i) {
        Crossing c = list[i];
        size_t j = i;
        for (; j > 0 && before(c, list[j - 1]); --j) list[j] = list[j - 1];
        list[j] = c;
    }
}

}  // namespace strahl

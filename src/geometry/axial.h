// What cylinders and cones share: a point's place along their axis, their end caps, and the
// outward direction across the axis.
#pragma once

#include <cmath>
#include <optional>

#include "core/math.h"
#include "geometry/hit.h"
#include "geometry/on_surface.h"

namespace strahl {

/// A point of a solid of revolution around the axis from `base` (unit `axis`, `height` long),
/// split into its height along the axis and its unit direction away from the axis.
struct AxialPoint {
    double h;
    Vec3 out;  ///< unit, across the axis; any perpendicular for a point on the axis
};

inline AxialPoint axial_point(const Vec3& base, const Vec3& axis, const Vec3& p) {
    Vec3 o = p - base;
    double h = glm::dot(o, axis);
    Vec3 radial = o - h * axis;
    double len = glm::length(radial);
    if (len > 0.0) return {h, radial / len};
    // On the axis: only the apex of a cone or a degenerate cylinder gets here.
    Vec3 other = std::abs(axis.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    return {h, glm::normalize(glm::cross(axis, other))};
}

/// For a hit on a cap: the point moved exactly onto the cap's plane and the cap's outward
/// normal (-axis at the base, +axis at the top); nothing for Part::surface.
inline std::optional<OnSurface> cap_surface(const Vec3& base, const Vec3& axis, double height,
                                            const Vec3& p, Part part) {
    if (part == Part::surface) return std::nullopt;
    double h = glm::dot(p - base, axis);
    bool top = part == Part::cap_top;
    OnSurface at;
    at.normal = top ? axis : -axis;
    at.point = p - (top ? h - height : h) * axis;
    return at;
}

}  // namespace strahl

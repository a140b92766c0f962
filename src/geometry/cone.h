// Cone frustum around the axis from `base` to `top`, with a radius at each end (one of them may
// be 0: a pointed cone). Capped, it is a closed convex solid; open, the slanted side alone (NFF's
// `c`, a surface).
#pragma once

#include <optional>

#include "core/bounds.h"
#include "core/range.h"
#include "core/ray.h"
#include "geometry/crossing.h"
#include "geometry/on_surface.h"

namespace strahl {

struct Cone {
    Vec3 base{0.0};
    Vec3 top{0.0, 0.0, 1.0};
    double base_radius = 1.0;
    double top_radius = 0.0;
    bool capped = true;
    // Derived by make_cone(), kept because every query needs them.
    Vec3 axis{0.0, 0.0, 1.0};  ///< unit vector from base to top
    double height = 1.0;
    double slope = -1.0;  ///< change of radius per unit of height
};

/// Requires base != top, radii >= 0 and not both 0 (the scene readers check).
Cone make_cone(const Vec3& base, double base_radius, const Vec3& top, double top_radius,
               bool capped);

std::optional<Hit> first_hit(const Cone& c, const Ray& ray, Range range);
void crossings(const Cone& c, const Ray& line, CrossingList& out);
OnSurface surface_at(const Cone& c, const Vec3& p, Part part);
Bounds bounds(const Cone& c);

}  // namespace strahl

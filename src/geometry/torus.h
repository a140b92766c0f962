// Torus: a tube of radius `minor` around a circle of radius `major` about the axis through
// `center`. A ring torus only (major > minor > 0), so it has a hole; a closed solid.
#pragma once

#include <optional>

#include "core/bounds.h"
#include "core/range.h"
#include "core/ray.h"
#include "geometry/crossing.h"
#include "geometry/on_surface.h"

namespace strahl {

struct Torus {
    Vec3 center{0.0};
    Vec3 axis{0.0, 1.0, 0.0};  ///< unit length (the builder normalises it)
    double major = 1.0;        ///< R: from the centre to the middle of the tube
    double minor = 0.25;       ///< r: the tube's radius, 0 < r < R
};

std::optional<Hit> first_hit(const Torus& t, const Ray& ray, Range range);
/// Up to four crossings: the roots in pairs, enter then exit; a double root is a touch.
void crossings(const Torus& t, const Ray& line, CrossingList& out);
/// The point moved onto the surface, and the outward normal there (the direction of the
/// implicit function's gradient, taken from the middle of the tube).
OnSurface surface_at(const Torus& t, const Vec3& p, Part part);
Bounds bounds(const Torus& t);

}  // namespace strahl

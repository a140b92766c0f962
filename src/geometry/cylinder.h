// Cylinder around the axis from `base` to `top`: capped (a closed solid, the default), open (the
// tube alone, a surface) or infinite (the whole axis line, no caps; an unbounded solid).
#pragma once

#include <optional>

#include "core/bounds.h"
#include "core/range.h"
#include "core/ray.h"
#include "geometry/crossing.h"
#include "geometry/on_surface.h"

namespace strahl {

enum class CylinderKind : std::uint8_t { capped, open, infinite };

struct Cylinder {
    Vec3 base{0.0};
    Vec3 top{0.0, 0.0, 1.0};
    double radius = 1.0;
    CylinderKind kind = CylinderKind::capped;
    // Derived from base and top by make_cylinder(), kept because every query needs them.
    Vec3 axis{0.0, 0.0, 1.0};  ///< unit vector from base to top
    double height = 1.0;       ///< |top - base|
};

/// Requires base != top and radius > 0 (the scene builder checks both).
Cylinder make_cylinder(const Vec3& base, const Vec3& top, double radius, CylinderKind kind);

std::optional<Hit> first_hit(const Cylinder& c, const Ray& ray, Range range);
void crossings(const Cylinder& c, const Ray& line, CrossingList& out);
OnSurface surface_at(const Cylinder& c, const Vec3& p, Part part);
/// For CylinderKind::infinite: infinite but along the world axes its axis does not move on.
Bounds bounds(const Cylinder& c);
/// The box of the part of a finite cylinder between heights h_lo and h_hi along its axis
/// (0 <= h_lo < h_hi <= height): a piece of it, for the BVH.
Bounds bounds_between(const Cylinder& c, double h_lo, double h_hi);

const char* to_string(CylinderKind kind);

}  // namespace strahl

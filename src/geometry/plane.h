// Plane through a point with a normal. As a solid it is the half-space behind the normal,
// {x : (x - point)·normal <= 0}; it is unbounded, so volume mode leaves it out.
#pragma once

#include <optional>

#include "core/bounds.h"
#include "core/range.h"
#include "core/ray.h"
#include "geometry/crossing.h"
#include "geometry/on_surface.h"

namespace strahl {

struct Plane {
    Vec3 point{0.0};
    Vec3 normal{0.0, 1.0, 0.0};  ///< unit length (the builder normalises it)
};

std::optional<Hit> first_hit(const Plane& pl, const Ray& ray, Range range);
void crossings(const Plane& pl, const Ray& line, CrossingList& out);
OnSurface surface_at(const Plane& pl, const Vec3& p, Part part);
/// The half-space's box: infinite, but for one finite side where the normal is along an axis.
Bounds bounds(const Plane& pl);

}  // namespace strahl

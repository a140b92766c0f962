// Sphere: centre and radius. A closed solid.
#pragma once

#include <optional>

#include "core/bounds.h"
#include "core/range.h"
#include "core/ray.h"
#include "geometry/crossing.h"
#include "geometry/on_surface.h"

namespace strahl {

struct Sphere {
    Vec3 center{0.0};
    double radius = 1.0;
};

std::optional<Hit> first_hit(const Sphere& s, const Ray& ray, Range range);
void crossings(const Sphere& s, const Ray& line, CrossingList& out);
/// The hit point moved exactly onto the surface, and the outward unit normal there.
OnSurface surface_at(const Sphere& s, const Vec3& p, Part part);
Bounds bounds(const Sphere& s);

}  // namespace strahl

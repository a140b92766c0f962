// Box: the axis-aligned solid between the corners `lo` and `hi` (the scene format's `min` and
// `max`). A closed convex solid; each face is its own Part.
#pragma once

#include <optional>

#include "core/bounds.h"
#include "core/range.h"
#include "core/ray.h"
#include "geometry/crossing.h"
#include "geometry/on_surface.h"

namespace strahl {

struct Box {
    Vec3 lo{0.0};
    Vec3 hi{1.0};  ///< above lo on every axis (the scene builder checks)
};

/// The face at the low or high end of axis 0, 1 or 2 (Part::face_x_lo ... Part::face_z_hi).
Part box_face(int axis, bool high);

std::optional<Hit> first_hit(const Box& b, const Ray& ray, Range range);
void crossings(const Box& b, const Ray& line, CrossingList& out);
/// The point moved onto the face `part` names (the nearest face for Part::surface), and that
/// face's outward normal.
OnSurface surface_at(const Box& b, const Vec3& p, Part part);
Bounds bounds(const Box& b);

}  // namespace strahl

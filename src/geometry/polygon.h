// Planar polygon with any number of vertices, convex or concave (NFF's `p`). A surface: its
// crossings are entering or exiting by the side of its normal, which follows the vertex order
// (counter-clockwise seen from the front, the right-hand rule).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "core/bounds.h"
#include "core/range.h"
#include "core/ray.h"
#include "geometry/crossing.h"
#include "geometry/on_surface.h"

namespace strahl {

struct Polygon {
    std::vector<Vec3> vertices;
    // Derived by make_polygon(), kept because every query needs them.
    Vec3 normal{0.0, 0.0, 1.0};   ///< unit, by Newell's method (right for concave outlines too)
    int drop_axis = 2;            ///< the axis dropped to test inside/outside in 2D
    std::vector<Vec2> projected;  ///< the vertices without drop_axis
};

/// Requires at least 3 vertices spanning a non-zero area (see polygon_area()).
Polygon make_polygon(std::vector<Vec3> vertices);
/// The area of the outline's projection along its Newell normal (0: degenerate).
double polygon_area(const std::vector<Vec3>& vertices);
/// The outline cut into n − 2 triangles along its own diagonals (ear clipping, in the plane of
/// its Newell normal), so that a concave outline is covered exactly: index triples into
/// `vertices`, each in the outline's order (so facing its way). What is left of an outline
/// with no ear (degenerate, or crossing itself) is fanned.
std::vector<std::array<int, 3>> triangulate(const std::vector<Vec3>& vertices);

std::optional<Hit> first_hit(const Polygon& poly, const Ray& ray, Range range);
void crossings(const Polygon& poly, const Ray& line, CrossingList& out);
OnSurface surface_at(const Polygon& poly, const Vec3& p, Part part);
Bounds bounds(const Polygon& poly);

}  // namespace strahl

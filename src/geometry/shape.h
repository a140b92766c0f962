// The closed set of primitives as a std::variant, and the two questions every shape answers,
// dispatched with std::visit: a shape added to the variant and missed here does not compile.
#pragma once

#include <variant>

#include "geometry/box.h"
#include "geometry/cone.h"
#include "geometry/cylinder.h"
#include "geometry/plane.h"
#include "geometry/polygon.h"
#include "geometry/sphere.h"
#include "geometry/torus.h"
#include "geometry/triangle.h"

namespace strahl {

using Shape = std::variant<Sphere, Cylinder, Cone, Plane, Triangle, Polygon, Box, Torus>;

/// Nearest hit with t strictly inside `range` (rendering). Touches are not hits.
inline std::optional<Hit> first_hit(const Shape& shape, const Ray& ray, Range range) {
    return std::visit([&](const auto& s) { return first_hit(s, ray, range); }, shape);
}

/// Every crossing of the whole line, in increasing t (volume mode, CSG, the ray explainer).
inline void crossings(const Shape& shape, const Ray& line, CrossingList& out) {
    std::visit([&](const auto& s) { crossings(s, line, out); }, shape);
}

/// The point moved onto the surface, and the outward unit normal there.
inline void surface_at(const Shape& shape, const Vec3& p, Part part, Vec3& point, Vec3& normal) {
    std::visit([&](const auto& s) { surface_at(s, p, part, point, normal); }, shape);
}

inline Bounds bounds(const Shape& shape) {
    return std::visit([](const auto& s) { return bounds(s); }, shape);
}

/// Whether the shape encloses a volume (a solid with an inside), as opposed to a bare surface.
bool is_solid(const Shape& shape);
/// The normal to shade with at a surface point: the outward normal, or for a triangle with
/// vertex normals the interpolated one.
Vec3 shading_normal(const Shape& shape, const Vec3& point, const Vec3& normal);
/// The shape's keyword in the scene format ("sphere", "cylinder", "plane", ...).
const char* shape_name(const Shape& shape);

}  // namespace strahl

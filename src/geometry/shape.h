// The closed set of shapes as a std::variant (declared in shape_fwd.h), and the questions every
// shape answers, dispatched with std::visit: a shape added to the variant and missed here does
// not compile.
#pragma once

#include <type_traits>
#include <variant>

#include "geometry/box.h"
#include "geometry/cone.h"
#include "geometry/csg.h"
#include "geometry/cylinder.h"
#include "geometry/plane.h"
#include "geometry/polygon.h"
#include "geometry/shape_fwd.h"
#include "geometry/sphere.h"
#include "geometry/torus.h"
#include "geometry/transformed.h"
#include "geometry/triangle.h"
#include "geometry/triangle_mesh.h"

namespace strahl {

/// Nearest hit with t strictly inside `range` (rendering). Touches are not hits.
inline std::optional<Hit> first_hit(const Shape& shape, const Ray& ray, Range range) {
    return std::visit([&](const auto& s) { return first_hit(s, ray, range); }, shape);
}

/// Every crossing of the whole line, in increasing t (volume mode, CSG, the ray explainer).
inline void crossings(const Shape& shape, const Ray& line, CrossingList& out) {
    std::visit([&](const auto& s) { crossings(s, line, out); }, shape);
}

/// The point moved onto the surface, and the outward unit normal there. `element` is the hit's
/// or crossing's Hit::element: the CSG leaf or mesh triangle it lies on (other shapes ignore
/// it).
inline OnSurface surface_at(const Shape& shape, const Vec3& p, Part part, int element) {
    return std::visit(
        [&](const auto& s) {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, Csg> || std::is_same_v<T, Transformed> ||
                          std::is_same_v<T, TriangleMesh>)
                return surface_at(s, p, part, element);
            else
                return surface_at(s, p, part);
        },
        shape);
}

/// The same without an element: exact for every shape but CSG and meshes, where the nearest
/// leaf or triangle is taken.
inline OnSurface surface_at(const Shape& shape, const Vec3& p, Part part) {
    return surface_at(shape, p, part, -1);
}

inline Bounds bounds(const Shape& shape) {
    return std::visit([](const auto& s) { return bounds(s); }, shape);
}

/// Whether the shape encloses a volume (a solid with an inside), as opposed to a bare surface.
bool is_solid(const Shape& shape);
/// Whether it is a bare oriented surface (triangle, mesh, polygon, moved or not): not a solid,
/// but surfaces like it may close around a volume, which the winding of their crossings finds.
bool is_bare_surface(const Shape& shape);
/// The normal to shade with at a surface point: the outward normal, or for a triangle with
/// vertex normals (alone or in a mesh: `element` as in surface_at) the interpolated one.
Vec3 shading_normal(const Shape& shape, const Vec3& point, const Vec3& normal, int element = -1);
/// The shape's keyword in the scene format ("sphere", "cylinder", "plane", "union", ...); a
/// transformed shape has the name of the primitive it places.
const char* shape_name(const Shape& shape);
/// The shape a Transformed places, or the shape itself.
const Shape& untransformed(const Shape& shape);

}  // namespace strahl

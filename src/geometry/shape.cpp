// Properties of the shape set that are not intersection queries.
#include "geometry/shape.h"

namespace strahl {

// The BVH keeps shapes in an array: the composite shapes must not make the variant bigger.
static_assert(sizeof(Transformed) <= sizeof(Cone) && sizeof(Csg) <= sizeof(Cone) &&
              sizeof(TriangleMesh) <= sizeof(Cone));

namespace {
template <class... Fs>
struct Overloaded : Fs... {
    using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;
}  // namespace

bool is_solid(const Shape& shape) {
    return std::visit(Overloaded{
                          [](const Sphere&) { return true; },
                          [](const Cylinder& c) { return c.kind != CylinderKind::open; },
                          [](const Cone& c) { return c.capped; },
                          [](const Plane&) { return true; },
                          [](const Triangle&) { return false; },
                          [](const TriangleMesh&) { return false; },
                          [](const Polygon&) { return false; },
                          [](const Box&) { return true; },
                          [](const Torus&) { return true; },
                          [](const Transformed& t) { return is_solid(*t.shape); },
                          [](const Csg&) { return true; },
                      },
                      shape);
}

bool is_bare_surface(const Shape& shape) {
    const Shape& s = untransformed(shape);
    return std::holds_alternative<Triangle>(s) || std::holds_alternative<TriangleMesh>(s) ||
           std::holds_alternative<Polygon>(s);
}

Vec3 shading_normal(const Shape& shape, const Vec3& point, const Vec3& normal, int element) {
    if (const auto* mesh = std::get_if<TriangleMesh>(&shape);
        mesh && !mesh->geometry->normals.empty()) {
        Vec3 n = strahl::shading_normal(*mesh, point, element);
        return glm::dot(n, normal) < 0.0 ? -n : n;
    }
    const auto* placed = std::get_if<Transformed>(&shape);
    const Shape& local = placed ? *placed->shape : shape;
    if (const auto* tri = std::get_if<Triangle>(&local); tri && tri->has_normals) {
        Vec3 n = placed
                     ? glm::normalize(glm::transpose(placed->to_local.linear) *
                                      strahl::shading_normal(*tri, placed->to_local.point(point)))
                     : strahl::shading_normal(*tri, point);
        // Keep the interpolated normal on the geometric normal's side.
        return glm::dot(n, normal) < 0.0 ? -n : n;
    }
    return normal;
}

const char* shape_name(const Shape& shape) {
    return std::visit(Overloaded{
                          [](const Sphere&) { return "sphere"; },
                          [](const Cylinder&) { return "cylinder"; },
                          [](const Cone&) { return "cone"; },
                          [](const Plane&) { return "plane"; },
                          [](const Triangle&) { return "triangle"; },
                          [](const TriangleMesh&) { return "mesh"; },
                          [](const Polygon&) { return "polygon"; },
                          [](const Box&) { return "box"; },
                          [](const Torus&) { return "torus"; },
                          [](const Transformed& t) { return shape_name(*t.shape); },
                          [](const Csg& c) { return to_string(c.tree->nodes[0].op); },
                      },
                      shape);
}

const Shape& untransformed(const Shape& shape) {
    const auto* placed = std::get_if<Transformed>(&shape);
    return placed ? *placed->shape : shape;
}

const char* to_string(CrossingKind kind) {
    switch (kind) {
        case CrossingKind::enter: return "enter";
        case CrossingKind::exit: return "exit";
        case CrossingKind::touch: return "touch";
    }
    return "?";
}

}  // namespace strahl

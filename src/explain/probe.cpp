// Each shape's implicit equation, in the coordinates it is defined in, signed as the quadrics
// are: F < 0 inside, F > 0 outside (so a base cap is -z = 0). Probes are built whole
// (aggregate initialisation), never by assigning string literals to their fields: GCC 12's
// -Wrestrict misreads such assignments after inlining (GCC bug 105329).
#include "explain/probe.h"

#include <fmt/core.h>

#include <cmath>

#include "explain/number_text.h"
#include "geometry/shape.h"

namespace strahl {

namespace {

template <class... Fs>
struct Overloaded : Fs... {
    using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

std::string num(double v) {
    return number_text(v);
}

std::string vec(const Vec3& v) {
    return vector_text(v);
}

/// Coordinates with the origin at `origin` and z along the unit `axis`. x is the world's x (or,
/// for an axis near x, y) made perpendicular to the axis, so a shape around the world's z axis
/// keeps the world's coordinates exactly.
struct AxisFrame {
    Vec3 origin, x, y, z;

    Vec3 local(const Vec3& p) const {
        Vec3 o = p - origin;
        return {glm::dot(o, x), glm::dot(o, y), glm::dot(o, z)};
    }
};

AxisFrame axis_frame(const Vec3& origin, const Vec3& axis) {
    Vec3 pick = std::abs(axis.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    Vec3 x = glm::normalize(pick - glm::dot(pick, axis) * axis);
    return {origin, x, glm::cross(axis, x), axis};
}

std::string axis_text(const char* origin_name, const AxisFrame& f) {
    return fmt::format("origin at the {} {}, z along the axis {}", origin_name, vec(f.origin),
                       vec(f.z));
}

/// A plane n·(p - p0) = 0 in world coordinates: faces, triangles, polygons, planes.
Probe plane_probe(const Vec3& normal, const Vec3& on_plane, const Vec3& p, std::string what) {
    return {"n.(p - p0)",
            fmt::format("n = {}, p0 = {}", vec(normal), vec(on_plane)),
            std::move(what),
            p,
            glm::dot(normal, p - on_plane),
            glm::length(normal)};
}

/// A cap of a cylinder or cone: the plane z = 0 (base) or z = h (top) in its axis frame.
Probe cap_probe(const AxisFrame& f, Part part, double height, const Vec3& p) {
    Vec3 q = f.local(p);
    if (part == Part::cap_base) return {"-z", "the base cap", axis_text("base", f), q, -q.z, 1.0};
    return {"z - h",
            fmt::format("h = {}, the top cap", num(height)),
            axis_text("base", f),
            q,
            q.z - height,
            1.0};
}

Probe triangle_probe(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p, std::string what) {
    Vec3 n = glm::cross(b - a, c - a);
    double len = glm::length(n);
    return plane_probe(len > 0.0 ? n / len : n, a, p, std::move(what));
}

Probe box_probe(const Box& b, Part part, const Vec3& p) {
    // Part::face_x_lo .. face_z_hi name the face; a box's crossing always carries its face.
    int k =
        part >= Part::face_x_lo ? static_cast<int>(part) - static_cast<int>(Part::face_x_lo) : 0;
    int axis = k / 2;
    bool high = (k % 2) == 1;
    const char* name = axis == 0 ? "x" : axis == 1 ? "y" : "z";
    const char* end = high ? "_max" : "_min";
    double bound = high ? b.hi[axis] : b.lo[axis];
    return {high ? fmt::format("{} - {}{}", name, name, end)
                 : fmt::format("{}{} - {}", name, end, name),
            fmt::format("{}{} = {}", name, end, num(bound)),
            "world coordinates",
            p,
            high ? p[axis] - bound : bound - p[axis],
            1.0};
}

}  // namespace

Probe probe(const Shape& shape, Part part, int element, const Vec3& point) {
    return std::visit(
        Overloaded{
            [&](const Sphere& s) -> Probe {
                Vec3 q = point - s.center;
                return {"x^2 + y^2 + z^2 - r^2",
                        fmt::format("r = {}", num(s.radius)),
                        fmt::format("origin at the centre {}", vec(s.center)),
                        q,
                        glm::dot(q, q) - s.radius * s.radius,
                        2.0 * glm::length(q)};
            },
            [&](const Cylinder& c) -> Probe {
                AxisFrame f = axis_frame(c.base, c.axis);
                if (part != Part::surface) return cap_probe(f, part, c.height, point);
                Vec3 q = f.local(point);
                return {"x^2 + y^2 - r^2",
                        fmt::format("r = {}", num(c.radius)),
                        axis_text("base", f),
                        q,
                        q.x * q.x + q.y * q.y - c.radius * c.radius,
                        2.0 * std::hypot(q.x, q.y)};
            },
            [&](const Cone& c) -> Probe {
                AxisFrame f = axis_frame(c.base, c.axis);
                if (part != Part::surface) return cap_probe(f, part, c.height, point);
                Vec3 q = f.local(point);
                double rz = c.base_radius + c.slope * q.z;  // the radius at the point's height
                return {"x^2 + y^2 - (r0 + s z)^2",
                        fmt::format("r0 = {}, s = {} (the radius's change per unit of z)",
                                    num(c.base_radius), num(c.slope)),
                        axis_text("base", f),
                        q,
                        q.x * q.x + q.y * q.y - rz * rz,
                        2.0 * glm::length(Vec3{q.x, q.y, -c.slope * rz})};
            },
            [&](const Torus& t) -> Probe {
                AxisFrame f = axis_frame(t.center, t.axis);
                Vec3 q = f.local(point);
                double big = t.major * t.major;
                double s = glm::dot(q, q) + big - t.minor * t.minor;
                return {"(x^2 + y^2 + z^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + y^2)",
                        fmt::format("R = {}, r = {}", num(t.major), num(t.minor)),
                        axis_text("centre", f),
                        q,
                        s * s - 4.0 * big * (q.x * q.x + q.y * q.y),
                        glm::length(4.0 * s * q - 8.0 * big * Vec3{q.x, q.y, 0.0})};
            },
            [&](const Plane& pl) {
                return plane_probe(pl.normal, pl.point, point, "world coordinates");
            },
            [&](const Box& b) { return box_probe(b, part, point); },
            [&](const Triangle& t) {
                return triangle_probe(t.v0, t.v1, t.v2, point, "world coordinates");
            },
            [&](const TriangleMesh& m) {
                const MeshGeometry& g = *m.geometry;
                size_t i = element >= 0 && static_cast<size_t>(element) < g.corners.size()
                               ? static_cast<size_t>(element)
                               : 0;
                int input = 1 + (g.input_index.empty() ? static_cast<int>(i) : g.input_index[i]);
                return triangle_probe(
                    g.corners[i][0], g.corners[i][1], g.corners[i][2], point,
                    fmt::format("world coordinates; the plane of triangle {} of the mesh's file",
                                input));
            },
            [&](const Polygon& pg) {
                return plane_probe(pg.normal, pg.vertices[0], point, "world coordinates");
            },
            [&](const Transformed& t) {
                Probe r = probe(*t.shape, part, element, t.to_local.point(point));
                r.frame = fmt::format("the shape's own space, before its transform; {}", r.frame);
                return r;
            },
            [&](const Csg& c) {
                const CsgTree& tree = *c.tree;
                size_t leaf = element >= 0 && static_cast<size_t>(element) < tree.leaves.size()
                                  ? static_cast<size_t>(element)
                                  : 0;
                Probe r = probe(tree.leaves[leaf], part, -1, point);
                r.frame = fmt::format("{} {} of the {}; {}", shape_name(tree.leaves[leaf]),
                                      leaf + 1, to_string(tree.nodes[0].op), r.frame);
                return r;
            },
        },
        shape);
}

}  // namespace strahl

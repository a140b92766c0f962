// Shape blocks to shapes: each primitive's parameters with their ranges and cross-checks, the
// transform steps in the order written, and CSG blocks with the shapes inside them.
#include "scene/shape_reader.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "core/numeric.h"

namespace strahl {

namespace {

Sphere read_sphere(BlockReader& r) {
    Sphere s;
    s.center = r.vec3("center");
    s.radius = r.number("radius", s.radius, greater_than(0.0));
    return s;
}

Cylinder read_cylinder(BlockReader& r) {
    Vec3 base = r.vec3("base");
    Vec3 top = r.vec3("top");
    double radius = r.number("radius", 1.0, greater_than(0.0));
    bool open = r.flag("open");
    bool infinite = r.flag("infinite");
    if (open && infinite) {
        SourceLoc a = r.loc("open"), b = r.loc("infinite");
        bool open_first = a.line < b.line || (a.line == b.line && a.col < b.col);
        throw InputError(open_first ? b : a,
                         "'open' and 'infinite' cannot both be given: a cylinder is capped "
                         "(the default), open or infinite");
    }
    if (!(glm::length(top - base) > 0.0)) {
        throw InputError(r.loc("top"),
                         "'base' and 'top' are the same point, so the cylinder has no axis");
    }
    CylinderKind kind = open       ? CylinderKind::open
                        : infinite ? CylinderKind::infinite
                                   : CylinderKind::capped;
    return make_cylinder(base, top, radius, kind);
}

Plane read_plane(BlockReader& r) {
    Plane pl;
    pl.point = r.vec3("point");
    std::optional<Vec3> n = unit(r.vec3("normal"));
    if (!n) throw InputError(r.loc("normal"), "'normal' must not be zero");
    pl.normal = *n;
    return pl;
}

Cone read_cone(BlockReader& r) {
    Vec3 base = r.vec3("base");
    Vec3 top = r.vec3("top");
    double base_radius = r.number("base_radius", 1.0, at_least(0.0));
    double top_radius = r.number("top_radius", 0.0, at_least(0.0));
    bool open = r.flag("open");
    if (base_radius == 0.0 && top_radius == 0.0)
        throw InputError(r.loc("top_radius"), "'base_radius' and 'top_radius' cannot both be 0");
    if (!(glm::length(top - base) > 0.0))
        throw InputError(r.loc("top"),
                         "'base' and 'top' are the same point, so the cone has no axis");
    return make_cone(base, base_radius, top, top_radius, !open);
}

Box read_box(BlockReader& r) {
    Box b;
    b.lo = r.vec3("min");
    b.hi = r.vec3("max");
    for (int k = 0; k < 3; ++k) {
        if (!(b.lo[k] < b.hi[k])) {
            throw InputError(r.loc("max"), "'max' must be greater than 'min' on every axis, but " +
                                               std::string(1, "xyz"[k]) + " goes from " +
                                               format_number(b.lo[k]) + " to " +
                                               format_number(b.hi[k]));
        }
    }
    return b;
}

Torus read_torus(BlockReader& r) {
    Torus t;
    t.center = r.vec3("center");
    std::optional<Vec3> axis = unit(r.vec3("axis", t.axis));
    if (!axis) throw InputError(r.loc("axis"), "'axis' must not be zero");
    t.axis = *axis;
    t.major = r.number("major", t.major, greater_than(0.0));
    t.minor = r.number("minor", t.minor, greater_than(0.0));
    // Only a ring torus has an inside that one quartic describes: with minor >= major the
    // tube passes through the axis and the surface folds into itself (horn, spindle).
    if (!(t.minor < t.major)) {
        throw InputError(r.loc("minor"), "'minor' (" + format_number(t.minor) +
                                             ") must be less than 'major' (" +
                                             format_number(t.major) +
                                             "): horn and spindle tori, whose tube reaches the "
                                             "axis, are not supported");
    }
    return t;
}

Triangle read_triangle(BlockReader& r) {
    Triangle t;
    t.v0 = r.vec3("a");
    t.v1 = r.vec3("b");
    t.v2 = r.vec3("c");
    if (!(double_area(t) > 0.0))
        throw InputError(r.loc("c"), "the triangle's corners lie on one line, so it has no area");
    int given = r.has("normal_a") + r.has("normal_b") + r.has("normal_c");
    if (given == 0) return t;
    if (given != 3) {
        const char* missing = !r.has("normal_a")   ? "normal_a"
                              : !r.has("normal_b") ? "normal_b"
                                                   : "normal_c";
        throw InputError(r.block().loc, std::string("vertex normals need all three of normal_a, "
                                                    "normal_b and normal_c; '") +
                                            missing + "' is missing");
    }
    Vec3* normals[3] = {&t.n0, &t.n1, &t.n2};
    const char* names[3] = {"normal_a", "normal_b", "normal_c"};
    for (int k = 0; k < 3; ++k) {
        std::optional<Vec3> n = unit(r.vec3(names[k]));
        if (!n) throw InputError(r.loc(names[k]), quote(names[k]) + " must not be zero");
        *normals[k] = *n;
    }
    t.has_normals = true;
    return t;
}

Polygon read_polygon(BlockReader& r) {
    std::vector<Vec3> v = r.points("vertices");
    double size = 0.0;
    for (const Vec3& p : v) size = std::max(size, glm::length(p - v[0]));
    if (!(polygon_area(v) > kDegenerateRel * size * size))
        throw InputError(r.loc("vertices"), "the polygon has no area (its vertices lie on a line)");
    Polygon poly = make_polygon(std::move(v));
    // The vertices must lie in one plane: the intersection test uses the plane of the outline.
    for (size_t k = 0; k < poly.vertices.size(); ++k) {
        double off = std::abs(glm::dot(poly.vertices[k] - poly.vertices[0], poly.normal));
        if (off > kPlanarRel * size) {
            char distance[32];
            std::snprintf(distance, sizeof distance, "%.3g", off);
            throw InputError(r.loc("vertices"),
                             "the polygon's vertices are not in one plane: vertex " +
                                 std::to_string(k + 1) + " lies " + distance +
                                 " off the plane through the outline");
        }
    }
    return poly;
}

std::optional<CsgOp> csg_op(std::string_view name) {
    if (name == "union") return CsgOp::unite;
    if (name == "intersection") return CsgOp::intersect;
    if (name == "difference") return CsgOp::subtract;
    return std::nullopt;
}

/// "an open cylinder", "a triangle": what a shape that is not a solid is, for messages.
std::string surface_kind(const Shape& shape) {
    std::string name = shape_name(shape);
    const Shape& s = untransformed(shape);
    if (std::holds_alternative<Cylinder>(s) || std::holds_alternative<Cone>(s))
        return "an open " + name;
    return "a " + name;
}

size_t leaf_count(const Shape& shape) {
    const auto* csg = std::get_if<Csg>(&untransformed(shape));
    return csg ? csg->tree->leaves.size() : 1;
}

Csg read_csg(BlockReader& r, CsgOp op) {
    const syntax::Block& block = r.block();
    const std::string where = (op == CsgOp::intersect ? "an " : "a ") + block.name;
    std::vector<Shape> children;
    size_t leaves = 0;
    for (const syntax::Block* b : r.shapes()) {
        if (b->label) {
            throw InputError(b->label->loc, "a shape inside " + where +
                                                " takes no label: the whole solid is one "
                                                "primitive; label its outermost block");
        }
        BlockReader child(*b, schema(b->name));
        if (child.has("material")) {
            throw InputError(child.loc("material"),
                             "'material' has no effect on a shape inside " + where +
                                 ": the whole solid has one material, given on its outermost "
                                 "block");
        }
        Shape shape = read_shape(child);
        child.finish();
        if (!is_solid(shape)) {
            throw InputError(b->loc, surface_kind(shape) +
                                         " is a surface, not a solid, so it cannot be part of " +
                                         where);
        }
        leaves += leaf_count(shape);
        children.push_back(std::move(shape));
    }
    if (children.empty()) {
        throw InputError(block.loc, quote(block.name) +
                                        " is empty: put the solids to combine inside it, e.g. " +
                                        block.name + " { sphere { ... } box { ... } }");
    }
    if (op == CsgOp::subtract && children.size() < 2) {
        throw InputError(block.loc,
                         "a difference needs at least two solids: the first, and what to cut "
                         "out of it");
    }
    if (leaves > static_cast<size_t>(kMaxCsgLeaves)) {
        throw InputError(block.loc, "a CSG solid may hold at most " +
                                        std::to_string(kMaxCsgLeaves) + " shapes, this one has " +
                                        std::to_string(leaves));
    }
    return make_csg(op, children);
}

Shape read_primitive(BlockReader& r) {
    const std::string& name = r.block().name;
    if (name == "sphere") return read_sphere(r);
    if (name == "cylinder") return read_cylinder(r);
    if (name == "cone") return read_cone(r);
    if (name == "triangle") return read_triangle(r);
    if (name == "polygon") return read_polygon(r);
    if (name == "box") return read_box(r);
    if (name == "torus") return read_torus(r);
    return read_plane(r);
}

/// max over rows of the sum of |entries|: the matrix norm that makes ‖A‖·‖A⁻¹‖ the exact ratio
/// of the greatest to the least factor of a scale along the axes (within 3 of the ratio of
/// singular values for any matrix).
double max_row_sum(const Mat3& m) {
    double largest = 0.0;
    for (int row = 0; row < 3; ++row)
        largest =
            std::max(largest, std::abs(m[0][row]) + std::abs(m[1][row]) + std::abs(m[2][row]));
    return largest;
}

}  // namespace

/// The transform steps in the order written, composed into one map (nothing if there are none).
std::optional<Affine> read_transform(BlockReader& r) {
    static constexpr std::string_view kSteps[] = {"translate", "rotate", "scale"};
    std::vector<const syntax::Param*> steps = r.in_order(kSteps);
    if (steps.empty()) return std::nullopt;
    Affine to_world;
    for (const syntax::Param* p : steps) {
        const std::vector<syntax::Value>& v = p->values;
        if (p->name == "translate") {
            to_world = translation(Vec3{v[0].number, v[1].number, v[2].number}) * to_world;
        } else if (p->name == "rotate") {
            std::optional<Vec3> axis = unit(Vec3{v[0].number, v[1].number, v[2].number});
            if (!axis) {
                throw InputError(v[0].loc,
                                 "the axis of 'rotate' must not be zero: rotate x y z degrees");
            }
            to_world = rotation(*axis, v[3].number) * to_world;
        } else {
            for (const syntax::Value& factor : v) {
                if (factor.number == 0.0) {
                    throw InputError(factor.loc,
                                     "'scale' must not be 0: it would flatten the shape");
                }
            }
            Vec3 factors =
                v.size() == 1 ? Vec3{v[0].number} : Vec3{v[0].number, v[1].number, v[2].number};
            to_world = scaling(factors) * to_world;
        }
    }
    // Tiny scales can still multiply to nothing a double holds.
    double det = glm::determinant(to_world.linear);
    Affine to_local = inverse(to_world);
    if (!(std::abs(det) > 0.0) || !std::isfinite(det) || !is_finite(to_local.linear[0]) ||
        !is_finite(to_local.linear[1]) || !is_finite(to_local.linear[2])) {
        throw InputError(steps.back()->loc,
                         "the transform steps squash the shape flat: their scales multiply to "
                         "almost 0");
    }
    // Judged relative to the map's own size: a sphere scaled by 1e-200 along one axis passes
    // the test against 0 above, and would measure 0 ± 0.
    double squash = max_row_sum(to_world.linear) * max_row_sum(to_local.linear);
    if (!(squash * kFlatRel <= 1.0)) {
        throw InputError(steps.back()->loc,
                         fmt::format("the transform squashes the shape flat: it shrinks it {:.3g} "
                                     "times more in one direction than in another (at most "
                                     "{:.3g}; for a flat surface, use a polygon or a plane)",
                                     squash, 1.0 / kFlatRel));
    }
    return to_world;
}

Shape read_shape(BlockReader& r) {
    std::optional<CsgOp> op = csg_op(r.block().name);
    Shape shape = op ? Shape{read_csg(r, *op)} : read_primitive(r);
    if (std::optional<Affine> to_world = read_transform(r)) shape = transformed(shape, *to_world);
    return shape;
}

}  // namespace strahl

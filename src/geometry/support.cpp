// Support functions, shape by shape: quadrics and tori in closed form, point sets by their
// points, affine images through the transposed map, CSG from its children.
#include "geometry/support.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "geometry/shape.h"

namespace strahl {

namespace {

/// A disc of radius r about `centre` across the unit axis a reaches r·√(1 − (a·n)²) beyond its
/// centre along n.
double disc(const Vec3& centre, const Vec3& a, double r, const Vec3& n) {
    double along = glm::dot(a, n);
    return glm::dot(centre, n) + r * std::sqrt(std::max(0.0, 1.0 - along * along));
}

Support csg_support(const CsgTree& tree, std::int32_t node, const Vec3& n) {
    const CsgNode& op = tree.nodes[static_cast<std::size_t>(node)];
    auto child = [&](std::int32_t c) {
        return c >= 0 ? support(tree.leaves[static_cast<std::size_t>(c)], n)
                      : csg_support(tree, -1 - c, n);
    };
    Support s = child(op.children[0]);
    if (op.op == CsgOp::subtract) return {s.reach, false};  // what is taken away may reach it
    for (std::size_t k = 1; k < op.children.size(); ++k) {
        Support c = child(op.children[k]);
        if (op.op == CsgOp::unite) {
            // The union reaches as far as its farthest child, exactly if every child's is.
            s = {std::max(s.reach, c.reach), s.exact && c.exact};
        } else {
            s = {std::min(s.reach, c.reach), false};
        }
    }
    return s;
}

}  // namespace

Support support(const Shape& shape, const Vec3& n) {
    return std::visit(
        [&](const auto& s) -> Support {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, Sphere>) {
                return {glm::dot(s.center, n) + s.radius};
            } else if constexpr (std::is_same_v<T, Box>) {
                Vec3 far{n.x > 0.0 ? s.hi.x : s.lo.x, n.y > 0.0 ? s.hi.y : s.lo.y,
                         n.z > 0.0 ? s.hi.z : s.lo.z};
                return {glm::dot(far, n)};
            } else if constexpr (std::is_same_v<T, Cylinder>) {
                if (s.kind == CylinderKind::infinite) return {kInfinity, false};
                return {
                    std::max(disc(s.base, s.axis, s.radius, n), disc(s.top, s.axis, s.radius, n))};
            } else if constexpr (std::is_same_v<T, Cone>) {
                return {std::max(disc(s.base, s.axis, s.base_radius, n),
                                 disc(s.top, s.axis, s.top_radius, n))};
            } else if constexpr (std::is_same_v<T, Torus>) {
                return {disc(s.center, s.axis, s.major, n) + s.minor};
            } else if constexpr (std::is_same_v<T, Triangle>) {
                return {std::max({glm::dot(s.v0, n), glm::dot(s.v1, n), glm::dot(s.v2, n)})};
            } else if constexpr (std::is_same_v<T, Polygon>) {
                double reach = -kInfinity;
                for (const Vec3& v : s.vertices) reach = std::max(reach, glm::dot(v, n));
                return {reach};
            } else if constexpr (std::is_same_v<T, TriangleMesh>) {
                double reach = -kInfinity;
                for (const auto& tri : s.geometry->corners)
                    for (const Vec3& v : tri) reach = std::max(reach, glm::dot(v, n));
                return {reach};
            } else if constexpr (std::is_same_v<T, Plane>) {
                // The half-space behind the normal reaches no farther only along the normal.
                if (glm::dot(s.normal, n) >= 1.0) return {glm::dot(s.point, n)};
                return {kInfinity, false};
            } else if constexpr (std::is_same_v<T, Transformed>) {
                // x = A·p + t: max x·n = max p·(Aᵀn) + t·n.
                Affine w = to_world(s);
                Vec3 m = glm::transpose(w.linear) * n;
                double len = glm::length(m);
                if (!(len > 0.0)) return {glm::dot(w.offset, n)};
                Support inner = support(*s.shape, m / len);
                return {len * inner.reach + glm::dot(w.offset, n), inner.exact};
            } else {
                static_assert(std::is_same_v<T, Csg>);
                return csg_support(*s.tree, 0, n);
            }
        },
        shape);
}

}  // namespace strahl

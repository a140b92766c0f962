// Support functions: no point of a shape reaches farther along a direction than its support,
// and where the support is exact some point comes close to it. The points are the crossings of
// many random lines with the shape's surface.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "core/affine.h"
#include "geometry/shape.h"
#include "geometry/support.h"
#include "random_geometry.h"

using namespace strahl;
using namespace strahl::testing;

namespace {

/// Points on the shape's surface: where random lines through its box cross it.
std::vector<Vec3> surface_points(const Shape& shape, std::mt19937_64& rng, int lines) {
    Bounds box = bounds(shape);
    Vec3 mid = box.center();
    double size = glm::length(box.extent());
    std::vector<Vec3> points;
    CrossingList c;
    for (int i = 0; i < lines; ++i) {
        Vec3 through =
            mid + 0.5 * size * Vec3{uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)};
        Vec3 dir = random_unit(rng);
        c.clear();
        crossings(shape, Ray{through, dir}, c);
        for (const Crossing& x : c)
            if (std::isfinite(x.t)) points.push_back(through + x.t * dir);
    }
    return points;
}

void check_support(const Shape& shape, double size, bool exact) {
    std::mt19937_64 rng(11);
    const std::vector<Vec3> points = surface_points(shape, rng, 40000);
    REQUIRE(points.size() > 1000);
    for (int k = 0; k < 40; ++k) {
        Vec3 n = random_unit(rng);
        Support s = support(shape, n);
        CHECK(s.exact == exact);
        double far = -kInfinity;
        for (const Vec3& p : points) far = std::max(far, glm::dot(p, n));
        CAPTURE(n.x, n.y, n.z, s.reach, far);
        CHECK(far <= s.reach + 1e-9 * size);
        if (exact) CHECK(far >= s.reach - 0.03 * size);
    }
}

}  // namespace

TEST_CASE("support: no point reaches farther, and exact supports are reached", "[geometry]") {
    const Vec3 axis = glm::normalize(Vec3{0.3, 1.0, -0.4});
    SECTION("sphere") {
        check_support(Sphere{Vec3{1, -2, 0.5}, 1.5}, 3.0, true);
    }
    SECTION("box") {
        check_support(Box{Vec3{-1, 0, 2}, Vec3{0.5, 2, 2.4}}, 2.6, true);
    }
    SECTION("capped cylinder") {
        check_support(make_cylinder(Vec3{0, 0, 0}, 2.0 * axis, 0.7, CylinderKind::capped), 2.5,
                      true);
    }
    SECTION("cone frustum") {
        check_support(make_cone(Vec3{1, 1, 1}, 0.9, Vec3{1, 1, 1} + 1.5 * axis, 0.2, true), 2.0,
                      true);
    }
    SECTION("torus") {
        check_support(Torus{Vec3{0, 1, 0}, axis, 1.2, 0.3}, 3.0, true);
    }
    SECTION("transformed: a sheared, scaled, moved torus") {
        Affine m{Mat3{1.0}, Vec3{3, -1, 2}};
        m.linear[1][0] = 0.6;  // shear
        m.linear[2][2] = 0.4;
        check_support(transformed(Torus{Vec3{0.0}, axis, 1.0, 0.25}, m), 3.0, true);
    }
    SECTION("union: exact; intersection and difference: a bound") {
        Shape a = Sphere{Vec3{0, 0, 0}, 1.0}, b = Sphere{Vec3{1.2, 0, 0}, 0.8};
        check_support(make_csg(CsgOp::unite, {a, b}), 3.0, true);
        check_support(make_csg(CsgOp::intersect, {a, b}), 3.0, false);
        check_support(make_csg(CsgOp::subtract, {a, b}), 3.0, false);
    }
}

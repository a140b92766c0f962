// Ray–cone intersection for capped frustums, open sides and pointed cones: answers from the
// radius at a known height, caps, slanted normals, tangents, the apex, generator-parallel lines,
// bounds, and pbrt's reintersect property.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "core/numeric.h"  // offset_origin
#include "geometry/shape.h"
#include "intersect/queries.h"
#include "intersect/surface.h"

using namespace strahl;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double kExact = 1e-12;      // answers that are exact up to a few roundings
constexpr double kBoundsTol = 1e-6;   // a 3600-point rim sample is this close to the true extent
constexpr double kNearDouble = 1e-9;  // roots of a nearly double quadratic lose half their digits

// Frustum on the z axis: radius 2 at z = 0 narrowing to 1 at z = 2, so r(h) = 2 - h/2.
const Cone kFrustum = make_cone(Vec3{0.0}, 2.0, Vec3{0.0, 0.0, 2.0}, 1.0, true);
const Cone kOpenFrustum = make_cone(Vec3{0.0}, 2.0, Vec3{0.0, 0.0, 2.0}, 1.0, false);
// Pointed cone: radius 1 at z = 0, apex at (0, 0, 1), so r(h) = 1 - h (45° side).
const Cone kPointed = make_cone(Vec3{0.0}, 1.0, Vec3{0.0, 0.0, 1.0}, 0.0, true);
const Cone kOpenPointed = make_cone(Vec3{0.0}, 1.0, Vec3{0.0, 0.0, 1.0}, 0.0, false);

CrossingList crossings_of(const Cone& c, const Ray& line) {
    CrossingList out;
    crossings(c, line, out);
    return out;
}

double distance(const Vec3& a, const Vec3& b) {
    return glm::length(a - b);
}

/// The outward normal of a cone side worked out from its profile: in the (radial, axial) plane
/// the side runs from (rb, 0) to (rt, H), direction (rt - rb, H), so the normal is (H, rb - rt).
Vec3 profile_normal(const Cone& c, const Vec3& p) {
    Vec3 o = p - c.base;
    Vec3 radial = glm::normalize(o - glm::dot(o, c.axis) * c.axis);
    return glm::normalize(c.height * radial + (c.base_radius - c.top_radius) * c.axis);
}

/// An independent point-in-solid test for the capped cone: between the cap planes and no
/// further from the axis than the radius at that height.
bool inside_solid(const Cone& c, const Vec3& p) {
    Vec3 o = p - c.base;
    double h = glm::dot(o, c.axis);
    if (h < 0.0 || h > c.height) return false;
    double r = c.base_radius + (c.top_radius - c.base_radius) * (h / c.height);
    return glm::length(o - h * c.axis) <= r;
}

}  // namespace

TEST_CASE("cone: make_cone derives axis, height and slope", "[cone]") {
    const Vec3 base{1.0, 2.0, 3.0};
    const Vec3 step{2.0, 2.0, 1.0};  // length 3
    Cone c = make_cone(base, 1.5, base + step, 0.3, true);
    CHECK_THAT(c.height, WithinAbs(3.0, kExact));
    CHECK_THAT(distance(c.axis, step / 3.0), WithinAbs(0.0, kExact));
    CHECK_THAT(c.slope, WithinAbs(-0.4, kExact));  // (0.3 - 1.5) / 3
    CHECK(is_solid(Shape{c}));
    CHECK_FALSE(is_solid(Shape{make_cone(base, 1.5, base + step, 0.3, false)}));
    CHECK(std::string(shape_name(Shape{c})) == "cone");
}

TEST_CASE("cone: lines from far away keep their precision", "[cone]") {
    // A frustum of radii 2 and 1 over the height 1; the line y = 0.5, z = 0.3 along +x from
    // x = -D meets its side where the radius is 1.5: at t = D -+ sqrt(1.5² - 0.3²). Solved from
    // the far origin, the quadratic's terms cancelled: at D = 1e8 the error was 0.06.
    for (bool capped : {true, false}) {
        const Cone c = make_cone(Vec3{0.0}, 2.0, Vec3{0.0, 1.0, 0.0}, 1.0, capped);
        const double half = std::sqrt(1.5 * 1.5 - 0.3 * 0.3);
        for (double d : {1e2, 1e4, 1e6, 1e8}) {
            CAPTURE(capped, d);
            const Ray line{Vec3{-d, 0.5, 0.3}, Vec3{1.0, 0.0, 0.0}};
            CrossingList x = crossings_of(c, line);
            REQUIRE(x.size() == 2);
            const double tolerance = 4e-16 * d + 1e-13;  // the rounding of the start, x = -d
            CHECK_THAT(x[0].t, WithinAbs(d - half, tolerance));
            CHECK_THAT(x[1].t, WithinAbs(d + half, tolerance));
            auto hit = first_hit(c, line, Range::forward());
            REQUIRE(hit);
            CHECK_THAT(hit->t, WithinAbs(d - half, tolerance));
        }
    }
}

TEST_CASE("cone, capped: a thin disc is crossed, not touched", "[cone]") {
    // Radii 200, height 1e-4: chords through both caps are about the height (the cylinder's
    // case, through the cone's own code).
    Cone disc = make_cone(Vec3{0.0}, 200.0, Vec3{0.0, 1e-4, 0.0}, 199.0, true);
    Ray line{Vec3{0.0, 300.0, -300.0}, Vec3{0.0, -300.0, 300.0}};
    CrossingList x;
    crossings(disc, line, x);
    REQUIRE(x.size() == 2);
    CHECK(x[0].kind == CrossingKind::enter);
    CHECK(x[1].kind == CrossingKind::exit);
    CHECK(first_hit(disc, line, Range::forward()));
}

TEST_CASE("cone, capped: a ray across at a known height meets the radius there", "[cone]") {
    for (double h : {0.25, 1.0, 1.75}) {
        CAPTURE(h);
        const double r = 2.0 - 0.5 * h;
        Ray ray{Vec3{5.0, 0.0, h}, Vec3{-1.0, 0.0, 0.0}};
        auto hit = first_hit(kFrustum, ray, Range::forward());
        REQUIRE(hit);
        CHECK(hit->part == Part::surface);
        CHECK_THAT(hit->t, WithinAbs(5.0 - r, kExact));

        CrossingList x = crossings_of(kFrustum, ray);
        REQUIRE(x.size() == 2);
        CHECK(x[0].kind == CrossingKind::enter);
        CHECK(x[1].kind == CrossingKind::exit);
        CHECK_THAT(x[0].t, WithinAbs(5.0 - r, kExact));
        CHECK_THAT(x[1].t, WithinAbs(5.0 + r, kExact));
    }
    SECTION("off the axis, with a direction of length 2: t halves") {
        // At h = 1 the radius is 1.5; the line y = 0.9 has half-chord sqrt(1.5² - 0.9²) = 1.2.
        Ray ray{Vec3{5.0, 0.9, 1.0}, Vec3{-2.0, 0.0, 0.0}};
        CrossingList x = crossings_of(kFrustum, ray);
        REQUIRE(x.size() == 2);
        CHECK_THAT(x[0].t, WithinAbs((5.0 - 1.2) / 2.0, kExact));
        CHECK_THAT(x[1].t, WithinAbs((5.0 + 1.2) / 2.0, kExact));
    }
    SECTION("the open side alone gives the same two crossings") {
        Ray ray{Vec3{5.0, 0.0, 1.0}, Vec3{-1.0, 0.0, 0.0}};
        CrossingList x = crossings_of(kOpenFrustum, ray);
        REQUIRE(x.size() == 2);
        CHECK(x[0].kind == CrossingKind::enter);
        CHECK(x[1].kind == CrossingKind::exit);
        CHECK_THAT(x[0].t, WithinAbs(3.5, kExact));
        CHECK_THAT(x[1].t, WithinAbs(6.5, kExact));
    }
}

TEST_CASE("cone: the slanted side's normal matches the profile's normal", "[cone]") {
    // Frustum: the profile runs from (2, 0) to (1, 2), so the normal is (2 radial + z)/sqrt 5.
    Ray ray{Vec3{5.0, 0.0, 1.0}, Vec3{-1.0, 0.0, 0.0}};
    auto hit = first_hit(kFrustum, ray, Range::forward());
    REQUIRE(hit);
    Vec3 point, normal;
    const OnSurface on = surface_at(kFrustum, ray.at(hit->t), hit->part);
    point = on.point, normal = on.normal;
    CHECK_THAT(distance(normal, Vec3{2.0, 0.0, 1.0} / std::sqrt(5.0)), WithinAbs(0.0, kExact));
    CHECK_THAT(distance(point, Vec3{1.5, 0.0, 1.0}), WithinAbs(0.0, kExact));

    SECTION("pointed cone at 45 degrees: (radial + z)/sqrt 2") {
        Ray across{Vec3{0.0, -3.0, 0.5}, Vec3{0.0, 1.0, 0.0}};
        auto h = first_hit(kPointed, across, Range::forward());
        REQUIRE(h);
        CHECK_THAT(h->t, WithinAbs(2.5, kExact));
        const OnSurface on_pointed = surface_at(kPointed, across.at(h->t), h->part);
        point = on_pointed.point, normal = on_pointed.normal;
        CHECK_THAT(distance(normal, Vec3{0.0, -1.0, 1.0} / std::sqrt(2.0)), WithinAbs(0.0, kExact));
    }
    SECTION("an oblique cone, all round the side") {
        // Why: the normal must tilt along the axis by the slope, whatever the axis is.
        const Vec3 base{1.0, -2.0, 0.5};
        Cone c = make_cone(base, 1.25, base + Vec3{2.0, 1.0, -2.0}, 0.5, true);
        Vec3 u = glm::normalize(glm::cross(c.axis, Vec3{0.0, 0.0, 1.0}));
        Vec3 v = glm::cross(c.axis, u);
        for (int i = 0; i < 12; ++i) {
            CAPTURE(i);
            double phi = 2.0 * kPi * i / 12.0, h = c.height * (i + 0.5) / 12.0;
            double r = c.base_radius + c.slope * h;
            Vec3 radial = std::cos(phi) * u + std::sin(phi) * v;
            Vec3 on_side = base + h * c.axis + r * radial;
            // Aim at the side point from outside, along the inward normal.
            Vec3 n_true = profile_normal(c, on_side);
            Ray ray_in{on_side + 3.0 * n_true, -n_true};
            auto hi = first_hit(c, ray_in, Range::forward());
            REQUIRE(hi);
            CHECK(hi->part == Part::surface);
            CHECK_THAT(hi->t, WithinAbs(3.0, kExact));
            const OnSurface on_hit = surface_at(c, ray_in.at(hi->t), hi->part);
            point = on_hit.point, normal = on_hit.normal;
            CHECK_THAT(distance(normal, n_true), WithinAbs(0.0, kExact));
            CHECK_THAT(distance(point, on_side), WithinAbs(0.0, kExact));
        }
    }
}

TEST_CASE("cone, capped: caps are hit with the right part and normal", "[cone]") {
    Vec3 point, normal;
    SECTION("from above: the top cap (radius 1), normal +axis") {
        Ray ray{Vec3{0.3, 0.2, 5.0}, Vec3{0.0, 0.0, -1.0}};
        auto hit = first_hit(kFrustum, ray, Range::forward());
        REQUIRE(hit);
        CHECK(hit->part == Part::cap_top);
        CHECK_THAT(hit->t, WithinAbs(3.0, kExact));
        const OnSurface on = surface_at(kFrustum, ray.at(hit->t), hit->part);
        point = on.point, normal = on.normal;
        CHECK(normal == Vec3{0.0, 0.0, 1.0});
        CHECK_THAT(distance(point, Vec3{0.3, 0.2, 2.0}), WithinAbs(0.0, kExact));
    }
    SECTION("from below: the base cap (radius 2), normal -axis") {
        Ray ray{Vec3{-1.5, 0.1, -3.0}, Vec3{0.0, 0.0, 1.0}};
        auto hit = first_hit(kFrustum, ray, Range::forward());
        REQUIRE(hit);
        CHECK(hit->part == Part::cap_base);
        CHECK_THAT(hit->t, WithinAbs(3.0, kExact));
        const OnSurface on = surface_at(kFrustum, ray.at(hit->t), hit->part);
        point = on.point, normal = on.normal;
        CHECK(normal == Vec3{0.0, 0.0, -1.0});
        // It leaves through the side where the radius has shrunk to 1.5.
        CrossingList x = crossings_of(kFrustum, ray);
        REQUIRE(x.size() == 2);
        CHECK(x[1].part == Part::surface);
        CHECK(x[1].kind == CrossingKind::exit);
        double leave_h = 4.0 - 2.0 * std::sqrt(1.5 * 1.5 + 0.1 * 0.1);  // r(h) = |(x, y)|
        CHECK_THAT(x[1].t, WithinAbs(3.0 + leave_h, kExact));
    }
    SECTION("from above outside the top radius: the slanted side, where r = 1.5") {
        Ray ray{Vec3{1.5, 0.0, 5.0}, Vec3{0.0, 0.0, -1.0}};
        auto hit = first_hit(kFrustum, ray, Range::forward());
        REQUIRE(hit);
        CHECK(hit->part == Part::surface);
        CHECK_THAT(hit->t, WithinAbs(4.0, kExact));  // z = 1
        CrossingList x = crossings_of(kFrustum, ray);
        REQUIRE(x.size() == 2);
        CHECK(x[1].part == Part::cap_base);
        CHECK_THAT(x[1].t, WithinAbs(5.0, kExact));
    }
    SECTION("open: the caps are not there, the ray falls through to the far side") {
        Ray ray{Vec3{0.3, 0.2, 5.0}, Vec3{0.0, 0.0, -1.0}};
        CHECK_FALSE(first_hit(kOpenFrustum, ray, Range::forward()));
        CHECK(crossings_of(kOpenFrustum, ray).empty());
    }
}

TEST_CASE("cone: the range is an open interval", "[cone]") {
    // Across the frustum at h = 1: the side at t = 3.5 and t = 6.5.
    Ray ray{Vec3{5.0, 0.0, 1.0}, Vec3{-1.0, 0.0, 0.0}};
    for (const Cone* c : {&kFrustum, &kOpenFrustum}) {
        CAPTURE(c->capped);
        CHECK_FALSE(first_hit(*c, ray, Range{3.5, 6.5}));  // both roots sit on the ends
        CHECK_FALSE(first_hit(*c, ray, Range{4.0, 6.0}));  // both roots outside
        auto far = first_hit(*c, ray, Range{3.5, 7.0});
        REQUIRE(far);
        CHECK_THAT(far->t, WithinAbs(6.5, kExact));
    }
}

TEST_CASE("cone: a ray along the axis", "[cone]") {
    SECTION("frustum, capped: in through the base cap, out through the top cap") {
        Ray line{Vec3{0.0, 0.0, -1.0}, Vec3{0.0, 0.0, 1.0}};
        CrossingList x = crossings_of(kFrustum, line);
        REQUIRE(x.size() == 2);
        CHECK(x[0].kind == CrossingKind::enter);
        CHECK(x[0].part == Part::cap_base);
        CHECK_THAT(x[0].t, WithinAbs(1.0, kExact));
        CHECK(x[1].kind == CrossingKind::exit);
        CHECK(x[1].part == Part::cap_top);
        CHECK_THAT(x[1].t, WithinAbs(3.0, kExact));
    }
    SECTION("frustum, open: straight through, nothing") {
        Ray line{Vec3{0.0, 0.0, -1.0}, Vec3{0.0, 0.0, 1.0}};
        CHECK_FALSE(first_hit(kOpenFrustum, line, Range::universe()));
        CHECK(crossings_of(kOpenFrustum, line).empty());
    }
    SECTION("pointed, capped, downwards: in at the apex, out through the base") {
        Ray line{Vec3{0.0, 0.0, 3.0}, Vec3{0.0, 0.0, -1.0}};
        auto hit = first_hit(kPointed, line, Range::forward());
        REQUIRE(hit);
        CHECK_THAT(hit->t, WithinAbs(2.0, kExact));
        CrossingList x = crossings_of(kPointed, line);
        REQUIRE(x.size() == 2);
        CHECK(x[0].kind == CrossingKind::enter);
        CHECK_THAT(x[0].t, WithinAbs(2.0, kExact));
        CHECK(x[1].kind == CrossingKind::exit);
        CHECK(x[1].part == Part::cap_base);
        CHECK_THAT(x[1].t, WithinAbs(3.0, kExact));
    }
    SECTION("pointed, open: the apex is a single point of the surface, a touch") {
        Ray line{Vec3{0.0, 0.0, 3.0}, Vec3{0.0, 0.0, -1.0}};
        CHECK_FALSE(first_hit(kOpenPointed, line, Range::forward()));
        CrossingList x = crossings_of(kOpenPointed, line);
        REQUIRE(x.size() == 1);
        CHECK(x[0].kind == CrossingKind::touch);
        CHECK_THAT(x[0].t, WithinAbs(2.0, kExact));
    }
}

TEST_CASE("cone: lines through the apex of a pointed cone", "[cone]") {
    const Vec3 apex{0.0, 0.0, 1.0};
    SECTION("across, at right angles to the axis: a touch at the apex") {
        Ray line{apex - Vec3{5.0, 0.0, 0.0}, Vec3{1.0, 0.0, 0.0}};
        CHECK_FALSE(first_hit(kPointed, line, Range::universe()));
        CrossingList x = crossings_of(kPointed, line);
        REQUIRE(x.size() == 1);
        CHECK(x[0].kind == CrossingKind::touch);
        CHECK_THAT(x[0].t, WithinAbs(5.0, kExact));
    }
    SECTION("shallower than the 45 degree side: outside on both sides of the apex, a touch") {
        Ray line{apex - 4.0 * Vec3{1.0, 0.0, -0.5}, Vec3{1.0, 0.0, -0.5}};
        CHECK_FALSE(first_hit(kPointed, line, Range::universe()));
        CrossingList x = crossings_of(kPointed, line);
        REQUIRE(x.size() == 1);
        CHECK(x[0].kind == CrossingKind::touch);
        CHECK_THAT(x[0].t, WithinAbs(4.0, kExact));
    }
    SECTION("steeper than the side: in at the apex, out through the base") {
        // (s, 0, 1 - 3s) is inside for s in [0, 1/3]: |s| <= 1 - h = 3s, and the base at 1/3.
        const Vec3 dir{1.0, 0.0, -3.0};
        Ray line{apex - 2.0 * dir, dir};
        auto hit = first_hit(kPointed, line, Range::forward());
        REQUIRE(hit);
        CHECK_THAT(hit->t, WithinAbs(2.0, kExact));
        CrossingList x = crossings_of(kPointed, line);
        REQUIRE(x.size() == 2);
        CHECK(x[0].kind == CrossingKind::enter);
        CHECK_THAT(x[0].t, WithinAbs(2.0, kExact));
        CHECK(x[1].kind == CrossingKind::exit);
        CHECK(x[1].part == Part::cap_base);
        CHECK_THAT(x[1].t, WithinAbs(2.0 + 1.0 / 3.0, kExact));
    }
    SECTION("just below the apex: a short real chord, not a touch") {
        // At h = 1 - 1e-4 the radius is 1e-4: a chord of 2e-4, far above kTouchRel.
        Ray line{Vec3{-3.0, 0.0, 1.0 - 1e-4}, Vec3{1.0, 0.0, 0.0}};
        CrossingList x = crossings_of(kPointed, line);
        REQUIRE(x.size() == 2);
        CHECK(x[0].kind == CrossingKind::enter);
        CHECK_THAT(x[0].t, WithinAbs(3.0 - 1e-4, kNearDouble));
        CHECK_THAT(x[1].t, WithinAbs(3.0 + 1e-4, kNearDouble));
        CHECK(first_hit(kPointed, line, Range::forward()));
    }
    SECTION("just above the apex: nothing, the mirrored cone beyond it is not part of it") {
        Ray line{Vec3{-3.0, 0.0, 1.5}, Vec3{1.0, 0.0, 0.0}};
        CHECK(crossings_of(kPointed, line).empty());
        CHECK(crossings_of(kOpenPointed, line).empty());
    }
}

TEST_CASE("cone: steep lines through the apex of oblique pointed cones are chords", "[cone]") {
    // Why: the quadric has a double root at the apex for every line through it. When the
    // line is steeper than the side it really passes into the solid, and that must not be
    // mistaken for a tangent, whatever rounding does to the root.
    std::mt19937_64 rng(0xc0de);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int chords = 0;
    for (int i = 0; i < 200; ++i) {
        CAPTURE(i);
        Vec3 base{u(rng) * 5.0, u(rng) * 5.0, u(rng) * 5.0};
        Vec3 axis = glm::normalize(Vec3{u(rng), u(rng), u(rng)});
        double height = 1.0 + u(rng) * 0.5, radius = 1.0 + u(rng) * 0.5;
        Vec3 apex = base + height * axis;
        Cone c = make_cone(base, radius, apex, 0.0, true);
        // From the apex to a point well inside the base disc, then beyond it.
        Vec3 side = glm::normalize(glm::cross(axis, Vec3{u(rng), u(rng), u(rng)}));
        Vec3 target = base + 0.3 * radius * u(rng) * side;
        Vec3 dir = target - apex;
        Ray line{apex - 2.0 * dir, dir};
        CrossingList x = crossings_of(c, line);
        REQUIRE(x.size() == 2);
        CHECK(x[0].kind == CrossingKind::enter);
        CHECK(x[1].kind == CrossingKind::exit);
        CHECK(x[1].part == Part::cap_base);
        CHECK_THAT(x[0].t, WithinAbs(2.0, kNearDouble));
        CHECK_THAT(x[1].t, WithinAbs(3.0, kNearDouble));
        auto hit = first_hit(c, line, Range::forward());
        REQUIRE(hit);
        CHECK_THAT(hit->t, WithinAbs(2.0, kNearDouble));
        chords += x.size() == 2 ? 1 : 0;
    }
    CHECK(chords == 200);
}

TEST_CASE("cone: a tangent line is one touch and no hit", "[cone]") {
    SECTION("frustum: the line x = 1.5 at h = 1 grazes the side at (1.5, 0, 1)") {
        Ray line{Vec3{1.5, -5.0, 1.0}, Vec3{0.0, 1.0, 0.0}};
        for (const Cone* c : {&kFrustum, &kOpenFrustum}) {
            CAPTURE(c->capped);
            CHECK_FALSE(first_hit(*c, line, Range::universe()));
            CrossingList x = crossings_of(*c, line);
            REQUIRE(x.size() == 1);
            CHECK(x[0].kind == CrossingKind::touch);
            CHECK_THAT(x[0].t, WithinAbs(5.0, kExact));
        }
        // A millimetre further in it is a real chord.
        Ray inside{Vec3{1.5 - 1e-3, -5.0, 1.0}, Vec3{0.0, 1.0, 0.0}};
        CrossingList y = crossings_of(kFrustum, inside);
        REQUIRE(y.size() == 2);
        CHECK(y[0].kind == CrossingKind::enter);
        CHECK(first_hit(kFrustum, inside, Range::forward()));
    }
    SECTION("pointed: any line in the tangent plane x + z = 1 touches the generator") {
        // The plane x + z = 1 touches r = 1 - z along the generator from (1, 0, 0) to the apex.
        const Vec3 on_generator{0.5, 0.0, 0.5};
        for (Vec3 dir : {Vec3{0.0, 1.0, 0.0}, Vec3{1.0, 2.0, -1.0}, Vec3{-0.3, 1.0, 0.3}}) {
            CAPTURE(dir.x, dir.y, dir.z);
            Ray line{on_generator - 5.0 * dir, dir};
            CHECK_FALSE(first_hit(kPointed, line, Range::universe()));
            CHECK_FALSE(first_hit(kOpenPointed, line, Range::universe()));
            CrossingList x = crossings_of(kPointed, line);
            REQUIRE(x.size() == 1);
            CHECK(x[0].kind == CrossingKind::touch);
            CHECK_THAT(x[0].t, WithinAbs(5.0, 1e-6));
        }
    }
}

TEST_CASE("cone: a line parallel to a generator has one root (the linear case)", "[cone]") {
    // The generator from (1, 0, 0) to the apex runs along (-1, 0, 1). The line
    // (0.5 - s, 0, -1 + s) meets the side where |0.5 - s| = 1 - h = 2 - s: s = 1.25, at
    // (-0.75, 0, 0.25); it crosses the base plane z = 0 at s = 1, at (-0.5, 0, 0), inside.
    const Vec3 dir{-1.0, 0.0, 1.0};
    Ray line{Vec3{0.5, 0.0, -1.0}, dir};
    SECTION("capped: in through the base cap, out through the side") {
        CrossingList x = crossings_of(kPointed, line);
        REQUIRE(x.size() == 2);
        CHECK(x[0].kind == CrossingKind::enter);
        CHECK(x[0].part == Part::cap_base);
        CHECK_THAT(x[0].t, WithinAbs(1.0, kExact));
        CHECK(x[1].kind == CrossingKind::exit);
        CHECK(x[1].part == Part::surface);
        CHECK_THAT(x[1].t, WithinAbs(1.25, kExact));
        auto hit = first_hit(kPointed, line, Range{1.0, kInfinity});
        REQUIRE(hit);
        CHECK_THAT(hit->t, WithinAbs(1.25, kExact));
    }
    SECTION("open: the single side crossing, leaving the cone") {
        CrossingList x = crossings_of(kOpenPointed, line);
        REQUIRE(x.size() == 1);
        CHECK(x[0].kind == CrossingKind::exit);
        CHECK_THAT(x[0].t, WithinAbs(1.25, kExact));
        auto hit = first_hit(kOpenPointed, line, Range::forward());
        REQUIRE(hit);
        CHECK_THAT(hit->t, WithinAbs(1.25, kExact));
        CHECK_THAT(distance(line.at(hit->t), Vec3{-0.75, 0.0, 0.25}), WithinAbs(0.0, kExact));
    }
    SECTION("outside and parallel: the only root is on the mirrored cone beyond the apex") {
        // (2.5 - s, 0, -1 + s): the root s = 2.25 is at h = 1.25, above the apex.
        Ray outside{Vec3{2.5, 0.0, -1.0}, dir};
        CHECK(crossings_of(kPointed, outside).empty());
        CHECK(crossings_of(kOpenPointed, outside).empty());
        CHECK_FALSE(first_hit(kPointed, outside, Range::universe()));
        CHECK_FALSE(first_hit(kOpenPointed, outside, Range::universe()));
    }
}

TEST_CASE("cone: an inverted cone, the point at the base", "[cone]") {
    // Base radius 0 at z = 0, radius 2 at z = 2: r(h) = h.
    Cone c = make_cone(Vec3{0.0}, 0.0, Vec3{0.0, 0.0, 2.0}, 2.0, true);
    Ray across{Vec3{-5.0, 0.0, 1.5}, Vec3{1.0, 0.0, 0.0}};
    CrossingList x = crossings_of(c, across);
    REQUIRE(x.size() == 2);
    CHECK_THAT(x[0].t, WithinAbs(3.5, kExact));
    CHECK_THAT(x[1].t, WithinAbs(6.5, kExact));
    Vec3 point, normal;
    const OnSurface on = surface_at(c, across.at(x[0].t), x[0].part);
    point = on.point, normal = on.normal;
    // The side faces outwards and downwards: (-1, 0, -1)/sqrt 2 at (-1.5, 0, 1.5).
    CHECK_THAT(distance(normal, Vec3{-1.0, 0.0, -1.0} / std::sqrt(2.0)), WithinAbs(0.0, kExact));
    CHECK_THAT(distance(normal, profile_normal(c, point)), WithinAbs(0.0, kExact));

    Ray down{Vec3{0.5, 0.5, 5.0}, Vec3{0.0, 0.0, -1.0}};
    auto hit = first_hit(c, down, Range::forward());
    REQUIRE(hit);
    CHECK(hit->part == Part::cap_top);
    CHECK_THAT(hit->t, WithinAbs(3.0, kExact));
}

TEST_CASE("cone: crossings of random lines are sorted, balanced and agree with inside tests",
          "[cone]") {
    // Why: volume mode sums enter-exit spans, so a capped cone must give nothing, one touch, or
    // an enter followed by an exit, and the span must be where the solid is.
    std::mt19937_64 rng(0x5eed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int chords = 0;
    for (int i = 0; i < 2000; ++i) {
        CAPTURE(i);
        Vec3 base{u(rng), u(rng), u(rng)};
        Vec3 top = base + (1.5 + u(rng)) * glm::normalize(Vec3{u(rng), u(rng), u(rng)});
        double rb = 1.0 + 0.5 * u(rng);
        double rt = i % 3 == 0 ? 0.0 : 0.5 + 0.4 * u(rng);
        Cone c = make_cone(base, rb, top, rt, true);
        // From a few units away towards a point near the cone, so most lines cut it.
        Vec3 origin = 4.0 * Vec3{u(rng), u(rng), u(rng)};
        Vec3 target = 0.5 * (base + top) + 1.5 * Vec3{u(rng), u(rng), u(rng)};
        Ray line{origin, target - origin};
        CrossingList x = crossings_of(c, line);
        REQUIRE(x.size() <= 2);
        if (x.size() == 1) CHECK(x[0].kind == CrossingKind::touch);
        if (x.size() != 2) continue;
        ++chords;
        CHECK(x[0].kind == CrossingKind::enter);
        CHECK(x[1].kind == CrossingKind::exit);
        CHECK(x[0].t < x[1].t);
        // Inside at the middle of the span; outside a little before and after it.
        double len = (x[1].t - x[0].t) * glm::length(line.dir);
        CHECK(inside_solid(c, line.at(0.5 * (x[0].t + x[1].t))));
        double step = 1e-6 / glm::length(line.dir);
        CHECK_FALSE(inside_solid(c, line.at(x[0].t - step)));
        CHECK_FALSE(inside_solid(c, line.at(x[1].t + step)));
        if (len > 1e-3) {
            // first_hit over the whole line is the entry.
            auto hit = first_hit(c, line, Range::universe());
            REQUIRE(hit);
            CHECK(hit->t == x[0].t);
            CHECK(hit->part == x[0].part);
        }
        // The open side's crossings are a subset of the same two points (caps removed).
        Cone open = c;
        open.capped = false;
        for (const Crossing& o : crossings_of(open, line)) {
            bool matches = (std::abs(o.t - x[0].t) < 1e-9 && x[0].part == Part::surface) ||
                           (std::abs(o.t - x[1].t) < 1e-9 && x[1].part == Part::surface);
            CHECK(matches);
        }
    }
    CHECK(chords > 500);  // guard: the lines do cut the cones often
}

TEST_CASE("cone: bounds contain the surface and are tight", "[cone]") {
    const Vec3 base{1.0, -2.0, 0.5};
    const Vec3 top{3.0, 1.0, -1.5};
    for (double rt : {0.4, 0.0, 2.0}) {
        CAPTURE(rt);
        const double rb = 0.75;
        Cone c = make_cone(base, rb, top, rt, true);
        Bounds b = bounds(c);
        Vec3 u = glm::normalize(glm::cross(c.axis, Vec3{0.0, 0.0, 1.0}));
        Vec3 v = glm::cross(c.axis, u);
        Bounds sampled;
        int outside = 0;
        const int n = 3600;
        for (int i = 0; i < n; ++i) {
            double phi = 2.0 * kPi * i / n;
            Vec3 radial = std::cos(phi) * u + std::sin(phi) * v;
            // Both rims, and points on the side and on the caps in between.
            double f = (i % 10) / 10.0;
            Vec3 pts[] = {base + rb * radial, top + rt * radial,
                          base + f * (top - base) + ((1 - f) * rb + f * rt) * radial,
                          base + f * rb * radial, top + f * rt * radial};
            for (const Vec3& p : pts) {
                bool inside = glm::all(glm::lessThanEqual(b.lo - kExact, p)) &&
                              glm::all(glm::lessThanEqual(p, b.hi + kExact));
                outside += inside ? 0 : 1;
                sampled.expand(p);
            }
        }
        CHECK(outside == 0);
        for (int k = 0; k < 3; ++k) {
            CAPTURE(k);
            CHECK_THAT(b.lo[k], WithinAbs(sampled.lo[k], kBoundsTol));
            CHECK_THAT(b.hi[k], WithinAbs(sampled.hi[k], kBoundsTol));
        }
    }
}

// ---- Reintersect: a ray leaving a cone must not find that cone again (test_reintersect.cpp).

namespace {

constexpr std::uint64_t kSeed = 0xc0e5eed;
constexpr int kRaysPerCase = 5000;
constexpr double kScales[] = {1e-3, 1.0, 1e4};
constexpr double kFarFactor = 1e4;      // "far" cones sit this many sizes from the origin
constexpr double kMinCos = 1e-3;        // departures closer to the tangent plane are not judged
constexpr double kMinExpected = 1e-3;   // nor those whose true exit is nearer (× size)
constexpr double kEdgeRel = 1e-6;       // nor those this near (× size) to a rim or the apex
constexpr double kMinTravel = 1e-4;     // a hit nearer than this (× size) is a re-hit
constexpr double kDistRel = 1e-9;       // error allowed on the exit distance (× size), plus
constexpr double kOffsetBudget = 1e-8;  // the start offset's share, × (1 + max|p|)

double uniform(std::mt19937_64& rng, double lo = 0.0, double hi = 1.0) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Vec3 random_in_ball(std::mt19937_64& rng) {
    for (;;) {
        Vec3 v{uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)};
        double l2 = glm::dot(v, v);
        if (l2 <= 1.0 && l2 > 1e-6) return v;
    }
}

Vec3 random_unit(std::mt19937_64& rng) {
    return glm::normalize(random_in_ball(rng));
}

/// A random cone: a frustum narrowing or widening, or pointed at either end.
Cone random_cone(bool capped, double size, bool far, std::mt19937_64& rng) {
    Vec3 centre = far ? kFarFactor * size * random_unit(rng) : 2.0 * size * random_in_ball(rng);
    Vec3 half_axis = 0.5 * size * uniform(rng, 1.0, 3.0) * random_unit(rng);
    double rb = size * uniform(rng, 0.5, 1.5), rt = size * uniform(rng, 0.2, 1.5);
    int shape = static_cast<int>(uniform(rng, 0.0, 4.0));
    if (shape == 1) rt = 0.0;
    if (shape == 2) rb = 0.0;
    return make_cone(centre - half_axis, rb, centre + half_axis, rt, capped);
}

/// Where the ray from p (on the surface) along unit d leaves the closed frustum, by bisection
/// on the independent inside test: the solid is convex, so the ray is inside up to the exit.
double solid_exit(const Cone& c, const Vec3& p, const Vec3& d) {
    double lo = 0.0, hi = 4.0 * (c.height + c.base_radius + c.top_radius);
    for (int k = 0; k < 200 && hi - lo > 0.0; ++k) {
        double mid = 0.5 * (lo + hi);
        if (mid == lo || mid == hi) break;
        (inside_solid(c, p + mid * d) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

struct Expected {
    bool judged = false;
    bool hit = false;
    double t = 0.0;
    Part part = Part::surface;
};

Expected expected_next(const Cone& c, const Vec3& p, Part part, const Vec3& n, const Vec3& d,
                       double size) {
    // Leaving outwards: the tangent plane supports the convex frustum, nothing lies ahead.
    if (glm::dot(d, n) > 0.0) return {true, false, 0.0, Part::surface};
    if (-glm::dot(d, n) < kMinCos) return {};
    // Near the apex the normal turns fast; near a rim two faces tie.
    Vec3 o = p - c.base;
    double h = glm::dot(o, c.axis);
    double rho = glm::length(o - h * c.axis);
    if (part == Part::surface && rho < kEdgeRel * size) return {};
    double t = solid_exit(c, p, d);
    if (t < kMinExpected * size) return {};
    Vec3 q = p + t * d;
    double hq = glm::dot(q - c.base, c.axis);
    double rq = c.base_radius + c.slope * hq;
    double rho_q = glm::length((q - c.base) - hq * c.axis);
    bool at_base = std::abs(hq) < kEdgeRel * size;
    bool at_top = std::abs(hq - c.height) < kEdgeRel * size;
    bool at_side = std::abs(rho_q - rq) < kEdgeRel * size;
    if (at_side == (at_base || at_top) || rho_q < kEdgeRel * size) return {};  // a rim, apex
    if (!c.capped && !at_side) return {true, false, 0.0, Part::surface};       // out of an open end
    return {true, true, t, at_side ? Part::surface : at_base ? Part::cap_base : Part::cap_top};
}

struct Tally {
    int samples = 0, judged = 0, inward = 0, from_caps = 0;
    int misses = 0, rehits = 0, wrong = 0, scene_mismatch = 0;
    int skippable = 0, skipped_hit = 0;  // the shader's skip of the surface left (left_behind)
    std::string first_failure;

    void fail(int& counter, std::uint64_t index, const std::string& what) {
        ++counter;
        if (first_failure.empty()) {
            std::ostringstream os;
            os << "case index " << index << ": " << what;
            first_failure = os.str();
        }
    }
};

std::string describe(const Expected& e, const std::optional<Hit>& got) {
    std::ostringstream os;
    os.precision(17);
    os << "expected ";
    if (e.hit)
        os << "a hit at t = " << e.t << " part " << static_cast<int>(e.part);
    else
        os << "no hit";
    os << ", got ";
    if (got)
        os << "t = " << got->t << " part " << static_cast<int>(got->part);
    else
        os << "no hit";
    return os.str();
}

Tally run_case(bool capped, int scale_index, bool far) {
    const double size = kScales[scale_index];
    const std::uint64_t first_index =
        ((capped ? 8u : 0u) + static_cast<std::uint64_t>(scale_index) * 2 + (far ? 1 : 0)) *
        static_cast<std::uint64_t>(kRaysPerCase);
    Scene scene;
    scene.materials.push_back(Material{});
    scene.primitives.push_back(Primitive{});

    Tally tally;
    for (int i = 0; i < kRaysPerCase; ++i) {
        const std::uint64_t index = first_index + static_cast<std::uint64_t>(i);
        std::mt19937_64 rng(kSeed + index);
        const Cone cone = random_cone(capped, size, far, rng);
        const Vec3 centre = 0.5 * (cone.base + cone.top);
        const double r_max = std::max(cone.base_radius, cone.top_radius);

        // Shoot from a few sizes away at points near the axis until something is hit (slender
        // cones are hard to hit by aiming at a ball around the centre).
        Ray ray;
        std::optional<Hit> hit;
        for (int attempt = 0; attempt < 100 && !hit; ++attempt) {
            Vec3 origin = centre + 5.0 * size * random_unit(rng);
            Vec3 target = cone.base + uniform(rng) * (cone.top - cone.base) +
                          1.2 * r_max * random_in_ball(rng);
            ray = Ray{origin, target - origin};
            hit = first_hit(cone, ray, Range::forward());
        }
        if (!hit) {
            tally.fail(tally.misses, index, "100 rays at the cone missed it");
            continue;
        }
        ++tally.samples;

        Vec3 point, normal;
        const OnSurface on = surface_at(cone, ray.at(hit->t), hit->part);
        point = on.point, normal = on.normal;
        Vec3 facing = glm::dot(ray.dir, normal) < 0.0 ? normal : -normal;
        if (hit->part != Part::surface) ++tally.from_caps;

        Vec3 d = random_unit(rng);
        bool want_out = index % 2 == 0;
        if ((glm::dot(d, normal) > 0.0) != want_out) d = -d;
        if (!want_out) ++tally.inward;
        Ray leaving{offset_origin(point, facing, d), d};
        std::optional<Hit> next = first_hit(cone, leaving, Range::forward());

        // The renderer's path gives the same answers.
        scene.primitives[0].shape = cone;
        auto scene_hit = closest_hit(scene, ray, Range::forward());
        bool agree = scene_hit && scene_hit->t == hit->t && scene_hit->part == hit->part;
        if (agree) {
            SurfacePoint sp = surface_point(scene, ray, *scene_hit);
            Ray scene_leaving{offset_origin(sp.point, sp.facing, d), d};
            auto scene_next = closest_hit(scene, scene_leaving, Range::forward());
            agree = sp.point == point && sp.normal == normal &&
                    scene_next.has_value() == next.has_value() &&
                    (!next || (scene_next->t == next->t && scene_next->part == next->part));
            if (glm::dot(d, sp.facing) > 0.0 && left_behind(scene, sp) == 0) {
                ++tally.skippable;
                if (next) tally.fail(tally.skipped_hit, index, "left_behind skips a hit");
            }
        }
        if (!agree) tally.fail(tally.scene_mismatch, index, "closest_hit differs from first_hit");

        Expected e = expected_next(cone, point, hit->part, normal, d, size);
        if (!e.judged) continue;
        ++tally.judged;
        if (next && next->t < kMinTravel * size) {
            tally.fail(tally.rehits, index, "re-hit: " + describe(e, next));
            continue;
        }
        bool ok = next.has_value() == e.hit;
        if (ok && e.hit) {
            double delta = kOffsetBudget * (1.0 + max_abs_component(point));
            double cosine = std::abs(glm::dot(d, normal));
            double tol = kDistRel * size + 2.0 * delta / cosine;
            ok = std::abs(next->t - e.t) <= tol && next->part == e.part;
        }
        if (!ok) tally.fail(tally.wrong, index, describe(e, next));
    }
    return tally;
}

void check_cones(bool capped) {
    for (int s = 0; s < static_cast<int>(std::size(kScales)); ++s) {
        for (bool far : {false, true}) {
            Tally t = run_case(capped, s, far);
            INFO((capped ? "capped" : "open")
                 << " cone, size " << kScales[s] << (far ? ", far away" : ", near") << ": "
                 << t.samples << " rays, " << t.judged << " judged, " << t.inward << " inward, "
                 << t.from_caps << " from caps");
            INFO(t.first_failure);
            CHECK(t.samples == kRaysPerCase);
            CHECK(t.rehits == 0);
            CHECK(t.wrong == 0);
            CHECK(t.scene_mismatch == 0);
            CHECK(t.skipped_hit == 0);
            CHECK(t.skippable >= kRaysPerCase / 5);
            // Guard the test itself: almost every ray judged, close to half of them inwards.
            CHECK(t.judged >= kRaysPerCase * 85 / 100);
            CHECK(t.inward >= kRaysPerCase * 4 / 10);
            if (capped) CHECK(t.from_caps >= kRaysPerCase / 20);
        }
    }
}

}  // namespace

TEST_CASE("reintersect: capped cone, side and caps", "[cone][reintersect]") {
    check_cones(true);
}
TEST_CASE("reintersect: open cone", "[cone][reintersect]") {
    check_cones(false);
}

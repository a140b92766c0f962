// Ray–sphere intersection: first_hit, crossings, surface_at and bounds, against answers worked
// out by hand.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/numeric.h"
#include "geometry/shape.h"
#include "random_geometry.h"

using namespace strahl;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

constexpr double kExact = 1e-12;    // answers that are exact up to a few roundings
constexpr double kFarAbs = 1e-9;    // absolute error allowed for a ray starting 1e6 away
constexpr double kUnitLen = 1e-12;  // |n| - 1 for a normal

const Sphere kUnit{Vec3{0.0}, 1.0};
// A sphere away from the origin, so no test passes just because the centre is zero.
const Sphere kOffset{Vec3{1.0, -2.0, 3.0}, 2.0};

CrossingList crossings_of(const Sphere& s, const Ray& line) {
    CrossingList out;
    crossings(s, line, out);
    return out;
}

}  // namespace

TEST_CASE("sphere: a ray from outside hits the near side", "[sphere]") {
    // From 10 units before the centre along +x: the near side is at t = 10 - r.
    Ray ray{kOffset.center - Vec3{10.0, 0.0, 0.0}, Vec3{1.0, 0.0, 0.0}};
    auto hit = first_hit(kOffset, ray, Range::forward());
    REQUIRE(hit);
    CHECK_THAT(hit->t, WithinAbs(8.0, kExact));
    CHECK(hit->part == Part::surface);
}

TEST_CASE("sphere: a ray from inside hits the far side", "[sphere]") {
    // From the centre every direction leaves after exactly one radius.
    Ray ray{kOffset.center, glm::normalize(Vec3{1.0, 2.0, -2.0})};
    auto hit = first_hit(kOffset, ray, Range::forward());
    REQUIRE(hit);
    CHECK_THAT(hit->t, WithinAbs(kOffset.radius, kExact));
}

TEST_CASE("sphere: the range is an open interval", "[sphere]") {
    // Roots at t = 4 and t = 6.
    Ray ray{Vec3{-5.0, 0.0, 0.0}, Vec3{1.0, 0.0, 0.0}};
    SECTION("a range between the roots finds nothing") {
        CHECK_FALSE(first_hit(kUnit, ray, Range{4.5, 5.5}));
    }
    SECTION("a range starting past the near root finds the far root") {
        auto hit = first_hit(kUnit, ray, Range{4.5, kInfinity});
        REQUIRE(hit);
        CHECK_THAT(hit->t, WithinAbs(6.0, kExact));
    }
    SECTION("a range ending before the near root finds nothing") {
        CHECK_FALSE(first_hit(kUnit, ray, Range{0.0, 3.9}));
    }
    SECTION("roots exactly at the ends are excluded") {
        // Why: a ray starting on a surface must not report that surface at t = lo.
        CHECK_FALSE(first_hit(kUnit, ray, Range{4.0, 6.0}));
        auto hit = first_hit(kUnit, ray, Range{4.0, 7.0});
        REQUIRE(hit);
        CHECK(hit->t == 6.0);
    }
    SECTION("both roots behind the origin are not hits") {
        Ray away{Vec3{-5.0, 0.0, 0.0}, Vec3{-1.0, 0.0, 0.0}};
        CHECK_FALSE(first_hit(kUnit, away, Range::forward()));
    }
}

TEST_CASE("sphere: a ray passing beside it misses", "[sphere]") {
    Ray ray{Vec3{-5.0, 1.5, 0.0}, Vec3{1.0, 0.0, 0.0}};
    CHECK_FALSE(first_hit(kUnit, ray, Range::universe()));
    CHECK(crossings_of(kUnit, ray).empty());
}

TEST_CASE("sphere: a tangent line touches once and is not a hit", "[sphere]") {
    // The line y = 1 grazes the unit sphere at (0, 1, 0), t = 5.
    Ray ray{Vec3{-5.0, 1.0, 0.0}, Vec3{1.0, 0.0, 0.0}};
    CHECK_FALSE(first_hit(kUnit, ray, Range::universe()));
    CrossingList c = crossings_of(kUnit, ray);
    REQUIRE(c.size() == 1);
    CHECK(c[0].kind == CrossingKind::touch);
    CHECK_THAT(c[0].t, WithinAbs(5.0, kExact));
}

TEST_CASE("sphere: crossings of a secant are enter then exit", "[sphere]") {
    // The line y = 0.6 cuts the unit sphere at x = ±0.8.
    Ray ray{Vec3{-5.0, 0.6, 0.0}, Vec3{1.0, 0.0, 0.0}};
    CrossingList c = crossings_of(kUnit, ray);
    REQUIRE(c.size() == 2);
    CHECK(c[0].kind == CrossingKind::enter);
    CHECK(c[1].kind == CrossingKind::exit);
    CHECK(c[0].t < c[1].t);
    CHECK_THAT(c[0].t, WithinAbs(4.2, kExact));
    CHECK_THAT(c[1].t, WithinAbs(5.8, kExact));

    SECTION("the whole line is crossed, also behind the origin") {
        Ray inside{Vec3{0.0, 0.6, 0.0}, Vec3{1.0, 0.0, 0.0}};
        CrossingList ci = crossings_of(kUnit, inside);
        REQUIRE(ci.size() == 2);
        CHECK_THAT(ci[0].t, WithinAbs(-0.8, kExact));
        CHECK_THAT(ci[1].t, WithinAbs(0.8, kExact));
    }
    SECTION("crossings are appended, not overwritten") {
        CrossingList out(1);
        crossings(kUnit, ray, out);
        CHECK(out.size() == 3);
    }
}

TEST_CASE("sphere: t is measured in units of the unnormalised direction", "[sphere]") {
    // Ray::at(t) = origin + t·dir, so tripling the direction divides t by three.
    Vec3 origin{-5.0, 0.0, 0.0};
    for (double scale : {1.0, 3.0, 0.25, 1e3}) {
        CAPTURE(scale);
        Ray ray{origin, scale * Vec3{1.0, 0.0, 0.0}};
        auto hit = first_hit(kUnit, ray, Range::forward());
        REQUIRE(hit);
        CHECK_THAT(hit->t, WithinRel(4.0 / scale, kExact));
        CHECK_THAT(glm::length(ray.at(hit->t) - Vec3{-1.0, 0.0, 0.0}), WithinAbs(0.0, kExact));
    }
}

TEST_CASE("sphere: a ray from a million units away is still precise", "[sphere]") {
    // The textbook quadratic loses about 1e-4 of the chord here (b² and 4ac are ~4e12 and
    // cancel); the closest-approach form keeps the chord to ~1e-10.
    const double far = 1e6;
    Ray ray{Vec3{far, 0.5, 0.0}, Vec3{-1.0, 0.0, 0.0}};
    CrossingList c = crossings_of(kUnit, ray);
    REQUIRE(c.size() == 2);
    const double half_chord = std::sqrt(0.75);
    CHECK_THAT(c[0].t, WithinAbs(far - half_chord, kFarAbs));
    CHECK_THAT(c[1].t, WithinAbs(far + half_chord, kFarAbs));
    CHECK_THAT(c[1].t - c[0].t, WithinAbs(2.0 * half_chord, kFarAbs));

    SECTION("also along a diagonal, with an unnormalised direction") {
        Vec3 dir = Vec3{-2.0, -2.0, -1.0};  // length 3
        Ray diag{Vec3{far * 2.0 / 3.0, far * 2.0 / 3.0, far / 3.0}, dir};
        auto hit = first_hit(kUnit, diag, Range::forward());
        REQUIRE(hit);
        // The line passes through the centre, so the near point is one radius before it.
        CHECK_THAT(hit->t, WithinAbs((far - 1.0) / 3.0, kFarAbs));
        CHECK_THAT(glm::length(diag.at(hit->t)), WithinAbs(1.0, kFarAbs));
    }
}

TEST_CASE("sphere: surface_at re-projects the point and gives the outward normal", "[sphere]") {
    // A point slightly off the surface, as a hit point with rounding error would be.
    Vec3 dir = glm::normalize(Vec3{2.0, -1.0, 2.0});
    Vec3 near_surface = kOffset.center + (kOffset.radius + 1e-7) * dir;
    Vec3 point, normal;
    const OnSurface on = surface_at(kOffset, near_surface, Part::surface);
    point = on.point, normal = on.normal;
    CHECK_THAT(glm::length(normal), WithinAbs(1.0, kUnitLen));
    CHECK_THAT(glm::length(normal - dir), WithinAbs(0.0, kExact));
    CHECK_THAT(glm::length(point - kOffset.center), WithinAbs(kOffset.radius, kExact));
    CHECK_THAT(glm::length(point - (kOffset.center + kOffset.radius * dir)),
               WithinAbs(0.0, kExact));

    SECTION("the normal points out from the inside hit too") {
        Ray ray{kOffset.center, Vec3{0.0, 0.0, -1.0}};
        auto hit = first_hit(kOffset, ray, Range::forward());
        REQUIRE(hit);
        const OnSurface on_hit = surface_at(kOffset, ray.at(hit->t), hit->part);
        point = on_hit.point, normal = on_hit.normal;
        CHECK_THAT(glm::length(normal - Vec3{0.0, 0.0, -1.0}), WithinAbs(0.0, kExact));
    }
}

TEST_CASE("sphere: bounds are the centre plus or minus the radius", "[sphere]") {
    Bounds b = bounds(kOffset);
    CHECK(b.lo == Vec3{-1.0, -4.0, 1.0});
    CHECK(b.hi == Vec3{3.0, 0.0, 5.0});
    CHECK(b.finite());
    // Through the Shape variant as well.
    Bounds via_shape = bounds(Shape{kOffset});
    CHECK(via_shape.lo == b.lo);
    CHECK(via_shape.hi == b.hi);
}

TEST_CASE("sphere: the quick miss test turns away only lines that miss", "[sphere]") {
    // Lines at distances from the centre just outside and just inside the radius, from near and
    // far, at several scales: passes_clear may turn a line away only if the exact distance
    // (long double) is beyond the radius, and must let through every line inside it.
    std::mt19937_64 rng(7);
    int turned_away = 0;
    for (double scale : {1e-3, 1.0, 1e4}) {
        for (int i = 0; i < 20000; ++i) {
            const double r = scale * strahl::testing::uniform(rng, 0.5, 2.0);
            const Vec3 across = strahl::testing::random_unit(rng);
            Vec3 along = glm::normalize(glm::cross(across, strahl::testing::random_unit(rng)));
            const double gap = std::ldexp(strahl::testing::uniform(rng, -1.0, 1.0),
                                          -static_cast<int>(strahl::testing::uniform(rng, 1, 50)));
            const double reach = scale * strahl::testing::uniform(rng, 1.0, 1000.0);
            const Vec3 o = r * (1.0 + gap) * across - reach * along;
            const Vec3 d = strahl::testing::uniform(rng, 0.1, 10.0) * along;
            long double ox = o.x, oy = o.y, oz = o.z, dx = d.x, dy = d.y, dz = d.z;
            long double cx = oy * dz - oz * dy, cy = oz * dx - ox * dz, cz = ox * dy - oy * dx;
            long double dist2 = (cx * cx + cy * cy + cz * cz) / (dx * dx + dy * dy + dz * dz);
            const bool clear = passes_clear(o, d, glm::dot(d, d), r);
            if (clear) {
                ++turned_away;
                INFO("gap " << gap << " scale " << scale);
                REQUIRE(dist2 > static_cast<long double>(r) * r);
            }
            if (gap < -1e-9) REQUIRE_FALSE(clear);
        }
    }
    CHECK(turned_away > 5000);  // the lines well outside are turned away
}

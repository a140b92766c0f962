// Ray–plane intersection, and the plane as the half-space behind its normal: first_hit from
// both sides, parallel rays, and the half-line crossings.
#include <catch2/catch.hpp>

#include "geometry/shape.h"

using namespace strahl;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double kExact = 1e-12;  // answers that are exact up to a few roundings

// The plane z = 2 with normal +z: the solid is everything with z <= 2.
const Plane kFloor{Vec3{5.0, -3.0, 2.0}, Vec3{0.0, 0.0, 1.0}};
// An oblique plane through (1, 1, 1) with normal (1, 2, 2)/3.
const Plane kTilted{Vec3{1.0, 1.0, 1.0}, Vec3{1.0, 2.0, 2.0} / 3.0};

CrossingList crossings_of(const Plane& pl, const Ray& line) {
    CrossingList out;
    crossings(pl, line, out);
    return out;
}

}  // namespace

TEST_CASE("plane: a ray towards it hits at the signed distance over the cosine", "[plane]") {
    Ray ray{Vec3{0.0, 0.0, 7.0}, Vec3{0.0, 0.6, -0.8}};
    auto hit = first_hit(kFloor, ray, Range::forward());
    REQUIRE(hit);
    CHECK_THAT(hit->t, WithinAbs(5.0 / 0.8, kExact));
    CHECK_THAT(ray.at(hit->t).z, WithinAbs(2.0, kExact));
    CHECK(hit->part == Part::surface);

    SECTION("oblique plane, unnormalised direction") {
        // The origin is 3 units in front of kTilted, moved sideways by (2, -2, 1), which lies
        // in the plane; heading straight back with a direction of length 2 takes t = 1.5.
        Ray back{kTilted.point + 3.0 * kTilted.normal + Vec3{2.0, -2.0, 1.0},
                 -2.0 * kTilted.normal};
        auto h = first_hit(kTilted, back, Range::forward());
        REQUIRE(h);
        CHECK_THAT(h->t, WithinAbs(1.5, kExact));
    }
}

TEST_CASE("plane: it is hit from both sides", "[plane]") {
    Ray from_above{Vec3{1.0, 1.0, 4.0}, Vec3{0.0, 0.0, -1.0}};
    Ray from_below{Vec3{1.0, 1.0, -4.0}, Vec3{0.0, 0.0, 1.0}};
    auto above = first_hit(kFloor, from_above, Range::forward());
    auto below = first_hit(kFloor, from_below, Range::forward());
    REQUIRE(above);
    REQUIRE(below);
    CHECK_THAT(above->t, WithinAbs(2.0, kExact));
    CHECK_THAT(below->t, WithinAbs(6.0, kExact));
    // The outward normal is the plane's normal whichever side the ray came from.
    Vec3 point, normal;
    const OnSurface on = surface_at(kFloor, from_below.at(below->t), below->part);
    point = on.point, normal = on.normal;
    CHECK(normal == kFloor.normal);
    CHECK_THAT(point.z, WithinAbs(2.0, kExact));
}

TEST_CASE("plane: misses", "[plane]") {
    SECTION("a ray parallel to the plane never hits it") {
        Ray ray{Vec3{0.0, 0.0, 3.0}, Vec3{1.0, 1.0, 0.0}};
        CHECK_FALSE(first_hit(kFloor, ray, Range::universe()));
    }
    SECTION("a ray heading away hits only behind its origin") {
        Ray ray{Vec3{0.0, 0.0, 3.0}, Vec3{0.0, 0.0, 1.0}};
        CHECK_FALSE(first_hit(kFloor, ray, Range::forward()));
        auto behind = first_hit(kFloor, ray, Range::universe());
        REQUIRE(behind);
        CHECK_THAT(behind->t, WithinAbs(-1.0, kExact));
    }
    SECTION("a hit exactly at the end of the range is excluded (open interval)") {
        Ray ray{Vec3{0.0, 0.0, 3.0}, Vec3{0.0, 0.0, -1.0}};
        CHECK_FALSE(first_hit(kFloor, ray, Range{0.0, 1.0}));
        CHECK_FALSE(first_hit(kFloor, ray, Range{1.0, 2.0}));
    }
}

TEST_CASE("plane: crossings of the half-space", "[plane]") {
    SECTION("heading against the normal: enter at the plane, exit at +inf") {
        Ray line{Vec3{0.0, 0.0, 4.0}, Vec3{0.0, 0.0, -2.0}};
        CrossingList x = crossings_of(kFloor, line);
        REQUIRE(x.size() == 2);
        CHECK(x[0].kind == CrossingKind::enter);
        CHECK_THAT(x[0].t, WithinAbs(1.0, kExact));
        CHECK(x[1].kind == CrossingKind::exit);
        CHECK(x[1].t == kInfinity);
    }
    SECTION("heading with the normal: enter at -inf, exit at the plane") {
        Ray line{Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, 1.0}};
        CrossingList x = crossings_of(kFloor, line);
        REQUIRE(x.size() == 2);
        CHECK(x[0].kind == CrossingKind::enter);
        CHECK(x[0].t == -kInfinity);
        CHECK(x[1].kind == CrossingKind::exit);
        CHECK_THAT(x[1].t, WithinAbs(2.0, kExact));
    }
    SECTION("parallel and inside: the whole line, -inf to +inf") {
        Ray line{Vec3{0.0, 0.0, 1.0}, Vec3{1.0, -1.0, 0.0}};
        CrossingList x = crossings_of(kFloor, line);
        REQUIRE(x.size() == 2);
        CHECK(x[0].kind == CrossingKind::enter);
        CHECK(x[0].t == -kInfinity);
        CHECK(x[1].kind == CrossingKind::exit);
        CHECK(x[1].t == kInfinity);
    }
    SECTION("parallel and outside: nothing") {
        Ray line{Vec3{0.0, 0.0, 3.0}, Vec3{1.0, -1.0, 0.0}};
        CHECK(crossings_of(kFloor, line).empty());
    }
    SECTION("oblique plane: the crossing is where first_hit finds it") {
        Ray line{Vec3{-4.0, 0.5, 3.0}, Vec3{1.0, -0.25, -0.5}};
        CrossingList x = crossings_of(kTilted, line);
        auto hit = first_hit(kTilted, line, Range::universe());
        REQUIRE(hit);
        REQUIRE(x.size() == 2);
        // d·n = (1 - 0.5 - 1)/3 < 0: heading into the half-space.
        CHECK(x[0].kind == CrossingKind::enter);
        CHECK(x[0].t == hit->t);
        CHECK_THAT(glm::dot(line.at(hit->t) - kTilted.point, kTilted.normal),
                   WithinAbs(0.0, kExact));
    }
}

TEST_CASE("plane: surface_at projects onto the plane, and bounds are infinite", "[plane]") {
    Vec3 point, normal;
    const OnSurface on = surface_at(kTilted, Vec3{4.0, -1.0, 2.0}, Part::surface);
    point = on.point, normal = on.normal;
    CHECK(normal == kTilted.normal);
    CHECK_THAT(glm::dot(point - kTilted.point, kTilted.normal), WithinAbs(0.0, kExact));
    // The projection moves the point along the normal only.
    CHECK_THAT(glm::length(glm::cross(Vec3{4.0, -1.0, 2.0} - point, kTilted.normal)),
               WithinAbs(0.0, kExact));
    CHECK_FALSE(bounds(kFloor).finite());
}

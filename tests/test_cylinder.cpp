// Ray–cylinder intersection for the three kinds (capped, open, infinite): the coursework's worked
// example, caps and rims, parallel and grazing lines, and bounds.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "geometry/shape.h"
#include "random_geometry.h"

using namespace strahl;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double kExact = 1e-12;     // answers that are exact up to a few roundings
constexpr double kBoundsTol = 1e-6;  // a 3600-point rim sample is this close to the true extent

CrossingList crossings_of(const Cylinder& c, const Ray& line) {
    CrossingList out;
    crossings(c, line, out);
    return out;
}

double distance(const Vec3& a, const Vec3& b) {
    return glm::length(a - b);
}

// Capped unit-radius cylinder on the z axis from z = 0 to z = 2.
const Cylinder kCapped = make_cylinder(Vec3{0.0}, Vec3{0.0, 0.0, 2.0}, 1.0, CylinderKind::capped);

}  // namespace

TEST_CASE("cylinder: the coursework's worked example", "[cylinder]") {
    // Infinite cylinder of radius 17 around the z axis; the line P1 + t (P2 - P1) with
    // P1 = (61, -6, 1) and P2 - P1 = (-92, 28, 12) meets it at t = 1/2 and t = 3/4.
    Cylinder c = make_cylinder(Vec3{0.0}, Vec3{0.0, 0.0, 1.0}, 17.0, CylinderKind::infinite);
    Ray line{Vec3{61.0, -6.0, 1.0}, Vec3{-92.0, 28.0, 12.0}};

    CrossingList x = crossings_of(c, line);
    REQUIRE(x.size() == 2);
    CHECK(x[0].kind == CrossingKind::enter);
    CHECK(x[1].kind == CrossingKind::exit);
    CHECK_THAT(x[0].t, WithinAbs(0.5, kExact));
    CHECK_THAT(x[1].t, WithinAbs(0.75, kExact));

    const Vec3 i1 = line.at(x[0].t);
    const Vec3 i2 = line.at(x[1].t);
    CHECK_THAT(distance(i1, Vec3{15.0, 8.0, 7.0}), WithinAbs(0.0, kExact));
    CHECK_THAT(distance(i2, Vec3{-8.0, 15.0, 10.0}), WithinAbs(0.0, kExact));

    // The normal is radial: the point's offset from the axis divided by the radius.
    CHECK_THAT(distance(surface_at(c, i1, x[0].part).normal, Vec3{15.0, 8.0, 0.0} / 17.0),
               WithinAbs(0.0, kExact));
    CHECK_THAT(distance(surface_at(c, i2, x[1].part).normal, Vec3{-8.0, 15.0, 0.0} / 17.0),
               WithinAbs(0.0, kExact));

    auto hit = first_hit(c, line, Range::forward());
    REQUIRE(hit);
    CHECK_THAT(hit->t, WithinAbs(0.5, kExact));
}

TEST_CASE("cylinder, capped: caps are hit with the right part and normal", "[cylinder]") {
    Vec3 point, normal;
    SECTION("from above: the top cap, normal +axis") {
        Ray ray{Vec3{0.3, 0.2, 5.0}, Vec3{0.0, 0.0, -1.0}};
        auto hit = first_hit(kCapped, ray, Range::forward());
        REQUIRE(hit);
        CHECK(hit->part == Part::cap_top);
        CHECK_THAT(hit->t, WithinAbs(3.0, kExact));
        const OnSurface on = surface_at(kCapped, ray.at(hit->t), hit->part);
        point = on.point, normal = on.normal;
        CHECK(normal == Vec3{0.0, 0.0, 1.0});
        CHECK_THAT(distance(point, Vec3{0.3, 0.2, 2.0}), WithinAbs(0.0, kExact));
    }
    SECTION("from below: the base cap, normal -axis") {
        Ray ray{Vec3{-0.5, 0.1, -3.0}, Vec3{0.0, 0.0, 1.0}};
        auto hit = first_hit(kCapped, ray, Range::forward());
        REQUIRE(hit);
        CHECK(hit->part == Part::cap_base);
        CHECK_THAT(hit->t, WithinAbs(3.0, kExact));
        const OnSurface on = surface_at(kCapped, ray.at(hit->t), hit->part);
        point = on.point, normal = on.normal;
        CHECK(normal == Vec3{0.0, 0.0, -1.0});
    }
    SECTION("the side, normal radial") {
        Ray ray{Vec3{5.0, 0.0, 1.0}, Vec3{-1.0, 0.0, 0.0}};
        auto hit = first_hit(kCapped, ray, Range::forward());
        REQUIRE(hit);
        CHECK(hit->part == Part::surface);
        CHECK_THAT(hit->t, WithinAbs(4.0, kExact));
        const OnSurface on = surface_at(kCapped, ray.at(hit->t), hit->part);
        point = on.point, normal = on.normal;
        CHECK_THAT(distance(normal, Vec3{1.0, 0.0, 0.0}), WithinAbs(0.0, kExact));
    }
}

TEST_CASE("cylinder: the range is an open interval, for every kind", "[cylinder]") {
    // Across the unit cylinder at mid-height: the side at t = 4 and t = 6.
    Ray ray{Vec3{5.0, 0.0, 1.0}, Vec3{-1.0, 0.0, 0.0}};
    for (CylinderKind kind : {CylinderKind::capped, CylinderKind::open, CylinderKind::infinite}) {
        CAPTURE(to_string(kind));
        Cylinder c = make_cylinder(Vec3{0.0}, Vec3{0.0, 0.0, 2.0}, 1.0, kind);
        CHECK_FALSE(first_hit(c, ray, Range{4.0, 6.0}));  // both roots sit on the ends
        CHECK_FALSE(first_hit(c, ray, Range{4.5, 5.5}));  // both roots outside
        auto far = first_hit(c, ray, Range{4.0, 7.0});
        REQUIRE(far);
        CHECK(far->t == 6.0);
    }
    SECTION("the same for a cap") {
        Ray down{Vec3{0.2, 0.3, 5.0}, Vec3{0.0, 0.0, -1.0}};  // top cap at t = 3, base at 5
        CHECK_FALSE(first_hit(kCapped, down, Range{3.0, 5.0}));
        auto base = first_hit(kCapped, down, Range{3.0, 6.0});
        REQUIRE(base);
        CHECK(base->part == Part::cap_base);
    }
}

TEST_CASE("cylinder, capped: a line along the axis crosses both caps", "[cylinder]") {
    Ray line{Vec3{0.0, 0.0, -1.0}, Vec3{0.0, 0.0, 1.0}};
    CrossingList x = crossings_of(kCapped, line);
    REQUIRE(x.size() == 2);
    CHECK(x[0].kind == CrossingKind::enter);
    CHECK(x[0].part == Part::cap_base);
    CHECK_THAT(x[0].t, WithinAbs(1.0, kExact));
    CHECK(x[1].kind == CrossingKind::exit);
    CHECK(x[1].part == Part::cap_top);
    CHECK_THAT(x[1].t, WithinAbs(3.0, kExact));

    SECTION("the other way round the parts swap") {
        Ray down{Vec3{0.0, 0.0, 3.0}, Vec3{0.0, 0.0, -1.0}};
        CrossingList y = crossings_of(kCapped, down);
        REQUIRE(y.size() == 2);
        CHECK(y[0].part == Part::cap_top);
        CHECK(y[1].part == Part::cap_base);
    }
}

TEST_CASE("cylinder, capped: an oblique axis", "[cylinder]") {
    // Axis (2, 2, 1)/3, length 3, radius 0.5. (1, -1, 0) is perpendicular to the axis.
    const Vec3 base{1.0, 2.0, 3.0};
    const Vec3 axis_step{2.0, 2.0, 1.0};  // length 3
    Cylinder c = make_cylinder(base, base + axis_step, 0.5, CylinderKind::capped);
    CHECK_THAT(c.height, WithinAbs(3.0, kExact));
    CHECK_THAT(distance(c.axis, axis_step / 3.0), WithinAbs(0.0, kExact));

    SECTION("along the axis, a little off it: both caps, with normals -axis and +axis") {
        Vec3 off = 0.2 * glm::normalize(Vec3{1.0, -1.0, 0.0});
        Ray line{base - axis_step + off, axis_step};
        CrossingList x = crossings_of(c, line);
        REQUIRE(x.size() == 2);
        CHECK(x[0].part == Part::cap_base);
        CHECK(x[1].part == Part::cap_top);
        CHECK_THAT(x[0].t, WithinAbs(1.0, kExact));
        CHECK_THAT(x[1].t, WithinAbs(2.0, kExact));
        Vec3 point, normal;
        const OnSurface on = surface_at(c, line.at(x[0].t), x[0].part);
        point = on.point, normal = on.normal;
        CHECK_THAT(distance(normal, -c.axis), WithinAbs(0.0, kExact));
        const OnSurface on_exit = surface_at(c, line.at(x[1].t), x[1].part);
        point = on_exit.point, normal = on_exit.normal;
        CHECK_THAT(distance(normal, c.axis), WithinAbs(0.0, kExact));
    }
    SECTION("across the axis through its middle: the side, one radius each way") {
        Vec3 across = glm::normalize(Vec3{1.0, -1.0, 0.0});
        Vec3 middle = base + 0.5 * axis_step;
        Ray line{middle + 4.0 * across, -across};
        CrossingList x = crossings_of(c, line);
        REQUIRE(x.size() == 2);
        CHECK(x[0].part == Part::surface);
        CHECK_THAT(x[0].t, WithinAbs(3.5, kExact));
        CHECK_THAT(x[1].t, WithinAbs(4.5, kExact));
        Vec3 point, normal;
        const OnSurface on = surface_at(c, line.at(x[0].t), x[0].part);
        point = on.point, normal = on.normal;
        CHECK_THAT(distance(normal, across), WithinAbs(0.0, kExact));
    }
}

TEST_CASE("cylinder, capped: lines parallel to the axis", "[cylinder]") {
    SECTION("outside the radius: no hit, no crossings") {
        Ray line{Vec3{2.0, 0.0, -5.0}, Vec3{0.0, 0.0, 1.0}};
        CHECK_FALSE(first_hit(kCapped, line, Range::universe()));
        CHECK(crossings_of(kCapped, line).empty());
    }
    SECTION("inside the radius: enter through the base cap, leave through the top") {
        Ray line{Vec3{0.5, 0.0, -5.0}, Vec3{0.0, 0.0, 1.0}};
        CrossingList x = crossings_of(kCapped, line);
        REQUIRE(x.size() == 2);
        CHECK(x[0].kind == CrossingKind::enter);
        CHECK(x[0].part == Part::cap_base);
        CHECK_THAT(x[0].t, WithinAbs(5.0, kExact));
        CHECK(x[1].kind == CrossingKind::exit);
        CHECK(x[1].part == Part::cap_top);
        CHECK_THAT(x[1].t, WithinAbs(7.0, kExact));
    }
}

TEST_CASE("cylinder, capped: the slab between the cap planes bounds the side", "[cylinder]") {
    // kCapped is the unit cylinder from z = 0 to z = 2. Each line below crosses the infinite
    // side, but only where it lies outside the slab 0 <= z <= 2, so the capped solid is missed.
    SECTION("lines across the axis above the top cap and below the base") {
        for (double z : {2.5, -0.5}) {
            CAPTURE(z);
            Ray line{Vec3{-5.0, 0.0, z}, Vec3{1.0, 0.0, 0.0}};
            CHECK_FALSE(first_hit(kCapped, line, Range::universe()));
            CHECK(crossings_of(kCapped, line).empty());
        }
    }
    SECTION("an oblique line that meets the side only above the top") {
        // z = 2.1 + 0.01 t: at the side (t = 4 and 6) z is 2.14 and 2.16; in the slab t < -10.
        Ray line{Vec3{-5.0, 0.0, 2.1}, Vec3{1.0, 0.0, 0.01}};
        CHECK_FALSE(first_hit(kCapped, line, Range::universe()));
        CHECK(crossings_of(kCapped, line).empty());
    }
    SECTION("the same across the axis within the slab: the side, one radius each way") {
        Ray line{Vec3{-5.0, 0.0, 1.5}, Vec3{1.0, 0.0, 0.0}};
        auto hit = first_hit(kCapped, line, Range::forward());
        REQUIRE(hit);
        CHECK(hit->part == Part::surface);
        CHECK_THAT(hit->t, WithinAbs(4.0, kExact));
        CrossingList x = crossings_of(kCapped, line);
        REQUIRE(x.size() == 2);
        CHECK_THAT(x[0].t, WithinAbs(4.0, kExact));
        CHECK_THAT(x[1].t, WithinAbs(6.0, kExact));
    }
}

TEST_CASE("cylinder, capped: a ray along an oblique axis from inside leaves by the top cap",
          "[cylinder]") {
    // The ray's direction is the axis as a scene computes it (top - base, scaled), so it is
    // parallel to c.axis only up to rounding: dir × axis is then nothing but rounding, which a
    // far base must not turn into a miss (a refracted ray along a rod once missed its cap).
    std::mt19937_64 rng(16);
    for (int i = 0; i < 2000; ++i) {
        const Vec3 base{testing::uniform(rng, -100, 100), testing::uniform(rng, -100, 100),
                        testing::uniform(rng, -100, 100)};
        const double height = testing::uniform(rng, 1.0, 100.0);
        const double radius = testing::uniform(rng, 0.05, 1.0);
        Cylinder c = make_cylinder(base, base + height * testing::random_unit(rng), radius,
                                   CylinderKind::capped);
        const Vec3 across = glm::normalize(glm::cross(c.axis, testing::random_unit(rng)));
        const double along = testing::uniform(rng, 0.05, 0.95);
        const double off = i % 4 == 0 ? 0.0 : testing::uniform(rng, 0.0, 0.5) * radius;
        const Ray ray{base + along * height * c.axis + off * across,
                      (c.top - c.base) * testing::uniform(rng, 0.1, 10.0)};
        INFO("ray " << i << ": height " << height << ", radius " << radius << ", off " << off);
        auto hit = first_hit(c, ray, Range::forward());
        REQUIRE(hit);
        CHECK(hit->part == Part::cap_top);
        const double expected = (1.0 - along) * height / glm::length(ray.dir);
        CHECK_THAT(hit->t, WithinAbs(expected, 1e-9 * (1.0 + expected)));
    }
}

TEST_CASE("cylinder, capped: a thin disc is crossed, not touched", "[cylinder]") {
    // Radius 200, height 1e-4: a chord through both caps is about the height, which is under
    // kTouchRel of the radius; measured against the radius, every such line was a touch and
    // the disc had no inside (no image, no volume).
    Cylinder disc = make_cylinder(Vec3{0.0}, Vec3{0.0, 1e-4, 0.0}, 200.0, CylinderKind::capped);
    Ray line{Vec3{0.0, 300.0, -300.0}, Vec3{0.0, -300.0, 300.0}};
    CrossingList x = crossings_of(disc, line);
    REQUIRE(x.size() == 2);
    CHECK(x[0].kind == CrossingKind::enter);
    CHECK(x[1].kind == CrossingKind::exit);
    CHECK(first_hit(disc, line, Range::forward()));
}

TEST_CASE("cylinder, capped: a line grazing the side is one touch", "[cylinder]") {
    // x = 1 is tangent to the unit cylinder along the line (1, y, z); at z = 1 it is in the side.
    Ray line{Vec3{1.0, -5.0, 1.0}, Vec3{0.0, 1.0, 0.0}};
    CHECK_FALSE(first_hit(kCapped, line, Range::universe()));
    CrossingList x = crossings_of(kCapped, line);
    REQUIRE(x.size() == 1);
    CHECK(x[0].kind == CrossingKind::touch);
    CHECK_THAT(x[0].t, WithinAbs(5.0, kExact));

    SECTION("a millimetre further in it is a real chord") {
        Ray inside{Vec3{1.0 - 1e-3, -5.0, 1.0}, Vec3{0.0, 1.0, 0.0}};
        CrossingList y = crossings_of(kCapped, inside);
        REQUIRE(y.size() == 2);
        CHECK(y[0].kind == CrossingKind::enter);
        CHECK(y[1].kind == CrossingKind::exit);
        CHECK(first_hit(kCapped, inside, Range::forward()));
    }
    SECTION("tangent to the side above the top cap: nothing at all") {
        Ray above{Vec3{1.0, -5.0, 2.5}, Vec3{0.0, 1.0, 0.0}};
        CHECK(crossings_of(kCapped, above).empty());
    }
}

TEST_CASE("cylinder, capped: a line through the rim edge is one touch", "[cylinder]") {
    // Cylinder r = 1 from z = 0 to 1. The line (3, 0, -1) + t (-1, 0, 1) meets the top rim at
    // (1, 0, 1) for t = 2 and is outside everywhere else: the side chord is [2, 4] and the
    // slab between the caps is [1, 2], so the solid chord has zero length.
    Cylinder c = make_cylinder(Vec3{0.0}, Vec3{0.0, 0.0, 1.0}, 1.0, CylinderKind::capped);
    Ray line{Vec3{3.0, 0.0, -1.0}, Vec3{-1.0, 0.0, 1.0}};
    CHECK_FALSE(first_hit(c, line, Range::universe()));
    CrossingList x = crossings_of(c, line);
    REQUIRE(x.size() == 1);  // not an enter and an exit at the same t
    CHECK(x[0].kind == CrossingKind::touch);
    CHECK_THAT(x[0].t, WithinAbs(2.0, kExact));
}

TEST_CASE("cylinder, capped: a ray from inside leaves once", "[cylinder]") {
    Ray ray{Vec3{0.0, 0.0, 0.5}, Vec3{1.0, 0.0, 0.0}};
    auto hit = first_hit(kCapped, ray, Range::forward());
    REQUIRE(hit);
    CHECK(hit->part == Part::surface);
    CHECK_THAT(hit->t, WithinAbs(1.0, kExact));
    // The line itself entered behind the origin.
    CrossingList x = crossings_of(kCapped, ray);
    REQUIRE(x.size() == 2);
    CHECK_THAT(x[0].t, WithinAbs(-1.0, kExact));
    CHECK_THAT(x[1].t, WithinAbs(1.0, kExact));

    SECTION("upwards it leaves through the top cap") {
        Ray up{Vec3{0.0, 0.0, 0.5}, Vec3{0.0, 0.0, 1.0}};
        auto top = first_hit(kCapped, up, Range::forward());
        REQUIRE(top);
        CHECK(top->part == Part::cap_top);
        CHECK_THAT(top->t, WithinAbs(1.5, kExact));
    }
}

TEST_CASE("cylinder, open: the tube alone", "[cylinder]") {
    // Unit radius on the z axis from z = 0 to z = 3, no caps.
    Cylinder c = make_cylinder(Vec3{0.0}, Vec3{0.0, 0.0, 3.0}, 1.0, CylinderKind::open);

    SECTION("a ray along the axis goes through without a hit") {
        Ray ray{Vec3{0.0, 0.0, -5.0}, Vec3{0.0, 0.0, 1.0}};
        CHECK_FALSE(first_hit(c, ray, Range::universe()));
        CHECK(crossings_of(c, ray).empty());
    }
    SECTION("looking in through the open end: only the far wall, from inside") {
        // x = 0.5 s, z = 4 - s: the near wall x = -1 would be at z = 6 (above the tube), the far
        // wall x = 1 is at s = 2, z = 2.
        Ray ray{Vec3{0.0, 0.0, 4.0}, Vec3{0.5, 0.0, -1.0}};
        CrossingList x = crossings_of(c, ray);
        REQUIRE(x.size() == 1);
        CHECK(x[0].kind == CrossingKind::exit);
        CHECK_THAT(x[0].t, WithinAbs(2.0, kExact));
        auto hit = first_hit(c, ray, Range::forward());
        REQUIRE(hit);
        CHECK_THAT(hit->t, WithinAbs(2.0, kExact));
    }
    SECTION("into the wall and out of the open end: one enter crossing") {
        // x = -3 + s, z = s: the wall x = -1 at z = 2 (in the tube), x = 1 at z = 4 (above).
        Ray ray{Vec3{-3.0, 0.0, 0.0}, Vec3{1.0, 0.0, 1.0}};
        CrossingList x = crossings_of(c, ray);
        REQUIRE(x.size() == 1);
        CHECK(x[0].kind == CrossingKind::enter);
        CHECK_THAT(x[0].t, WithinAbs(2.0, kExact));
        // From just inside the wall the ray escapes through the open end.
        CHECK_FALSE(first_hit(c, ray, Range{2.5, kInfinity}));
    }
    SECTION("the open tube is a surface, not a solid") {
        CHECK_FALSE(is_solid(Shape{c}));
        CHECK(is_solid(Shape{kCapped}));
    }
}

TEST_CASE("cylinder, infinite: the whole line inside", "[cylinder]") {
    Cylinder c = make_cylinder(Vec3{0.0}, Vec3{0.0, 0.0, 1.0}, 1.0, CylinderKind::infinite);
    SECTION("parallel to the axis inside: enter at -inf, exit at +inf, no hit") {
        Ray line{Vec3{0.5, 0.2, 100.0}, Vec3{0.0, 0.0, -1.0}};
        CrossingList x = crossings_of(c, line);
        REQUIRE(x.size() == 2);
        CHECK(x[0].kind == CrossingKind::enter);
        CHECK(x[0].t == -kInfinity);
        CHECK(x[1].kind == CrossingKind::exit);
        CHECK(x[1].t == kInfinity);
        CHECK_FALSE(first_hit(c, line, Range::universe()));
    }
    SECTION("parallel outside: nothing") {
        Ray line{Vec3{1.5, 0.0, 0.0}, Vec3{0.0, 0.0, 1.0}};
        CHECK(crossings_of(c, line).empty());
    }
    SECTION("far beyond base and top the side is still there") {
        Ray ray{Vec3{5.0, 0.0, 1e3}, Vec3{-1.0, 0.0, 0.0}};
        auto hit = first_hit(c, ray, Range::forward());
        REQUIRE(hit);
        CHECK_THAT(hit->t, WithinAbs(4.0, kExact));
    }
    SECTION("bounds are infinite") {
        CHECK_FALSE(bounds(c).finite());
    }
}

TEST_CASE("cylinder: bounds of an oblique capped cylinder are tight", "[cylinder]") {
    const Vec3 base{1.0, -2.0, 0.5};
    const Vec3 top{3.0, 1.0, -1.5};
    const double r = 0.75;
    Cylinder c = make_cylinder(base, top, r, CylinderKind::capped);
    Bounds b = bounds(c);

    // An orthonormal frame across the axis, to walk round the two rims.
    Vec3 u = glm::normalize(glm::cross(c.axis, Vec3{0.0, 0.0, 1.0}));
    Vec3 v = glm::cross(c.axis, u);
    Bounds sampled;
    int outside = 0;
    const int n = 3600;
    for (int i = 0; i < n; ++i) {
        double phi = 2.0 * kPi * i / n;
        Vec3 radial = r * (std::cos(phi) * u + std::sin(phi) * v);
        for (const Vec3& centre : {base, top}) {
            Vec3 p = centre + radial;
            bool inside = glm::all(glm::lessThanEqual(b.lo - kExact, p)) &&
                          glm::all(glm::lessThanEqual(p, b.hi + kExact));
            outside += inside ? 0 : 1;
            sampled.expand(p);
        }
    }
    // Every rim point lies inside the box (the side and caps lie between the rims)...
    CHECK(outside == 0);
    // ... and the box is no bigger than the rims need.
    for (int k = 0; k < 3; ++k) {
        CAPTURE(k);
        CHECK_THAT(b.lo[k], WithinAbs(sampled.lo[k], kBoundsTol));
        CHECK_THAT(b.hi[k], WithinAbs(sampled.hi[k], kBoundsTol));
    }
}

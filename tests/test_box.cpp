// Ray–box intersection: rays along the axes meet the exact faces; lines through edges and
// corners are a touch or a proper chord, never a lone entry; random lines agree with an
// inside test; faces, normals and bounds.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>

#include "geometry/shape.h"
#include "random_geometry.h"

using namespace strahl;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double kExact = 1e-12;  // answers that are exact up to a few roundings

// Away from the origin and of unequal sides, so no test passes by symmetry.
const Box kBox{Vec3{1.0, -2.0, 0.5}, Vec3{3.0, 1.0, 4.5}};

CrossingList crossings_of(const Box& b, const Ray& line) {
    CrossingList out;
    crossings(b, line, out);
    return out;
}

bool inside(const Box& b, const Vec3& p) {
    return glm::all(glm::lessThanEqual(b.lo, p)) && glm::all(glm::lessThanEqual(p, b.hi));
}

using strahl::testing::random_unit;
using strahl::testing::uniform;

}  // namespace

TEST_CASE("box: a solid named 'box'", "[box]") {
    CHECK(is_solid(Shape{kBox}));
    CHECK(std::string(shape_name(Shape{kBox})) == "box");
}

TEST_CASE("box: a ray along each axis through the centre hits the exact faces", "[box]") {
    const Vec3 c = 0.5 * (kBox.lo + kBox.hi);
    for (int axis = 0; axis < 3; ++axis) {
        for (double sign : {1.0, -1.0}) {
            CAPTURE(axis, sign);
            Vec3 dir{0.0};
            dir[axis] = sign;
            Ray ray{c - 10.0 * dir, dir};
            const double near_face = sign > 0.0 ? kBox.lo[axis] : kBox.hi[axis];
            const double far_face = sign > 0.0 ? kBox.hi[axis] : kBox.lo[axis];
            auto hit = first_hit(kBox, ray, Range::forward());
            REQUIRE(hit);
            CHECK(ray.at(hit->t)[axis] == near_face);
            CHECK(hit->part == box_face(axis, sign < 0.0));
            CrossingList x = crossings_of(kBox, ray);
            REQUIRE(x.size() == 2);
            CHECK(x[0].kind == CrossingKind::enter);
            CHECK(x[1].kind == CrossingKind::exit);
            CHECK(x[0].t == hit->t);
            CHECK(x[0].part == hit->part);
            CHECK(ray.at(x[1].t)[axis] == far_face);
            CHECK(x[1].part == box_face(axis, sign > 0.0));
            // From the centre, the ray leaves through the far face.
            auto out = first_hit(kBox, Ray{c, dir}, Range::forward());
            REQUIRE(out);
            CHECK(Ray{c, dir}.at(out->t)[axis] == far_face);
            CHECK(out->part == x[1].part);
        }
    }
}

TEST_CASE("box: the faces' parts name axis and end", "[box]") {
    CHECK(box_face(0, false) == Part::face_x_lo);
    CHECK(box_face(0, true) == Part::face_x_hi);
    CHECK(box_face(1, false) == Part::face_y_lo);
    CHECK(box_face(1, true) == Part::face_y_hi);
    CHECK(box_face(2, false) == Part::face_z_lo);
    CHECK(box_face(2, true) == Part::face_z_hi);
}

TEST_CASE("box: t is in units of the unnormalised direction, and the range is open", "[box]") {
    // The line x = 2, z = 1 along +y with speed 4: faces y = -2 and y = 1 at t = 3 and 3.75.
    Ray ray{Vec3{2.0, -14.0, 1.0}, Vec3{0.0, 4.0, 0.0}};
    auto hit = first_hit(kBox, ray, Range::forward());
    REQUIRE(hit);
    CHECK(hit->t == 3.0);
    CHECK_FALSE(first_hit(kBox, ray, Range{3.0, 3.75}));
    auto far = first_hit(kBox, ray, Range{3.0, 4.0});
    REQUIRE(far);
    CHECK(far->t == 3.75);
    CHECK_FALSE(first_hit(kBox, ray, Range{0.0, 2.9}));
    CHECK_FALSE(first_hit(kBox, Ray{ray.origin, -ray.dir}, Range::forward()));
}

TEST_CASE("box: an oblique ray meets the face it should", "[box]") {
    // From (0, 0, 1) towards (4, 0.5, 2): x reaches 1 at t = 0.25 (y = 0.125, z = 1.25).
    Ray ray{Vec3{0.0, 0.0, 1.0}, Vec3{4.0, 0.5, 1.0}};
    auto hit = first_hit(kBox, ray, Range::forward());
    REQUIRE(hit);
    CHECK_THAT(hit->t, WithinAbs(0.25, kExact));
    CHECK(hit->part == Part::face_x_lo);
    Vec3 point, normal;
    const OnSurface on = surface_at(kBox, ray.at(hit->t), hit->part);
    point = on.point, normal = on.normal;
    CHECK(normal == Vec3{-1.0, 0.0, 0.0});
    CHECK(point.x == 1.0);
    CHECK_THAT(point.y, WithinAbs(0.125, kExact));
    CHECK_THAT(point.z, WithinAbs(1.25, kExact));
    // It leaves through x = 3 at t = 0.75, before y or z reach their far faces.
    CrossingList x = crossings_of(kBox, ray);
    REQUIRE(x.size() == 2);
    CHECK_THAT(x[1].t, WithinAbs(0.75, kExact));
    CHECK(x[1].part == Part::face_x_hi);
}

TEST_CASE("box: lines through an edge or a corner touch once", "[box]") {
    SECTION("across the edge x = 3, y = 1") {
        Ray line{Vec3{2.0, 2.0, 1.0}, Vec3{1.0, -1.0, 0.0}};
        CHECK_FALSE(first_hit(kBox, line, Range::universe()));
        CrossingList x = crossings_of(kBox, line);
        REQUIRE(x.size() == 1);
        CHECK(x[0].kind == CrossingKind::touch);
        CHECK_THAT(x[0].t, WithinAbs(1.0, kExact));
    }
    SECTION("through the corner (3, 1, 4.5)") {
        Ray line{Vec3{4.0, 0.0, 5.5}, Vec3{-1.0, 1.0, -1.0}};
        CHECK_FALSE(first_hit(kBox, line, Range::universe()));
        CrossingList x = crossings_of(kBox, line);
        REQUIRE(x.size() == 1);
        CHECK(x[0].kind == CrossingKind::touch);
    }
    SECTION("a line along an edge runs on the surface: an entry and an exit") {
        Ray line{Vec3{0.0, 1.0, 4.5}, Vec3{1.0, 0.0, 0.0}};
        CrossingList x = crossings_of(kBox, line);
        REQUIRE(x.size() == 2);
        CHECK(x[0].kind == CrossingKind::enter);
        CHECK(x[0].t == 1.0);
        CHECK(x[1].kind == CrossingKind::exit);
        CHECK(x[1].t == 3.0);
    }
    SECTION("just beside an edge: nothing, or a chord through the corner region") {
        Ray outside{Vec3{2.0, 2.0 + 1e-9, 1.0}, Vec3{1.0, -1.0, 0.0}};
        CHECK(crossings_of(kBox, outside).empty());
        Ray inside_edge{Vec3{2.0, 2.0 - 1e-3, 1.0}, Vec3{1.0, -1.0, 0.0}};
        CrossingList x = crossings_of(kBox, inside_edge);
        REQUIRE(x.size() == 2);
        CHECK(x[0].part == Part::face_y_hi);
        CHECK(x[1].part == Part::face_x_hi);
    }
}

TEST_CASE("box: random lines through edges and corners never enter alone", "[box]") {
    // Why: volume mode sums enter-exit spans; a line through an edge where the entering and
    // leaving face meet must give both ends or a touch, whatever the rounding.
    std::mt19937_64 rng(0xb0c5);
    int touches = 0, chords = 0;
    for (int i = 0; i < 20000; ++i) {
        CAPTURE(i);
        // A point on an edge (two coordinates at a face) or a corner (all three).
        Vec3 p;
        for (int k = 0; k < 3; ++k) p[k] = uniform(rng, kBox.lo[k], kBox.hi[k]);
        int fixed = i % 4 == 0 ? 3 : 2;
        int skip = static_cast<int>(uniform(rng, 0.0, 3.0));
        for (int k = 0, n = 0; k < 3 && n < fixed; ++k) {
            if (fixed == 2 && k == skip) continue;
            p[k] = uniform(rng) < 0.5 ? kBox.lo[k] : kBox.hi[k];
            ++n;
        }
        Vec3 d = random_unit(rng) * uniform(rng, 0.1, 10.0);
        Ray line{p - uniform(rng, -5.0, 5.0) * d, d};
        CrossingList x = crossings_of(kBox, line);
        REQUIRE(x.size() <= 2);
        if (x.size() == 1) {
            CHECK(x[0].kind == CrossingKind::touch);
            CHECK_FALSE(first_hit(kBox, line, Range::universe()));
            ++touches;
        } else if (x.size() == 2) {
            CHECK(x[0].kind == CrossingKind::enter);
            CHECK(x[1].kind == CrossingKind::exit);
            CHECK(x[0].t < x[1].t);
            ++chords;
        }
    }
    CHECK(touches > 1000);  // guard: both outcomes happen
    CHECK(chords > 1000);
}

TEST_CASE("box: crossings of random lines agree with an inside test and with first_hit", "[box]") {
    std::mt19937_64 rng(0xb0c6);
    int chords = 0;
    for (int i = 0; i < 5000; ++i) {
        CAPTURE(i);
        Vec3 lo{uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2)};
        Box b{lo, lo + Vec3{uniform(rng, 0.1, 3), uniform(rng, 0.1, 3), uniform(rng, 0.1, 3)}};
        Vec3 centre = 0.5 * (b.lo + b.hi);
        Vec3 origin = centre + 6.0 * random_unit(rng);
        // Aimed near the box, a little beyond it, so most lines cut it and some miss.
        Vec3 target =
            centre + 0.6 * (b.hi - b.lo) *
                         Vec3{uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)};
        Ray line{origin, target - origin};
        CrossingList x = crossings_of(b, line);
        REQUIRE(x.size() <= 2);
        if (x.size() == 1) CHECK(x[0].kind == CrossingKind::touch);
        if (x.size() != 2) {
            CHECK_FALSE(first_hit(b, line, Range::universe()));
            continue;
        }
        ++chords;
        CHECK(x[0].kind == CrossingKind::enter);
        CHECK(x[1].kind == CrossingKind::exit);
        double step = 1e-9 / glm::length(line.dir);
        CHECK(inside(b, line.at(0.5 * (x[0].t + x[1].t))));
        CHECK_FALSE(inside(b, line.at(x[0].t - step)));
        CHECK_FALSE(inside(b, line.at(x[1].t + step)));
        // The crossing points lie on the faces their parts name.
        for (const Crossing& c : x) {
            Vec3 point, normal;
            const OnSurface on = surface_at(b, line.at(c.t), c.part);
            point = on.point, normal = on.normal;
            CHECK(glm::length(point - line.at(c.t)) <= kExact * 10.0);
            CHECK((glm::dot(normal, line.dir) < 0.0) == (c.kind == CrossingKind::enter));
        }
        // Both queries agree: first_hit is the first crossing within the range.
        auto all = first_hit(b, line, Range::universe());
        REQUIRE(all);
        CHECK(all->t == x[0].t);
        CHECK(all->part == x[0].part);
        double mid = 0.5 * (x[0].t + x[1].t);
        auto later = first_hit(b, line, Range{mid, kInfinity});
        REQUIRE(later);
        CHECK(later->t == x[1].t);
        CHECK(later->part == x[1].part);
    }
    CHECK(chords > 3000);
}

TEST_CASE("box: a thin slab seen face on is a chord, not a touch", "[box]") {
    // The touch threshold scales with the smallest side, so a sheet 1e-7 thick stays solid.
    Box sheet{Vec3{0.0, 0.0, 0.0}, Vec3{1.0, 1.0, 1e-7}};
    Ray ray{Vec3{0.5, 0.5, -1.0}, Vec3{0.0, 0.0, 1.0}};
    CrossingList x = crossings_of(sheet, ray);
    REQUIRE(x.size() == 2);
    CHECK(x[0].kind == CrossingKind::enter);
    CHECK_THAT(x[1].t - x[0].t, WithinAbs(1e-7, kExact));
    REQUIRE(first_hit(sheet, ray, Range::forward()));
}

TEST_CASE("box: lines parallel to faces", "[box]") {
    SECTION("inside the slabs of two axes: the chord along the third") {
        Ray line{Vec3{2.0, 0.0, 0.0}, Vec3{0.0, 0.0, 2.0}};
        CrossingList x = crossings_of(kBox, line);
        REQUIRE(x.size() == 2);
        CHECK(x[0].t == 0.25);
        CHECK(x[0].part == Part::face_z_lo);
        CHECK(x[1].t == 2.25);
        CHECK(x[1].part == Part::face_z_hi);
    }
    SECTION("outside one slab: nothing, with either sign of zero") {
        for (double zero : {0.0, -0.0}) {
            Ray line{Vec3{3.5, 0.0, 0.0}, Vec3{zero, zero, 1.0}};
            CHECK(crossings_of(kBox, line).empty());
            CHECK_FALSE(first_hit(kBox, line, Range::universe()));
        }
    }
    SECTION("a zero direction meets nothing") {
        CHECK(crossings_of(kBox, Ray{Vec3{2.0, 0.0, 1.0}, Vec3{0.0}}).empty());
    }
}

TEST_CASE("box: surface_at projects onto the named face, or the nearest one", "[box]") {
    Vec3 point, normal;
    const OnSurface on = surface_at(kBox, Vec3{3.0 + 1e-9, 0.25, 2.0}, Part::face_x_hi);
    point = on.point, normal = on.normal;
    CHECK(point == Vec3{3.0, 0.25, 2.0});
    CHECK(normal == Vec3{1.0, 0.0, 0.0});
    // A point near an edge, slightly outside both faces: clamped onto the named face.
    const OnSurface on_edge = surface_at(kBox, Vec3{2.0, 1.0 + 1e-9, 4.5 + 1e-9}, Part::face_z_hi);
    point = on_edge.point, normal = on_edge.normal;
    CHECK(point == Vec3{2.0, 1.0, 4.5});
    CHECK(normal == Vec3{0.0, 0.0, 1.0});
    const OnSurface on_nearest = surface_at(kBox, Vec3{2.0, -1.9, 3.0}, Part::surface);
    point = on_nearest.point, normal = on_nearest.normal;
    CHECK(point == Vec3{2.0, -2.0, 3.0});
    CHECK(normal == Vec3{0.0, -1.0, 0.0});
}

TEST_CASE("box: bounds are the box itself", "[box]") {
    Bounds b = bounds(Shape{kBox});
    CHECK(b.lo == kBox.lo);
    CHECK(b.hi == kBox.hi);
    CHECK(b.finite());
}

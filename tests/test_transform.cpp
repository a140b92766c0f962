// Transformed shapes: against the untransformed shape they are equivalent to (random rays, both
// queries, normals), an ellipsoid against its closed forms, and the rules of composition,
// bounds, mirrors and names.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "geometry/shape.h"
#include "random_geometry.h"

using namespace strahl;
using Catch::Matchers::WithinAbs;

namespace {

constexpr int kRays = 5000;
constexpr double kTRel = 1e-9;       // t from the two paths, relative to the shape's size
constexpr double kNormalAbs = 1e-8;  // the normals from the two paths
constexpr double kExact = 1e-12;

using strahl::testing::random_unit;
using strahl::testing::uniform;

/// A rigid motion with a uniform scale: a sphere stays a sphere, a cylinder a cylinder.
Affine random_similarity(std::mt19937_64& rng, double scale) {
    return translation(Vec3{uniform(rng, -5, 5), uniform(rng, -5, 5), uniform(rng, -5, 5)}) *
           rotation(random_unit(rng), uniform(rng, -180, 180)) * scaling(Vec3{scale});
}

std::string describe(const Ray& r) {
    std::ostringstream os;
    os.precision(17);
    os << "ray (" << r.origin.x << ", " << r.origin.y << ", " << r.origin.z << ") + t (" << r.dir.x
       << ", " << r.dir.y << ", " << r.dir.z << ")";
    return os.str();
}

struct Agreement {
    int rays = 0, hits = 0, crossings = 0, wrong = 0;
    std::string first_failure;

    void fail(const std::string& what, const Ray& r) {
        if (wrong++ == 0) first_failure = what + ": " + describe(r);
    }
};

/// Both queries and the surface of `placed` against `plain` (the same solid) on random rays
/// aimed at a ball of radius `size` around `centre`. Parts are not compared: a turned box's
/// faces swap names.
Agreement agree(const Shape& placed, const Shape& plain, const Vec3& centre, double size,
                std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    Agreement a;
    const double tol = kTRel * size;
    for (int i = 0; i < kRays; ++i) {
        Vec3 origin = centre + 3.0 * size * random_unit(rng);
        Vec3 target = centre + 1.5 * size * uniform(rng) * random_unit(rng);
        // Unnormalised directions of any length: t must still mean the same in both.
        Ray ray{origin, uniform(rng, 0.2, 3.0) * (target - origin)};
        if (i % 3 == 0) ray.origin = centre + 0.5 * size * random_unit(rng);  // often inside
        ++a.rays;
        double len = glm::length(ray.dir);
        auto h1 = first_hit(placed, ray, Range::forward());
        auto h2 = first_hit(plain, ray, Range::forward());
        if (h1.has_value() != h2.has_value() || (h1 && std::abs(h1->t - h2->t) * len > tol)) {
            a.fail("first_hit differs", ray);
            continue;
        }
        if (h1) {
            ++a.hits;
            Vec3 p1, n1, p2, n2;
            const OnSurface on_p1 = surface_at(placed, ray.at(h1->t), h1->part, h1->element);
            p1 = on_p1.point, n1 = on_p1.normal;
            const OnSurface on_p2 = surface_at(plain, ray.at(h2->t), h2->part, h2->element);
            p2 = on_p2.point, n2 = on_p2.normal;
            if (glm::length(p1 - p2) > tol || glm::length(n1 - n2) > kNormalAbs)
                a.fail("surface_at differs", ray);
        }
        CrossingList x1, x2;
        crossings(placed, ray, x1);
        crossings(plain, ray, x2);
        bool same = x1.size() == x2.size();
        for (size_t k = 0; same && k < x1.size(); ++k)
            same = x1[k].kind == x2[k].kind && std::abs(x1[k].t - x2[k].t) * len <= tol;
        if (!same) a.fail("crossings differ", ray);
        a.crossings += static_cast<int>(x1.size());
    }
    return a;
}

void check(const Agreement& a) {
    INFO(a.rays << " rays, " << a.hits << " hits, " << a.crossings << " crossings");
    INFO(a.first_failure);
    CHECK(a.wrong == 0);
    CHECK(a.hits > a.rays / 4);
}

}  // namespace

TEST_CASE("transform: a moved, turned, scaled sphere is the sphere it lands on", "[transform]") {
    std::mt19937_64 rng(1);
    for (int n = 0; n < 4; ++n) {
        double s = uniform(rng, 0.3, 3.0);
        Affine m = random_similarity(rng, s);
        Shape placed = transformed(Sphere{Vec3{0.5, -0.2, 0.1}, 0.8}, m);
        Sphere plain{m.point(Vec3{0.5, -0.2, 0.1}), 0.8 * s};
        check(agree(placed, plain, plain.center, plain.radius, 100 + static_cast<unsigned>(n)));
    }
}

TEST_CASE("transform: a cylinder and a torus, turned and scaled", "[transform]") {
    std::mt19937_64 rng(2);
    for (int n = 0; n < 3; ++n) {
        double s = uniform(rng, 0.3, 3.0);
        Affine m = random_similarity(rng, s);
        Vec3 base{0.1, 0.2, -0.3}, top{0.4, 1.7, 0.2};
        for (CylinderKind kind : {CylinderKind::capped, CylinderKind::infinite}) {
            Shape placed = transformed(make_cylinder(base, top, 0.6, kind), m);
            Cylinder plain = make_cylinder(m.point(base), m.point(top), 0.6 * s, kind);
            INFO(to_string(kind));
            check(agree(placed, plain, m.point(0.5 * (base + top)), 1.5 * s,
                        200 + static_cast<unsigned>(n)));
        }
        Torus t{Vec3{0.3, 0.0, 0.2}, glm::normalize(Vec3{1, 2, 0.5}), 1.2, 0.35};
        Torus plain_torus{m.point(t.center), glm::normalize(m.vector(t.axis)), t.major * s,
                          t.minor * s};
        check(agree(transformed(t, m), plain_torus, plain_torus.center, 1.6 * s,
                    300 + static_cast<unsigned>(n)));
    }
    SECTION("stretching a cylinder along its axis makes it longer, not wider") {
        Cylinder c = make_cylinder(Vec3{0.0}, Vec3{0, 1, 0}, 0.5, CylinderKind::capped);
        Shape placed = transformed(c, scaling(Vec3{1, 3, 1}));
        Cylinder plain = make_cylinder(Vec3{0.0}, Vec3{0, 3, 0}, 0.5, CylinderKind::capped);
        check(agree(placed, plain, Vec3{0, 1.5, 0}, 1.6, 400));
    }
}

TEST_CASE("transform: a box turned by quarter turns and scaled is an axis-aligned box",
          "[transform]") {
    Box b{Vec3{-1, 0, 0.5}, Vec3{2, 1, 1.5}};
    // x → y, y → -x under a quarter turn about z, then x stretched by 2 and a move.
    Affine m =
        translation(Vec3{3, -1, 2}) * scaling(Vec3{2, 1, 0.5}) * rotation(Vec3{0, 0, 1}, 90.0);
    CHECK(m.linear[0] == Vec3{0, 1, 0});  // the quarter turn is exact
    Bounds moved = bounds(transformed(b, m));
    Box plain{moved.lo, moved.hi};
    CHECK(plain.lo == Vec3{3 - 2 * 1, -1 - 1, 2 + 0.25});  // x from -y, y from x
    CHECK(plain.hi == Vec3{3 - 0, -1 + 2, 2 + 0.75});
    check(agree(transformed(b, m), plain, 0.5 * (plain.lo + plain.hi), 2.0, 500));
}

TEST_CASE("transform: a sphere scaled by a, b, c is the ellipsoid", "[transform]") {
    const Vec3 axes{2.0, 0.5, 1.25};
    const Vec3 centre{1, -1, 3};
    Shape e = transformed(Sphere{Vec3{0.0}, 1.0}, translation(centre) * scaling(axes));
    std::mt19937_64 rng(3);
    int hits = 0, wrong = 0;
    for (int i = 0; i < kRays; ++i) {
        Vec3 origin = centre + 4.0 * random_unit(rng);
        Ray ray{origin, uniform(rng, 0.5, 2.0) * (centre + 1.5 * random_unit(rng) - origin)};
        // (x/a)² + (y/b)² + (z/c)² = 1 along the ray: a quadratic in t.
        Vec3 o = (ray.origin - centre) / axes, d = ray.dir / axes;
        double qa = glm::dot(d, d), qb = glm::dot(o, d), qc = glm::dot(o, o) - 1.0;
        double disc = qb * qb - qa * qc;
        auto hit = first_hit(e, ray, Range::forward());
        if (disc < -1e-9 * qa) {  // a clear miss
            wrong += hit ? 1 : 0;
            continue;
        }
        if (disc <= 1e-9 * qa) continue;  // too near a tangent to call
        double t_near = (-qb - std::sqrt(disc)) / qa;
        if (!hit || std::abs(hit->t - t_near) > 1e-10 * std::abs(t_near)) {
            ++wrong;
            continue;
        }
        ++hits;
        Vec3 point, normal;
        const OnSurface on = surface_at(e, ray.at(hit->t), hit->part);
        point = on.point, normal = on.normal;
        Vec3 q = point - centre;
        // On the surface, and the normal is the gradient (x/a², y/b², z/c²), normalised.
        Vec3 u = q / axes;
        Vec3 expected = glm::normalize(q / (axes * axes));
        if (std::abs(glm::dot(u, u) - 1.0) > 1e-12 || glm::length(normal - expected) > 1e-12)
            ++wrong;
    }
    CHECK(wrong == 0);
    CHECK(hits > kRays / 4);
    Bounds b = bounds(e);
    CHECK(glm::length(b.lo - (centre - axes)) <= kExact);
    CHECK(glm::length(b.hi - (centre + axes)) <= kExact);
}

TEST_CASE("transform: chains compose into one map", "[transform]") {
    Affine a = rotation(Vec3{1, 0, 0}, 30.0) * scaling(Vec3{1, 2, 3});
    Affine b = translation(Vec3{0, 5, 0}) * rotation(Vec3{0, 0, 1}, 45.0);
    Shape twice = transformed(transformed(Box{}, a), b);
    const auto* t = std::get_if<Transformed>(&twice);
    REQUIRE(t);
    CHECK(std::holds_alternative<Box>(*t->shape));  // never a Transformed inside a Transformed
    Affine once = to_world(*t);
    Affine expected = b * a;
    for (int c = 0; c < 3; ++c) CHECK(glm::length(once.linear[c] - expected.linear[c]) <= 1e-12);
    CHECK(glm::length(once.offset - expected.offset) <= 1e-12);
    // Composition is in order: the translation last moves the origin to (0, 5, 0).
    CHECK(glm::length(once.point(Vec3{0.0}) - Vec3{0, 5, 0}) <= 1e-12);
}

TEST_CASE("transform: affine maps", "[transform]") {
    SECTION("rotation follows the right-hand rule, exact at quarter turns") {
        Affine r = rotation(Vec3{0, 0, 1}, 90.0);
        CHECK(r.vector(Vec3{1, 0, 0}) == Vec3{0, 1, 0});
        CHECK(rotation(Vec3{0, 1, 0}, -270.0).vector(Vec3{0, 0, 1}) == Vec3{1, 0, 0});
        CHECK(rotation(Vec3{1, 0, 0}, 180.0).vector(Vec3{0, 1, 0}) == Vec3{0, -1, 0});
        Affine r120 = rotation(glm::normalize(Vec3{1, 1, 1}), 120.0);  // cycles the axes
        CHECK(glm::length(r120.vector(Vec3{1, 0, 0}) - Vec3{0, 1, 0}) <= kExact);
    }
    SECTION("inverse undoes the map") {
        Affine m =
            translation(Vec3{1, 2, 3}) * rotation(Vec3{0, 1, 0}, 33.0) * scaling(Vec3{2, -0.5, 4});
        Vec3 p{0.3, -7, 2};
        CHECK(glm::length(inverse(m).point(m.point(p)) - p) <= kExact);
        CHECK(glm::length((m * inverse(m)).point(p) - p) <= kExact);
    }
}

TEST_CASE("transform: a mirror keeps the normals outward and entries entries", "[transform]") {
    Shape mirrored = transformed(Sphere{Vec3{1, 0, 0}, 1.0}, scaling(Vec3{-1, 1, 1}));
    Ray ray{Vec3{-5, 0, 0}, Vec3{1, 0, 0}};  // meets the mirrored sphere on [-2, 0]
    CrossingList x;
    crossings(mirrored, ray, x);
    REQUIRE(x.size() == 2);
    CHECK(x[0].kind == CrossingKind::enter);
    CHECK_THAT(x[0].t, WithinAbs(3.0, kExact));
    CHECK(x[1].kind == CrossingKind::exit);
    Vec3 point, normal;
    const OnSurface on = surface_at(mirrored, ray.at(x[0].t), x[0].part);
    point = on.point, normal = on.normal;
    CHECK(glm::length(normal - Vec3{-1, 0, 0}) <= kExact);
    CHECK(glm::length(point - Vec3{-2, 0, 0}) <= kExact);
}

TEST_CASE("transform: bounds, names and solidity", "[transform]") {
    Affine turn = rotation(Vec3{0, 0, 1}, 45.0);
    Bounds b = bounds(transformed(Box{Vec3{-1.0}, Vec3{1.0}}, turn));
    CHECK_THAT(b.hi.x, WithinAbs(std::sqrt(2.0), kExact));
    CHECK_THAT(b.hi.z, WithinAbs(1.0, kExact));
    CHECK_FALSE(bounds(transformed(Plane{}, turn)).finite());
    Shape open = transformed(make_cylinder(Vec3{0.0}, Vec3{0, 1, 0}, 1, CylinderKind::open), turn);
    CHECK(std::string(shape_name(open)) == "cylinder");
    CHECK_FALSE(is_solid(open));
    CHECK(is_solid(transformed(Torus{}, turn)));
    CHECK(std::holds_alternative<Box>(untransformed(transformed(Box{}, turn))));
}

TEST_CASE("transform: a triangle's smooth normal turns with it", "[transform]") {
    Triangle tri{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}};
    tri.n0 = tri.n1 = tri.n2 = glm::normalize(Vec3{0, 1, 1});
    tri.has_normals = true;
    Shape placed = transformed(tri, rotation(Vec3{1, 0, 0}, 90.0));  // y → z, z → -y
    Vec3 n = shading_normal(placed, Vec3{0.2, 0.0, 0.2}, Vec3{0, -1, 0});
    // (0, 1, 1) turned a quarter about x is (0, -1, 1); on the side of the geometric normal.
    CHECK(glm::length(n - glm::normalize(Vec3{0, -1, 1})) <= kExact);
}

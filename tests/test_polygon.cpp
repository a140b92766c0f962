// Ray–polygon intersection: convex and concave outlines (an L, a star, a 144-vertex gear like
// SPD's), the Newell normal's orientation, crossings by side, bounds, and rays through
// vertices and edges.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "geometry/shape.h"

using namespace strahl;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double kExact = 1e-12;      // answers that are exact up to a few roundings
constexpr double kOutlineGap = 1e-9;  // points this near the outline are not judged

/// The polygon with 2D outline `xy` placed in the plane through `origin` spanned by the
/// orthonormal u and v: (x, y) -> origin + x u + y v. Counter-clockwise in (x, y) means the
/// front faces u × v.
std::vector<Vec3> place(const std::vector<Vec2>& xy, const Vec3& origin, const Vec3& u,
                        const Vec3& v) {
    std::vector<Vec3> out;
    for (const Vec2& p : xy) out.push_back(origin + p.x * u + p.y * v);
    return out;
}

std::vector<Vec3> in_xy(const std::vector<Vec2>& xy) {
    return place(xy, Vec3{0.0}, Vec3{1.0, 0.0, 0.0}, Vec3{0.0, 1.0, 0.0});
}

/// A ray straight down onto the plane z = 0 at (x, y), from z = 5.
Ray down_at(double x, double y) {
    return Ray{Vec3{x, y, 5.0}, Vec3{0.0, 0.0, -1.0}};
}

bool hits(const Polygon& poly, const Ray& ray) {
    return first_hit(poly, ray, Range::universe()).has_value();
}

double distance(const Vec3& a, const Vec3& b) {
    return glm::length(a - b);
}

/// The winding number of the 2D outline around q, by summing the angles its edges subtend: an
/// independent inside test (for a simple outline, inside means winding ±1).
int winding(const std::vector<Vec2>& poly, const Vec2& q) {
    double total = 0.0;
    for (size_t i = 0; i < poly.size(); ++i) {
        Vec2 a = poly[i] - q, b = poly[(i + 1) % poly.size()] - q;
        total += std::atan2(a.x * b.y - a.y * b.x, glm::dot(a, b));
    }
    return static_cast<int>(std::lround(total / (2.0 * kPi)));
}

double distance_to_outline(const std::vector<Vec2>& poly, const Vec2& q) {
    double best = kInfinity;
    for (size_t i = 0; i < poly.size(); ++i) {
        Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
        double s = std::clamp(glm::dot(q - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
        best = std::min(best, glm::length(q - (a + s * (b - a))));
    }
    return best;
}

/// A gear outline like SPD's gears faces: 36 teeth of 4 vertices each (144 in all),
/// counter-clockwise; teeth reach r_outer, the valleys between them are chords at r_inner.
std::vector<Vec2> gear(double r_inner, double r_outer) {
    std::vector<Vec2> out;
    const int teeth = 36;
    const double w = 2.0 * kPi / teeth;
    for (int k = 0; k < teeth; ++k) {
        double a = k * w;
        for (auto [r, f] : {std::pair{r_inner, 0.0}, std::pair{r_outer, 0.1},
                            std::pair{r_outer, 0.4}, std::pair{r_inner, 0.5}})
            out.push_back(Vec2{r * std::cos(a + f * w), r * std::sin(a + f * w)});
    }
    return out;
}

// The L: the unit-wide strips along the x and y axes, 3 long, notch at [1, 3] x [1, 3].
const std::vector<Vec2> kL{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};

}  // namespace

TEST_CASE("polygon: a convex square is hit inside and missed outside", "[polygon]") {
    Polygon sq = make_polygon(in_xy({{0, 0}, {2, 0}, {2, 2}, {0, 2}}));
    auto hit = first_hit(sq, down_at(1.0, 0.5), Range::forward());
    REQUIRE(hit);
    CHECK(hit->part == Part::surface);
    CHECK_THAT(hit->t, WithinAbs(5.0, kExact));
    CHECK(hits(sq, down_at(1.9, 1.9)));
    CHECK_FALSE(hits(sq, down_at(2.1, 1.0)));
    CHECK_FALSE(hits(sq, down_at(1.0, -0.1)));
    CHECK_FALSE(hits(sq, down_at(-5.0, 1.0)));

    SECTION("the range is an open interval") {
        CHECK_FALSE(first_hit(sq, down_at(1.0, 1.0), Range{5.0, 10.0}));
        CHECK_FALSE(first_hit(sq, down_at(1.0, 1.0), Range{0.0, 5.0}));
    }
    SECTION("a ray parallel to the plane misses, even inside the outline's plane") {
        Ray edge_on{Vec3{-1.0, 1.0, 0.0}, Vec3{1.0, 0.0, 0.0}};
        CHECK_FALSE(hits(sq, edge_on));
        CrossingList x;
        crossings(sq, edge_on, x);
        CHECK(x.empty());
    }
    SECTION("an oblique ray with an unnormalised direction") {
        // From (1, 1, 4) along (0.25, -0.25, -2): z = 0 at t = 2, at (1.5, 0.5).
        Ray ray{Vec3{1.0, 1.0, 4.0}, Vec3{0.25, -0.25, -2.0}};
        auto h = first_hit(sq, ray, Range::forward());
        REQUIRE(h);
        CHECK_THAT(h->t, WithinAbs(2.0, kExact));
        CHECK_THAT(distance(ray.at(h->t), Vec3{1.5, 0.5, 0.0}), WithinAbs(0.0, kExact));
    }
}

TEST_CASE("polygon: a concave L misses in its notch", "[polygon]") {
    Polygon l = make_polygon(in_xy(kL));
    CHECK(hits(l, down_at(0.5, 0.5)));        // the corner square
    CHECK(hits(l, down_at(2.5, 0.5)));        // along the x arm
    CHECK(hits(l, down_at(0.5, 2.5)));        // along the y arm
    CHECK_FALSE(hits(l, down_at(2.0, 2.0)));  // the notch
    CHECK_FALSE(hits(l, down_at(1.1, 1.1)));  // just inside the notch corner
    CHECK(hits(l, down_at(0.9, 0.9)));        // just outside it
    CHECK_FALSE(hits(l, down_at(2.9, 2.9)));
    // The polygon's area by Newell: 3 + 2 = 5.
    CHECK_THAT(polygon_area(in_xy(kL)), WithinAbs(5.0, kExact));
}

TEST_CASE("polygon: a five-pointed star misses between its arms", "[polygon]") {
    // Tips at radius 1, inner corners at radius 0.4, the first tip on +y.
    std::vector<Vec2> star;
    for (int k = 0; k < 10; ++k) {
        double a = 0.5 * kPi + k * kPi / 5.0;
        double r = k % 2 == 0 ? 1.0 : 0.4;
        star.push_back(Vec2{r * std::cos(a), r * std::sin(a)});
    }
    Polygon s = make_polygon(in_xy(star));
    CHECK(s.normal == Vec3{0.0, 0.0, 1.0});
    CHECK(hits(s, down_at(0.0, 0.0)));  // the centre
    CHECK(hits(s, down_at(0.0, 0.9)));  // near the top tip
    CHECK_FALSE(hits(s, down_at(0.0, 1.05)));
    // Along the direction of an inner corner, beyond it: between two arms.
    double a = 0.5 * kPi + kPi / 5.0;
    CHECK(hits(s, down_at(0.3 * std::cos(a), 0.3 * std::sin(a))));
    CHECK_FALSE(hits(s, down_at(0.6 * std::cos(a), 0.6 * std::sin(a))));
    CHECK_FALSE(hits(s, down_at(0.9 * std::cos(a), 0.9 * std::sin(a))));
}

TEST_CASE("polygon: a 144-vertex gear agrees with a winding-number test", "[polygon]") {
    // Why: SPD's gears are concave 144-gons; a triangle fan or a convexity assumption fills
    // the valleys between the teeth. The gear is placed in three oblique planes so each
    // axis is dropped once for the 2D test.
    const std::vector<Vec2> outline = gear(0.8, 1.0);
    REQUIRE(outline.size() == 144);
    const Vec3 normals[] = {glm::normalize(Vec3{0.9, 0.3, -0.2}),
                            glm::normalize(Vec3{-0.2, 0.95, 0.3}),
                            glm::normalize(Vec3{0.3, -0.1, -0.9})};
    std::mt19937_64 rng(144);
    std::uniform_real_distribution<double> u(-1.2, 1.2);
    for (int axis = 0; axis < 3; ++axis) {
        CAPTURE(axis);
        const Vec3 n = normals[axis];
        const Vec3 uu = glm::normalize(glm::cross(n, Vec3{0.3, 0.5, 0.7}));
        const Vec3 vv = glm::cross(n, uu);
        const Vec3 origin{1.0, -2.0, 3.0};
        Polygon g = make_polygon(place(outline, origin, uu, vv));
        CHECK(g.drop_axis == axis);
        CHECK_THAT(distance(g.normal, n), WithinAbs(0.0, kExact));
        int judged = 0, inside = 0, in_valleys = 0;
        for (int i = 0; i < 4000; ++i) {
            Vec2 q{u(rng), u(rng)};
            if (distance_to_outline(outline, q) < kOutlineGap) continue;
            ++judged;
            bool expected = winding(outline, q) != 0;
            inside += expected ? 1 : 0;
            double rho = glm::length(q);
            in_valleys += !expected && rho < 1.0 && rho > 0.8 ? 1 : 0;
            // From either side, along an oblique direction.
            Vec3 p = origin + q.x * uu + q.y * vv;
            Vec3 d = glm::normalize((i % 2 == 0 ? -1.0 : 1.0) * n + 0.5 * uu - 0.3 * vv);
            Ray ray{p - 3.0 * d, d};
            auto hit = first_hit(g, ray, Range::forward());
            CAPTURE(q.x, q.y);
            REQUIRE(hit.has_value() == expected);
            if (hit) CHECK_THAT(hit->t, WithinAbs(3.0, kExact));
        }
        CHECK(judged > 3900);
        CHECK(in_valleys > 20);  // guard: the valleys are really tested
        CHECK(inside > 1000);
    }
}

TEST_CASE("polygon: the Newell normal follows the right-hand rule", "[polygon]") {
    SECTION("counter-clockwise seen from +z faces +z, reversed faces -z") {
        std::vector<Vec2> sq{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
        CHECK(make_polygon(in_xy(sq)).normal == Vec3{0.0, 0.0, 1.0});
        std::vector<Vec2> rev(sq.rbegin(), sq.rend());
        CHECK(make_polygon(in_xy(rev)).normal == Vec3{0.0, 0.0, -1.0});
    }
    SECTION("an oblique plane: u x v for a counter-clockwise outline in (u, v)") {
        Vec3 u = glm::normalize(Vec3{1.0, 2.0, -1.0});
        Vec3 v = glm::normalize(glm::cross(Vec3{0.0, 0.0, 1.0}, u));
        Polygon p = make_polygon(place(kL, Vec3{5.0, 5.0, 5.0}, u, v));
        CHECK_THAT(distance(p.normal, glm::cross(u, v)), WithinAbs(0.0, kExact));
        CHECK_THAT(glm::length(p.normal), WithinAbs(1.0, kExact));
    }
    SECTION("concave, starting at the reflex corner: still the outline's normal") {
        // NFF's rule (v1 - v0) × (v2 - v1) would give -z here: the first corner, (1, 1), turns
        // clockwise. Newell's sum over all edges gives the right +z.
        std::vector<Vec2> from_reflex{{3, 1}, {1, 1}, {1, 3}, {0, 3}, {0, 0}, {3, 0}};
        std::vector<Vec3> v = in_xy(from_reflex);
        CHECK(glm::cross(v[1] - v[0], v[2] - v[1]).z < 0.0);
        Polygon p = make_polygon(v);
        CHECK(p.normal == Vec3{0.0, 0.0, 1.0});
        CHECK(hits(p, down_at(0.5, 2.5)));
        CHECK_FALSE(hits(p, down_at(2.0, 2.0)));
    }
    SECTION("surface_at gives the normal and projects onto the plane") {
        Polygon p = make_polygon(in_xy(kL));
        Vec3 point, normal;
        const OnSurface on = surface_at(p, Vec3{0.5, 0.5, 1e-3}, Part::surface);
        point = on.point, normal = on.normal;
        CHECK(normal == Vec3{0.0, 0.0, 1.0});
        CHECK_THAT(distance(point, Vec3{0.5, 0.5, 0.0}), WithinAbs(0.0, kExact));
    }
}

TEST_CASE("polygon: crossings are marked by the side the line comes from", "[polygon]") {
    Polygon l = make_polygon(in_xy(kL));  // normal +z
    CrossingList x;
    crossings(l, down_at(0.5, 0.5), x);  // from +z, against the normal
    REQUIRE(x.size() == 1);
    CHECK(x[0].kind == CrossingKind::enter);
    CHECK_THAT(x[0].t, WithinAbs(5.0, kExact));
    x.clear();
    crossings(l, Ray{Vec3{0.5, 0.5, -2.0}, Vec3{0.0, 0.0, 1.0}}, x);
    REQUIRE(x.size() == 1);
    CHECK(x[0].kind == CrossingKind::exit);
    CHECK_THAT(x[0].t, WithinAbs(2.0, kExact));
    SECTION("the whole line counts, behind the origin too") {
        x.clear();
        crossings(l, Ray{Vec3{0.5, 0.5, 2.0}, Vec3{0.0, 0.0, 1.0}}, x);
        REQUIRE(x.size() == 1);
        CHECK_THAT(x[0].t, WithinAbs(-2.0, kExact));
        CHECK_FALSE(first_hit(l, Ray{Vec3{0.5, 0.5, 2.0}, Vec3{0.0, 0.0, 1.0}}, Range::forward()));
    }
    SECTION("no crossing in the notch") {
        x.clear();
        crossings(l, down_at(2.0, 2.0), x);
        CHECK(x.empty());
    }
}

TEST_CASE("polygon: bounds are the vertices' extent", "[polygon]") {
    Vec3 u = glm::normalize(Vec3{1.0, 2.0, -1.0});
    Vec3 v = glm::normalize(glm::cross(Vec3{0.0, 0.0, 1.0}, u));
    std::vector<Vec3> verts = place(gear(0.8, 1.0), Vec3{5.0, -5.0, 2.0}, u, v);
    Polygon g = make_polygon(verts);
    Bounds b = bounds(g);
    Bounds expected;
    for (const Vec3& p : verts) expected.expand(p);
    CHECK(b.lo == expected.lo);
    CHECK(b.hi == expected.hi);
    CHECK(bounds(Shape{g}).lo == expected.lo);
    CHECK_FALSE(is_solid(Shape{g}));
    CHECK(std::string(shape_name(Shape{g})) == "polygon");
    SECTION("an axis-aligned polygon has a flat box") {
        Bounds flat = bounds(make_polygon(in_xy(kL)));
        CHECK(flat.lo == Vec3{0.0, 0.0, 0.0});
        CHECK(flat.hi == Vec3{3.0, 3.0, 0.0});
    }
}

TEST_CASE("polygon: rays through shared vertices and axis-parallel shared edges hit once",
          "[polygon]") {
    // Edges are half-open, so a grid of squares claims every point exactly once: a ray down
    // through an edge or a corner shared by neighbours hits exactly one of them.
    std::vector<Polygon> grid;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            grid.push_back(make_polygon(in_xy({{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}})));
    auto count = [&](double x, double y) {
        int n = 0;
        for (const Polygon& p : grid) n += hits(p, down_at(x, y)) ? 1 : 0;
        return n;
    };
    for (double x : {1.0, 2.0})
        for (double y : {0.25, 0.5, 1.0, 1.5, 2.0, 2.75}) {
            CAPTURE(x, y);
            CHECK(count(x, y) == 1);  // vertical edges and the corners on them
            CHECK(count(y, x) == 1);  // horizontal edges
        }
    SECTION("a ray through a corner of a lone square: two corners count, two do not") {
        // What the rule does on the outline itself: the corner (0, 0) is inside, (1, 1) not.
        const Polygon& first = grid[0];  // [0, 1] x [0, 1]
        CHECK(hits(first, down_at(0.0, 0.0)));
        CHECK_FALSE(hits(first, down_at(1.0, 1.0)));
        int corners = 0;
        for (auto [x, y] :
             {std::pair{0.0, 0.0}, std::pair{1.0, 0.0}, std::pair{1.0, 1.0}, std::pair{0.0, 1.0}})
            corners += hits(first, down_at(x, y)) ? 1 : 0;
        CHECK(corners == 1);
    }
    SECTION("the concave L and the square in its notch share two edges and a corner") {
        // Together they tile [0, 3]²; every point on the shared edges, the reflex corner
        // (1, 1) among them, belongs to exactly one of the two.
        Polygon l = make_polygon(in_xy(kL));
        Polygon notch = make_polygon(in_xy({{1, 1}, {3, 1}, {3, 3}, {1, 3}}));
        for (double s : {1.0, 1.25, 1.5, 2.0, 2.5, 2.75}) {
            CAPTURE(s);
            CHECK(hits(l, down_at(1.0, s)) + hits(notch, down_at(1.0, s)) == 1);
            CHECK(hits(l, down_at(s, 1.0)) + hits(notch, down_at(s, 1.0)) == 1);
        }
        CHECK_FALSE(hits(l, down_at(1.0, 1.0)));  // the reflex corner goes to the notch
    }
}

TEST_CASE("polygon: rays through a slanted shared edge hit exactly one of the two", "[polygon]") {
    // Two coplanar quadrilaterals sharing the edge from (0,0) to (1,3): a ray aimed at any
    // point of it must land in one polygon, never in both and never in neither.
    Polygon left = make_polygon({{-2, 0, 0}, {0, 0, 0}, {1, 3, 0}, {-2, 3, 0}});
    Polygon right = make_polygon({{0, 0, 0}, {3, 0, 0}, {3, 3, 0}, {1, 3, 0}});
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.01, 0.99);
    int both = 0, neither = 0;
    for (int i = 0; i < 100000; ++i) {
        double s = u(rng);
        Vec3 target{s, 3 * s, 0};
        Ray ray{Vec3{u(rng) - 0.5, u(rng) - 0.5, 5.0}, Vec3{0.0}};
        ray.dir = target - ray.origin;
        bool a = first_hit(left, ray, Range::forward()).has_value();
        bool b = first_hit(right, ray, Range::forward()).has_value();
        both += a && b;
        neither += !a && !b;
    }
    CHECK(both == 0);
    CHECK(neither == 0);
}

TEST_CASE("polygon: triangulate covers a concave outline exactly, once", "[polygon]") {
    // NFF's pp patches are polygons with normals, concave allowed, drawn as triangles: a fan
    // fills the valleys. Every outline below, in three oblique planes: n - 2 triangles facing
    // the outline's way, adding up to its area, and each point inside exactly one of them
    // when it is inside the outline, none when it is outside.
    const std::vector<Vec2> star = [] {
        std::vector<Vec2> out;
        for (int k = 0; k < 10; ++k) {
            double r = k % 2 == 0 ? 1.0 : 0.4, a = kPi / 2 + k * kPi / 5;
            out.push_back(Vec2{r * std::cos(a), r * std::sin(a)});
        }
        return out;
    }();
    const std::vector<Vec2> square{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    // A keyhole: round the outside, along a bridge to a hole, round the hole the other way and
    // back along the bridge, so two corners are visited twice (a square frame as one outline).
    const std::vector<Vec2> keyhole{{-1.5, -1.5}, {1.5, -1.5},  {1.5, 1.5},  {-1.5, 1.5},
                                    {-1.5, -1.5}, {-0.5, -0.5}, {-0.5, 0.5}, {0.5, 0.5},
                                    {0.5, -0.5},  {-0.5, -0.5}};
    std::mt19937_64 rng(3);
    for (const std::vector<Vec2>* outline : {&kL, &star, &square, &keyhole}) {
        const std::vector<Vec2> g = gear(0.8, 1.0);
        for (const auto* xy : {outline, &g}) {
            const Vec3 n = glm::normalize(Vec3{0.3, -0.9, 0.2});
            const Vec3 uu = glm::normalize(glm::cross(n, Vec3{0.3, 0.5, 0.7}));
            const Vec3 vv = glm::cross(n, uu);
            const std::vector<Vec3> v = place(*xy, Vec3{1.0, 2.0, -3.0}, uu, vv);
            const auto tris = triangulate(v);
            REQUIRE(tris.size() == xy->size() - 2);
            double area = 0.0;
            for (const auto& [a, b, c] : tris) {
                Vec3 cross = glm::cross(v[static_cast<size_t>(b)] - v[static_cast<size_t>(a)],
                                        v[static_cast<size_t>(c)] - v[static_cast<size_t>(a)]);
                CHECK(glm::dot(cross, n) > 0.0);
                area += 0.5 * glm::length(cross);
            }
            CHECK_THAT(area, WithinAbs(polygon_area(v), 1e-12 * (1.0 + area)));
            std::uniform_real_distribution<double> u(-3.2, 3.2);
            for (int i = 0; i < 2000; ++i) {
                Vec2 q{u(rng), u(rng)};
                if (distance_to_outline(*xy, q) < kOutlineGap) continue;
                int covering = 0;
                for (const auto& [a, b, c] : tris) {
                    const Vec2 pa = (*xy)[static_cast<size_t>(a)],
                               pb = (*xy)[static_cast<size_t>(b)],
                               pc = (*xy)[static_cast<size_t>(c)];
                    auto side = [&](Vec2 p0, Vec2 p1) {
                        return (p1.x - p0.x) * (q.y - p0.y) - (p1.y - p0.y) * (q.x - p0.x);
                    };
                    covering += side(pa, pb) > 0 && side(pb, pc) > 0 && side(pc, pa) > 0 ? 1 : 0;
                }
                CAPTURE(q.x, q.y);
                CHECK(covering == (winding(*xy, q) != 0 ? 1 : 0));
            }
        }
    }
    // A convex outline is cut into the fan from its first corner, as SPD's readers do.
    const auto fan = triangulate(in_xy(square));
    REQUIRE(fan.size() == 2);
    CHECK(fan[0] == std::array<int, 3>{0, 1, 2});
    CHECK(fan[1] == std::array<int, 3>{0, 2, 3});
}

// CSG: crossings on lines worked out by hand (union, intersection, difference, nesting,
// coincident faces, touches), then properties on random trees: first_hit is the first crossing
// in range, normals point out of the result, and the inside between crossings is the boolean of
// the leaves' insides.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/shape.h"
#include "random_geometry.h"
#include "scene/load.h"

using namespace strahl;
using Catch::Matchers::WithinAbs;
using K = CrossingKind;

namespace {

constexpr double kExact = 1e-12;

CrossingList along(const Shape& s, const Ray& line) {
    CrossingList out;
    crossings(s, line, out);
    return out;
}

/// Along +x from x = -5 on the axis through the centres: t = x + 5.
const Ray kAxis{Vec3{-5.0, 0.0, 0.0}, Vec3{1.0, 0.0, 0.0}};

Sphere ball(double x, double r) {
    return Sphere{Vec3{x, 0.0, 0.0}, r};
}

struct Expected {
    double x;
    CrossingKind kind;
    int element;
};

void check_crossings(const Shape& s, const Ray& line, const std::vector<Expected>& want) {
    CrossingList got = along(s, line);
    REQUIRE(got.size() == want.size());
    for (size_t i = 0; i < want.size(); ++i) {
        INFO("crossing " << i);
        CHECK_THAT(got[i].t, WithinAbs(want[i].x + 5.0, kExact));
        CHECK(got[i].kind == want[i].kind);
        CHECK(got[i].element == want[i].element);
    }
}

Vec3 normal_at(const Shape& s, const Ray& ray, const Crossing& c) {
    Vec3 point, normal;
    const OnSurface on = surface_at(s, ray.at(c.t), c.part, c.element);
    point = on.point, normal = on.normal;
    return normal;
}

}  // namespace

TEST_CASE("csg: union, intersection and difference of two spheres on a line", "[csg]") {
    // Unit spheres around x = 0 and x = 1.
    std::vector<Shape> two{ball(0, 1), ball(1, 1)};
    SECTION("union: from the first's entry to the second's exit") {
        Csg u = make_csg(CsgOp::unite, two);
        check_crossings(u, kAxis, {{-1, K::enter, 0}, {2, K::exit, 1}});
        auto hit = first_hit(u, Ray{Vec3{0.5, 0, 0}, Vec3{1, 0, 0}}, Range::forward());
        REQUIRE(hit);
        CHECK_THAT(hit->t, WithinAbs(1.5, kExact));
        CHECK(hit->element == 1);
    }
    SECTION("intersection: the lens between x = 0 and x = 1") {
        check_crossings(make_csg(CsgOp::intersect, two), kAxis,
                        {{0, K::enter, 1}, {1, K::exit, 0}});
    }
    SECTION("difference: the first less the second, either way round") {
        check_crossings(make_csg(CsgOp::subtract, two), kAxis,
                        {{-1, K::enter, 0}, {0, K::exit, 1}});
        check_crossings(make_csg(CsgOp::subtract, {ball(1, 1), ball(0, 1)}), kAxis,
                        {{1, K::enter, 1}, {2, K::exit, 0}});
    }
}

TEST_CASE("csg: nested trees", "[csg]") {
    SECTION("(A ∪ B) − C cuts the middle out of the union") {
        Csg s = make_csg(CsgOp::subtract,
                         {make_csg(CsgOp::unite, {ball(0, 1), ball(1, 1)}), ball(0.5, 0.5)});
        CHECK(s.tree->nodes.size() == 2);
        CHECK(s.tree->leaves.size() == 3);
        check_crossings(s, kAxis,
                        {{-1, K::enter, 0}, {0, K::exit, 2}, {1, K::enter, 2}, {2, K::exit, 1}});
    }
    SECTION("A − (B − C): C, subtracted twice, counts as added") {
        Csg s = make_csg(CsgOp::subtract,
                         {ball(0, 3), make_csg(CsgOp::subtract, {ball(0, 2), ball(0, 1)})});
        CHECK(s.tree->flipped == std::vector<bool>{false, true, false});
        check_crossings(s, kAxis,
                        {{-3, K::enter, 0},
                         {-2, K::exit, 1},
                         {-1, K::enter, 2},
                         {1, K::exit, 2},
                         {2, K::enter, 1},
                         {3, K::exit, 0}});
        // Every normal points out of the result: against the ray where it enters.
        for (const Crossing& c : along(s, kAxis)) {
            Vec3 n = normal_at(s, kAxis, c);
            CHECK_THAT(glm::dot(n, kAxis.dir), WithinAbs(c.kind == K::enter ? -1.0 : 1.0, kExact));
        }
    }
    SECTION("a transformed CSG inside another is flattened, its map on its leaves") {
        Shape moved = transformed(make_csg(CsgOp::intersect, {ball(0, 1), ball(1, 1)}),
                                  translation(Vec3{2, 0, 0}));
        REQUIRE(std::holds_alternative<Transformed>(moved));
        Csg s = make_csg(CsgOp::unite, {ball(0, 1), moved});
        CHECK(s.tree->nodes.size() == 2);
        REQUIRE(s.tree->leaves.size() == 3);
        CHECK(std::holds_alternative<Transformed>(s.tree->leaves[1]));
        // The moved lens spans x = 2 to 3, beside the ball on [-1, 1].
        check_crossings(s, kAxis,
                        {{-1, K::enter, 0}, {1, K::exit, 0}, {2, K::enter, 2}, {3, K::exit, 1}});
    }
}

TEST_CASE("csg: the normal of a hit on a subtracted leaf is turned round", "[csg]") {
    // A unit ball with a bite out of its +x side: a ray coming along -x meets the bite's wall.
    Csg bitten = make_csg(CsgOp::subtract, {ball(0, 1), ball(1, 0.5)});
    Ray ray{Vec3{3, 0, 0}, Vec3{-1, 0, 0}};
    auto hit = first_hit(bitten, ray, Range::forward());
    REQUIRE(hit);
    CHECK_THAT(hit->t, WithinAbs(2.5, kExact));
    CHECK(hit->element == 1);
    Vec3 point, normal;
    const OnSurface on = surface_at(bitten, ray.at(hit->t), hit->part, hit->element);
    point = on.point, normal = on.normal;
    CHECK(glm::length(normal - Vec3{1, 0, 0}) <= kExact);  // out of the solid, at the ray
    CHECK(glm::length(point - Vec3{0.5, 0, 0}) <= kExact);
    // Without the leaf, the nearest surface is found.
    Vec3 p2, n2;
    const OnSurface on_p2 = surface_at(Shape{bitten}, ray.at(hit->t), Part::surface);
    p2 = on_p2.point, n2 = on_p2.normal;
    CHECK(glm::length(n2 - normal) <= kExact);
}

TEST_CASE("csg: coincident faces leave no pieces and no inner face", "[csg]") {
    Box left{Vec3{0, 0, 0}, Vec3{1, 1, 1}};
    Box right{Vec3{1, 0, 0}, Vec3{2, 1, 1}};
    Ray through{Vec3{-5, 0.5, 0.5}, Vec3{1, 0, 0}};
    SECTION("two boxes sharing a face: one solid from x = 0 to 2") {
        CrossingList x = along(make_csg(CsgOp::unite, {left, right}), through);
        REQUIRE(x.size() == 2);
        CHECK(x[0].t == 5.0);
        CHECK(x[1].t == 7.0);
        // A ray starting inside the left box passes the shared face unseen.
        auto hit = first_hit(make_csg(CsgOp::unite, {left, right}),
                             Ray{Vec3{0.5, 0.5, 0.5}, Vec3{1, 0, 0}}, Range::forward());
        REQUIRE(hit);
        CHECK(hit->t == 1.5);
    }
    SECTION("identical solids") {
        Sphere s = ball(0, 1);
        CHECK(along(make_csg(CsgOp::unite, {s, s}), kAxis).size() == 2);
        CHECK(along(make_csg(CsgOp::intersect, {s, s}), kAxis).size() == 2);
        CHECK(along(make_csg(CsgOp::subtract, {s, s}), kAxis).empty());
        CHECK_FALSE(first_hit(make_csg(CsgOp::subtract, {s, s}), kAxis, Range::forward()));
    }
    SECTION("a box less one sharing its far half: the faces in common add nothing") {
        Box whole{Vec3{0, 0, 0}, Vec3{2, 1, 1}};
        CrossingList x = along(make_csg(CsgOp::subtract, {whole, right}), through);
        REQUIRE(x.size() == 2);
        CHECK(x[1].t == 6.0);
        CHECK(x[1].element == 1);
    }
    SECTION("faces shared through a transform, met at random angles: no slivers") {
        // The right box as a scaled and moved copy of a bigger one: its face at x = 1 is
        // found in its own space, so crossings there differ from the left box's by rounding.
        Shape moved = transformed(Box{Vec3{0.0}, Vec3{1.0 / 0.3}},
                                  translation(Vec3{1, 0, 0}) * scaling(Vec3{0.3}));
        Csg joined = make_csg(CsgOp::unite, {left, moved});
        std::mt19937_64 rng(11);
        std::uniform_real_distribution<double> u(0.05, 0.95);
        int pieces = 0;
        for (int i = 0; i < 2000; ++i) {
            Vec3 a{-1, u(rng), u(rng)}, b{3, u(rng), u(rng)};
            CrossingList x = along(joined, Ray{a, (b - a) * u(rng)});
            pieces += x.size() == 2 ? 0 : 1;
        }
        CHECK(pieces == 0);
    }
    SECTION("the same, for lines from far away: a solid less a copy of itself is empty") {
        // The copy's faces are found through a transform that rounds, and the crossings of a
        // line 1e5 away carry rounding of the way it travelled, far above that of the points:
        // measured against the points' size only, 1 in 12 of these lines kept slivers.
        Scene scene = load_scene_from_string(
            "difference { box { min -1 -1 -1  max 1 1 1 }\n"
            "             box { min -1 -1 -1  max 1 1 1  rotate 1 2 3 40  rotate 1 2 3 -40 } }\n",
            "copy.scene", nullptr, false);
        const Shape& nothing = scene.primitives.at(0).shape;
        std::mt19937_64 rng(5);
        std::uniform_real_distribution<double> u(-0.9, 0.9);
        for (double distance : {10.0, 1e3, 1e5}) {
            int pieces = 0;
            for (int i = 0; i < 500; ++i) {
                const Vec3 to{u(rng), u(rng), u(rng)};
                const Vec3 eye = distance * glm::normalize(Vec3{0.3, 0.4, -1.0});
                pieces += along(nothing, Ray{eye, glm::normalize(to - eye)}).empty() ? 0 : 1;
            }
            CAPTURE(distance);
            CHECK(pieces == 0);
        }
    }
}

TEST_CASE("csg: touches are kept only on the result's boundary", "[csg]") {
    Ray tangent{Vec3{-5, 1, 0}, Vec3{1, 0, 0}};  // touches the unit ball at (0, 1, 0)
    SECTION("a touch of the union's surface") {
        CrossingList x = along(make_csg(CsgOp::unite, {ball(0, 1), ball(5, 0.5)}), tangent);
        REQUIRE(x.size() == 1);
        CHECK(x[0].kind == K::touch);
        CHECK(x[0].element == 0);
        CHECK_FALSE(first_hit(make_csg(CsgOp::unite, {ball(0, 1)}), tangent, Range::forward()));
    }
    SECTION("a touch inside another child of a union is no boundary") {
        Csg u = make_csg(CsgOp::unite, {ball(0, 1), Sphere{Vec3{0, 1, 0}, 0.5}});
        CrossingList x = along(u, tangent);
        REQUIRE(x.size() == 2);
        CHECK(x[0].kind == K::enter);
        CHECK(x[1].kind == K::exit);
    }
    SECTION("a touch of the subtracted ball inside the difference is on its boundary") {
        Csg d = make_csg(CsgOp::subtract, {ball(0, 3), ball(0, 1)});
        CrossingList x = along(d, tangent);
        REQUIRE(x.size() == 3);
        CHECK(x[0].kind == K::enter);
        CHECK(x[1].kind == K::touch);
        CHECK(x[1].element == 1);
        CHECK(x[2].kind == K::exit);
    }
}

TEST_CASE("csg: bounds, names, solidity and unbounded results", "[csg]") {
    Sphere s = ball(0, 1);
    Plane floor{Vec3{0.0}, Vec3{0, 1, 0}};  // the half-space y <= 0
    Csg cap = make_csg(CsgOp::intersect, {s, floor});
    CHECK(bounds(cap).lo == Vec3{-1, -1, -1});
    CHECK(bounds(cap).hi == Vec3{1, 0, 1});  // the plane's side is along an axis: it cuts the box
    Plane tilted{Vec3{0.0}, glm::normalize(Vec3{0, 1, 1})};
    CHECK(bounds(make_csg(CsgOp::intersect, {s, tilted})).hi == Vec3{1, 1, 1});  // not along one
    Csg u = make_csg(CsgOp::unite, {s, ball(3, 0.5)});
    CHECK(bounds(u).hi == Vec3{3.5, 1, 1});
    CHECK(bounds(make_csg(CsgOp::subtract, {s, ball(3, 3)})).hi == Vec3{1, 1, 1});
    CHECK(bounds(make_csg(CsgOp::intersect, {s, ball(5, 1)})).empty());
    Csg open_union = make_csg(CsgOp::unite, {s, floor});
    CHECK_FALSE(bounds(open_union).finite());
    // Down through the floor: inside from y = 1 for ever.
    CrossingList x = along(open_union, Ray{Vec3{0, 5, 0}, Vec3{0, -1, 0}});
    REQUIRE(x.size() == 2);
    CHECK_THAT(x[0].t, WithinAbs(4.0, kExact));
    CHECK(x[1].t == kInfinity);
    CHECK(std::string(shape_name(cap)) == "intersection");
    CHECK(std::string(shape_name(u)) == "union");
    CHECK(std::string(shape_name(transformed(cap, translation(Vec3{1, 0, 0})))) == "intersection");
    CHECK(is_solid(cap));
    CHECK(is_solid(transformed(u, scaling(Vec3{2.0}))));
}

namespace {

// Random trees of spheres and boxes (some transformed) for the property tests, with a direct
// inside test for each leaf to check the crossings against.

struct Leaf {
    Shape shape;
    Affine to_local;  ///< identity for an untransformed leaf
    bool sphere;      ///< a unit ball in its local space, or else the box [-1, 1]³
};

using strahl::testing::random_unit;
using strahl::testing::uniform;

Leaf random_leaf(std::mt19937_64& rng) {
    Affine to_world =
        translation(Vec3{uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)}) *
        rotation(random_unit(rng), uniform(rng, -180, 180)) *
        scaling(Vec3{uniform(rng, 0.3, 1.2), uniform(rng, 0.3, 1.2), uniform(rng, 0.3, 1.2)});
    bool sphere = uniform(rng) < 0.5;
    Shape plain = sphere ? Shape{Sphere{Vec3{0.0}, 1.0}} : Shape{Box{Vec3{-1.0}, Vec3{1.0}}};
    return {transformed(plain, to_world), inverse(to_world), sphere};
}

bool inside_leaf(const Leaf& l, const Vec3& p) {
    Vec3 q = l.to_local.point(p);
    return l.sphere ? glm::dot(q, q) < 1.0 : max_abs_component(q) < 1.0;
}

/// A tree of 2 to 3 children per node, nested up to two levels; the leaves in the order
/// make_csg numbers them, and the inside test of the whole.
struct RandomCsg {
    Csg csg;
    std::vector<Leaf> leaves;
    struct Node {
        CsgOp op;
        std::vector<int> children;  ///< >= 0: a leaf; < 0: node -1 - i
    };
    std::vector<Node> nodes;

    bool inside(const Vec3& p, int node = 0) const {
        const Node& n = nodes[static_cast<size_t>(node)];
        auto holds = [&](int c) {
            return c >= 0 ? inside_leaf(leaves[static_cast<size_t>(c)], p) : inside(p, -1 - c);
        };
        if (n.op == CsgOp::unite) return std::any_of(n.children.begin(), n.children.end(), holds);
        if (n.op == CsgOp::intersect)
            return std::all_of(n.children.begin(), n.children.end(), holds);
        return holds(n.children[0]) &&
               std::none_of(n.children.begin() + 1, n.children.end(), holds);
    }
};

Shape build_random(RandomCsg& r, std::mt19937_64& rng, int depth) {
    CsgOp op = static_cast<CsgOp>(static_cast<int>(uniform(rng, 0.0, 3.0)));
    int count = uniform(rng) < 0.5 ? 2 : 3;
    size_t me = r.nodes.size();
    r.nodes.push_back({op, {}});
    std::vector<Shape> children;
    std::vector<int> refs;
    for (int k = 0; k < count; ++k) {
        if (depth < 2 && uniform(rng) < 0.35) {
            refs.push_back(-1 - static_cast<int>(r.nodes.size()));
            children.push_back(build_random(r, rng, depth + 1));
        } else {
            refs.push_back(-1000);  // a leaf: numbered below, in make_csg's order
            Leaf l = random_leaf(rng);
            children.push_back(l.shape);
            r.leaves.push_back(l);
        }
    }
    r.nodes[me].children = refs;
    return make_csg(op, children);
}

/// make_csg numbers leaves depth first in child order, as build_random appends them; this
/// fills in the leaf references the same way.
void number_leaves(RandomCsg& r, int node, int& next) {
    for (int& c : r.nodes[static_cast<size_t>(node)].children) {
        if (c == -1000)
            c = next++;
        else
            number_leaves(r, -1 - c, next);
    }
}

RandomCsg random_csg(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    RandomCsg r;
    r.csg = std::get<Csg>(build_random(r, rng, 0));
    int next = 0;
    number_leaves(r, 0, next);
    return r;
}

std::string describe(const Ray& r) {
    std::ostringstream os;
    os.precision(17);
    os << "ray (" << r.origin.x << ", " << r.origin.y << ", " << r.origin.z << ") + t (" << r.dir.x
       << ", " << r.dir.y << ", " << r.dir.z << ")";
    return os.str();
}

}  // namespace

TEST_CASE("csg: random trees against a direct inside test", "[csg]") {
    // Between two crossings the line is inside exactly when the boolean of the leaves' insides
    // says so; every normal points out of the result; first_hit is the first crossing in range.
    int trees = 0, lines = 0, crossings_seen = 0, inside_pieces = 0;
    int wrong_inside = 0, wrong_normal = 0, wrong_hit = 0, unsorted = 0;
    std::string first_failure;
    auto fail = [&](int& counter, const std::string& what, const Ray& ray) {
        if (counter++ == 0 && first_failure.empty()) first_failure = what + ": " + describe(ray);
    };
    for (std::uint64_t seed = 0; seed < 60; ++seed) {
        RandomCsg r = random_csg(seed);
        REQUIRE(r.leaves.size() == r.csg.tree->leaves.size());
        ++trees;
        std::mt19937_64 rng(1000 + seed);
        for (int i = 0; i < 300; ++i) {
            Vec3 origin = 4.0 * random_unit(rng);
            Ray ray{origin, uniform(rng, 0.3, 2.0) * (0.8 * random_unit(rng) - origin)};
            ++lines;
            CrossingList x = along(r.csg, ray);
            crossings_seen += static_cast<int>(x.size());
            bool in = false;
            for (size_t k = 0; k < x.size(); ++k) {
                if (k > 0 && !(x[k - 1].t <= x[k].t)) fail(unsorted, "unsorted", ray);
                if (x[k].kind == K::touch) continue;
                bool enters = x[k].kind == K::enter;
                if (enters == in) fail(wrong_inside, "enter/exit out of turn", ray);
                in = enters;
                Vec3 n = normal_at(r.csg, ray, x[k]);
                double c = glm::dot(n, glm::normalize(ray.dir));
                if (std::abs(c) > 1e-6 && (c < 0.0) != enters)
                    fail(wrong_normal, "normal points into the result", ray);
            }
            // Midpoints between consecutive crossings, and points beyond the ends.
            for (size_t k = 0; k + 1 < x.size(); ++k) {
                if (x[k + 1].t - x[k].t < 1e-6) continue;
                double t = 0.5 * (x[k].t + x[k + 1].t);
                bool expect = r.inside(ray.at(t));
                int state = 0;
                for (size_t j = 0; j <= k; ++j)
                    state += x[j].kind == K::enter ? 1 : x[j].kind == K::exit ? -1 : 0;
                inside_pieces += expect ? 1 : 0;
                if (expect != (state > 0)) fail(wrong_inside, "inside differs", ray);
            }
            if (!x.empty() &&
                (r.inside(ray.at(x.front().t - 1.0)) || r.inside(ray.at(x.back().t + 1.0))))
                fail(wrong_inside, "inside beyond the ends", ray);
            if (x.empty() && r.inside(ray.origin)) fail(wrong_inside, "inside, no crossings", ray);
            // first_hit over a random range is the first crossing inside it.
            Range range{uniform(rng, -2.0, 1.0), uniform(rng, 0.0, 3.0)};
            const Crossing* want = nullptr;
            for (const Crossing& c : x)
                if (c.kind != K::touch && range.surrounds(c.t)) {
                    want = &c;
                    break;
                }
            auto hit = first_hit(r.csg, ray, range);
            bool ok = hit.has_value() == (want != nullptr) &&
                      (!hit || (hit->t == want->t && hit->element == want->element &&
                                hit->part == want->part));
            if (!ok) fail(wrong_hit, "first_hit is not the first crossing in range", ray);
        }
    }
    INFO(trees << " trees, " << lines << " lines, " << crossings_seen << " crossings, "
               << inside_pieces << " inside pieces");
    INFO(first_failure);
    CHECK(unsorted == 0);
    CHECK(wrong_inside == 0);
    CHECK(wrong_normal == 0);
    CHECK(wrong_hit == 0);
    CHECK(inside_pieces > lines / 4);  // the test sees plenty of solid
}

TEST_CASE("csg: a transformed CSG answers as its leaves moved one by one", "[csg]") {
    RandomCsg r = random_csg(7);
    Affine m = translation(Vec3{2, -1, 0.5}) * rotation(glm::normalize(Vec3{1, 2, 3}), 40.0) *
               scaling(Vec3{1.5, 0.7, 1.1});
    Shape whole = transformed(r.csg, m);
    REQUIRE(std::holds_alternative<Transformed>(whole));
    Csg leafwise = make_csg(CsgOp::unite, {whole});  // flattened: each leaf carries m
    std::mt19937_64 rng(8);
    int hits = 0, wrong = 0;
    for (int i = 0; i < 2000; ++i) {
        Vec3 origin = m.point(4.0 * random_unit(rng));
        Ray ray{origin, m.point(0.8 * random_unit(rng)) - origin};
        auto a = first_hit(whole, ray, Range::forward());
        auto b = first_hit(leafwise, ray, Range::forward());
        if (a.has_value() != b.has_value()) {
            ++wrong;
            continue;
        }
        if (!a) continue;
        ++hits;
        Vec3 pa, na, pb, nb;
        const OnSurface on_pa = surface_at(whole, ray.at(a->t), a->part, a->element);
        pa = on_pa.point, na = on_pa.normal;
        const OnSurface on_pb = surface_at(leafwise, ray.at(b->t), b->part, b->element);
        pb = on_pb.point, nb = on_pb.normal;
        if (std::abs(a->t - b->t) > 1e-9 || glm::length(na - nb) > 1e-8) ++wrong;
    }
    CHECK(wrong == 0);
    CHECK(hits > 200);
}

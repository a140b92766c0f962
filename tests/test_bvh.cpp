// The BVH against the plain loop over all primitives (the reference): closest hits, shadow
// transmission and line crossings must be identical on the SPD scenes and on random scenes of
// every shape kind; plus degenerate builds and the tree's structural invariants.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "accel/bvh_traversal.h"
#include "generate_mesh.h"
#include "geometry/shape.h"
#include "intersect/pieces.h"
#include "intersect/queries.h"
#include "intersect/scene_bvh.h"
#include "random_geometry.h"
#include "scene/load.h"
#include "simd_limit.h"

using namespace strahl;
namespace fs = std::filesystem;

namespace {

// Under the sanitizers (CI's second run of the suite, 10-20 times slower) fewer rays: that run
// looks for memory and undefined behaviour; the release run compares the full count.
#ifdef STRAHL_SANITIZED
constexpr int kRaysPerScene = 8000;
#else
constexpr int kRaysPerScene = 20000;
#endif
constexpr int kMaxDepth = 100;  // the traversal stack holds 128 entries

bool contains(const Bounds& outer, const Bounds& inner) {
    return glm::all(glm::lessThanEqual(outer.lo, inner.lo)) &&
           glm::all(glm::lessThanEqual(inner.hi, outer.hi));
}

bool is_bounded(const Shape& s) {
    Bounds b = bounds(s);
    return b.finite() && !b.empty();
}

/// The box the tree holds for slot k: its primitive's, or its piece's.
Bounds slot_box(const Bvh& bvh, size_t k) {
    const size_t piece = bvh.pieces.empty() ? 0 : bvh.pieces[k].index;
    return piece_boxes(bvh.shapes[k]).at(piece);
}

/// The traversal copies: Bvh::shapes mirrors the order, and each BvhPair holds exactly the
/// boxes, leaf slices and links of its node's two children.
void check_packing(const Bvh& bvh, const Scene& scene) {
    REQUIRE(bvh.shapes.size() == bvh.order.size());
    int bad_shape = 0;
    for (size_t k = 0; k < bvh.order.size(); ++k) {
        const Shape& original = scene.primitives[static_cast<size_t>(bvh.order[k])].shape;
        Bounds a = bounds(bvh.shapes[k]), b = bounds(original);
        bad_shape +=
            bvh.shapes[k].index() == original.index() && a.lo == b.lo && a.hi == b.hi ? 0 : 1;
    }
    CHECK(bad_shape == 0);
    if (bvh.nodes.empty() || bvh.nodes[0].count > 0) {
        CHECK(bvh.pairs.empty());
        return;
    }
    // Walk nodes and pairs together: (interior node, its pair).
    std::vector<std::pair<std::int32_t, std::int32_t>> stack{{0, 0}};
    int bad_pair = 0;
    size_t visited = 0;
    while (!stack.empty()) {
        auto [n, p] = stack.back();
        stack.pop_back();
        REQUIRE(static_cast<size_t>(p) < bvh.pairs.size());
        ++visited;
        const BvhPair& pair = bvh.pairs[static_cast<size_t>(p)];
        std::int32_t children[2] = {n + 1, bvh.nodes[static_cast<size_t>(n)].offset};
        for (int c = 0; c < 2; ++c) {
            const BvhNode& child = bvh.nodes[static_cast<size_t>(children[c])];
            for (int a = 0; a < 3; ++a)
                bad_pair +=
                    pair.lo[a][c] == child.box.lo[a] && pair.hi[a][c] == child.box.hi[a] ? 0 : 1;
            bad_pair += pair.count[c] == child.count ? 0 : 1;
            if (child.count > 0)
                bad_pair += pair.index[c] == child.offset ? 0 : 1;
            else
                stack.push_back({children[c], pair.index[c]});
        }
    }
    CHECK(bad_pair == 0);
    CHECK(visited == bvh.pairs.size());  // one pair per interior node, all reached

    // The octs: every leaf reached exactly once, each child's box holding what lies below it,
    // 2 to 8 children in use and the unused slots empty, every oct reached once.
    std::vector<int> leaf_seen(bvh.order.size(), 0), oct_seen(bvh.octs.size(), 0);
    int bad_oct = 0;
    struct Below {
        std::int32_t oct;
        Bounds box;  // the box its parent holds for it
    };
    std::vector<Below> octs{{0, bvh.nodes[0].box}};
    while (!octs.empty()) {
        Below b = octs.back();
        octs.pop_back();
        REQUIRE(static_cast<size_t>(b.oct) < bvh.octs.size());
        ++oct_seen[static_cast<size_t>(b.oct)];
        const BvhOct& q = bvh.octs[static_cast<size_t>(b.oct)];
        bad_oct += q.slots >= 2 && q.slots <= kOctWidth ? 0 : 1;
        for (int c = 0; c < kOctWidth; ++c) {
            Bounds box{Vec3{q.lo[0][c], q.lo[1][c], q.lo[2][c]},
                       Vec3{q.hi[0][c], q.hi[1][c], q.hi[2][c]}};
            if (c >= q.slots) {
                bad_oct += box.empty() ? 0 : 1;
                continue;
            }
            bad_oct += contains(b.box, box) ? 0 : 1;
            if (q.count[c] == 0) {
                octs.push_back({q.index[c], box});
                continue;
            }
            for (int k = q.index[c]; k < q.index[c] + q.count[c]; ++k) {
                REQUIRE(static_cast<size_t>(k) < bvh.order.size());
                ++leaf_seen[static_cast<size_t>(k)];
                bad_oct += contains(box, slot_box(bvh, static_cast<size_t>(k))) ? 0 : 1;
            }
        }
    }
    CHECK(bad_oct == 0);
    // Sphere lanes: exactly the children that are leaves of one sphere, holding that sphere.
    int bad_lane = 0, sphere_lanes = 0;
    for (size_t i = 0; i < bvh.octs.size(); ++i) {
        const BvhOct& q = bvh.octs[i];
        for (int c = 0; c < kOctWidth; ++c) {
            const bool lane = (q.sphere_lanes >> c & 1u) != 0;
            const Sphere* sphere =
                c < q.slots && q.count[c] == 1
                    ? std::get_if<Sphere>(&bvh.shapes[static_cast<size_t>(q.index[c])])
                    : nullptr;
            bad_lane += lane == (sphere != nullptr) ? 0 : 1;
            if (!lane || !sphere) continue;
            ++sphere_lanes;
            const OctSpheres& s = bvh.oct_spheres.at(i);
            bad_lane += s.center[0][c] == sphere->center.x && s.center[1][c] == sphere->center.y &&
                                s.center[2][c] == sphere->center.z && s.radius[c] == sphere->radius
                            ? 0
                            : 1;
        }
    }
    CHECK(bad_lane == 0);
    CHECK(bvh.oct_spheres.size() == (sphere_lanes > 0 ? bvh.octs.size() : 0));
    CHECK(std::all_of(leaf_seen.begin(), leaf_seen.end(), [](int c) { return c == 1; }));
    CHECK(std::all_of(oct_seen.begin(), oct_seen.end(), [](int c) { return c == 1; }));
    CHECK(bvh.octs.size() <= bvh.pairs.size());
}

/// The tree built as the renderer builds it, without the nodes below the root, against one
/// built with them: everything the walks read is the same.
void check_dropped_nodes(const Bvh& kept, const Scene& scene) {
    const Bvh bvh = build_bvh(scene.primitives);
    REQUIRE(bvh.nodes.size() == std::min<size_t>(kept.nodes.size(), 1));
    if (!bvh.nodes.empty()) {
        CHECK(bvh.nodes[0].box.lo == kept.nodes[0].box.lo);
        CHECK(bvh.nodes[0].box.hi == kept.nodes[0].box.hi);
        CHECK(bvh.nodes[0].offset == kept.nodes[0].offset);
        CHECK(bvh.nodes[0].count == kept.nodes[0].count);
    }
    CHECK(bvh.order == kept.order);
    CHECK(bvh.unbounded == kept.unbounded);
    CHECK(bvh.pairs.size() == kept.pairs.size());
    CHECK(bvh.octs.size() == kept.octs.size());
    CHECK(bvh.oct_spheres.size() == kept.oct_spheres.size());
    CHECK(bvh.shapes.size() == kept.shapes.size());
    CHECK(bvh.pieces.size() == kept.pieces.size());
    CHECK(bvh.depth == kept.depth);
}

/// The structural invariants of a built tree, walked from the root. Returns the depth found.
int check_structure(const Bvh& bvh, const Scene& scene) {
    check_dropped_nodes(bvh, scene);
    const size_t n = scene.primitives.size();
    // Every bounded primitive once in the order for each of its pieces (once if it is whole),
    // every unbounded one in `unbounded`.
    std::vector<int> seen(n, 0);
    for (std::int32_t i : bvh.order) {
        REQUIRE(i >= 0);
        REQUIRE(static_cast<size_t>(i) < n);
        ++seen[static_cast<size_t>(i)];
    }
    for (std::int32_t i : bvh.unbounded) {
        REQUIRE(static_cast<size_t>(i) < n);
        CHECK_FALSE(is_bounded(scene.primitives[static_cast<size_t>(i)].shape));
        seen[static_cast<size_t>(i)] += 100;
    }
    int wrong = 0;
    for (size_t i = 0; i < n; ++i) {
        const Shape& s = scene.primitives[i].shape;
        const int pieces = static_cast<int>(piece_boxes(s).size());
        wrong += seen[i] != (is_bounded(s) ? pieces : 100) ? 1 : 0;
    }
    CHECK(wrong == 0);
    // Each slot names a piece of its primitive, each piece of a primitive in one slot.
    if (!bvh.pieces.empty()) {
        REQUIRE(bvh.pieces.size() == bvh.order.size());
        std::vector<std::vector<int>> piece_seen(n);
        for (size_t k = 0; k < bvh.order.size(); ++k) {
            const auto i = static_cast<size_t>(bvh.order[k]);
            const auto count = static_cast<size_t>(bvh.pieces[k].count);
            piece_seen[i].resize(count, 0);
            wrong += count == piece_boxes(scene.primitives[i].shape).size() &&
                             bvh.pieces[k].index < count
                         ? 0
                         : 1;
            if (bvh.pieces[k].index < count) ++piece_seen[i][bvh.pieces[k].index];
        }
        for (const auto& p : piece_seen)
            wrong += std::all_of(p.begin(), p.end(), [](int c) { return c == 1; }) ? 0 : 1;
        CHECK(wrong == 0);
    }
    if (bvh.order.empty()) {
        CHECK(bvh.nodes.empty());
        CHECK(bvh.depth == 0);
        return 0;
    }

    // Walk the tree: every node reached once; leaf slices tile the order exactly.
    std::vector<int> reached(bvh.nodes.size(), 0), covered(bvh.order.size(), 0);
    int bad_child_box = 0, bad_prim_box = 0, bad_leaf = 0, max_depth = 0;
    struct Item {
        std::int32_t node;
        int depth;
    };
    std::vector<Item> stack{{0, 1}};
    while (!stack.empty()) {
        Item it = stack.back();
        stack.pop_back();
        REQUIRE(it.node >= 0);
        REQUIRE(static_cast<size_t>(it.node) < bvh.nodes.size());
        ++reached[static_cast<size_t>(it.node)];
        const BvhNode& node = bvh.nodes[static_cast<size_t>(it.node)];
        max_depth = std::max(max_depth, it.depth);
        if (node.count > 0) {
            if (node.count > kMaxLeafSize || node.offset < 0 ||
                static_cast<size_t>(node.offset) + node.count > bvh.order.size()) {
                ++bad_leaf;
                continue;
            }
            for (int k = node.offset; k < node.offset + node.count; ++k) {
                ++covered[static_cast<size_t>(k)];
                bad_prim_box += contains(node.box, slot_box(bvh, static_cast<size_t>(k))) ? 0 : 1;
            }
            continue;
        }
        std::int32_t first = it.node + 1, second = node.offset;
        REQUIRE(second > first);
        REQUIRE(static_cast<size_t>(second) < bvh.nodes.size());
        bad_child_box += contains(node.box, bvh.nodes[static_cast<size_t>(first)].box) ? 0 : 1;
        bad_child_box += contains(node.box, bvh.nodes[static_cast<size_t>(second)].box) ? 0 : 1;
        stack.push_back({first, it.depth + 1});
        stack.push_back({second, it.depth + 1});
    }
    CHECK(bad_leaf == 0);
    CHECK(bad_child_box == 0);
    CHECK(bad_prim_box == 0);
    CHECK(std::all_of(reached.begin(), reached.end(), [](int r) { return r == 1; }));
    CHECK(std::all_of(covered.begin(), covered.end(), [](int c) { return c == 1; }));
    CHECK(bvh.depth == max_depth);
    CHECK(bvh.depth <= kMaxDepth);
    check_packing(bvh, scene);
    return max_depth;
}

/// The box around the scene's bounded primitives.
Bounds scene_bounds(const Scene& scene) {
    Bounds b;
    for (const Primitive& p : scene.primitives)
        if (is_bounded(p.shape)) b.expand(bounds(p.shape));
    if (b.empty()) b = Bounds{Vec3{-1.0}, Vec3{1.0}};
    return b;
}

using strahl::testing::random_unit;
using strahl::testing::uniform;

Vec3 random_in(const Bounds& b, std::mt19937_64& rng) {
    return Vec3{uniform(rng, b.lo.x, b.hi.x), uniform(rng, b.lo.y, b.hi.y),
                uniform(rng, b.lo.z, b.hi.z)};
}

/// Rays of four kinds: from inside the scene box in a random direction; from outside it
/// towards a point inside; along a world axis with the other components +0 or -0 (as
/// negating a vector makes them); and with one component exactly zero.
Ray random_ray(const Bounds& box, int i, std::mt19937_64& rng) {
    const Vec3 centre = box.center();
    const double radius = std::max(1e-3, glm::length(box.extent()));
    Vec3 origin = i % 2 == 0 ? random_in(box, rng) : centre + radius * random_unit(rng);
    Vec3 dir = i % 2 == 0 ? random_unit(rng) : random_in(box, rng) - origin;
    if (i % 10 == 3) {
        int axis = static_cast<int>(uniform(rng, 0.0, 3.0));
        dir = Vec3{uniform(rng) < 0.5 ? 0.0 : -0.0, uniform(rng) < 0.5 ? 0.0 : -0.0,
                   uniform(rng) < 0.5 ? 0.0 : -0.0};
        dir[axis] = uniform(rng) < 0.5 ? 1.0 : -1.0;
        origin = random_in(box, rng);
    } else if (i % 10 == 7) {
        dir[static_cast<int>(uniform(rng, 0.0, 3.0))] = uniform(rng) < 0.5 ? 0.0 : -0.0;
    }
    return Ray{origin, dir};
}

std::string describe(const Ray& r) {
    std::ostringstream os;
    os.precision(17);
    os << "ray (" << r.origin.x << ", " << r.origin.y << ", " << r.origin.z << ") + t (" << r.dir.x
       << ", " << r.dir.y << ", " << r.dir.z << ")";
    return os.str();
}

struct Comparison {
    int rays = 0, hits = 0, shadowed = 0, partly_lit = 0, crossings = 0;
    int hit_mismatch = 0, shadow_mismatch = 0, crossing_mismatch = 0;
    int cache_tries = 0;         // shadow rays that started with a cached blocker
    int skips = 0;               // rays asked again with their nearest primitive skipped
    std::int32_t occluder = -1;  // the shadow cache, carried from ray to ray as in a render
    std::string first_failure;

    void fail(int& counter, const std::string& what, const Ray& r) {
        ++counter;
        if (first_failure.empty()) first_failure = what + ": " + describe(r);
    }
};

bool same(const Crossing& a, const Crossing& b) {
    return a.t == b.t && a.kind == b.kind && a.part == b.part && a.element == b.element &&
           a.prim == b.prim;
}

/// The three scene queries with the BVH and with the plain loop, on one ray.
/// `ties_allowed`: coincident primitives may make the BVH report another primitive at the
/// same t; the loop keeps the lowest index, the BVH the first one it visits.
void compare(const Scene& scene, const Bvh& bvh, const Ray& ray, Comparison& c,
             bool ties_allowed = false) {
    ++c.rays;
    auto ref = closest_hit(scene, nullptr, ray, Range::forward());
    auto got = closest_hit(scene, &bvh, ray, Range::forward());
    bool hit_ok =
        ref.has_value() == got.has_value() &&
        (!ref || (ref->t == got->t && ref->part == got->part && ref->element == got->element &&
                  (ref->prim == got->prim || ties_allowed)));
    if (!hit_ok) c.fail(c.hit_mismatch, "closest_hit differs", ray);
    c.hits += ref ? 1 : 0;

    // Skipping a primitive (the shader's rays skip the one they leave, left_behind): the BVH,
    // its spheres in the octs' lanes included, skips what the loop skips and never names it.
    if (ref && c.rays % 4 == 0) {
        ++c.skips;
        auto ref_skip = closest_hit(scene, nullptr, ray, Range::forward(), ref->prim);
        auto got_skip = closest_hit(scene, &bvh, ray, Range::forward(), ref->prim);
        bool skip_ok = ref_skip.has_value() == got_skip.has_value() &&
                       (!ref_skip || (ref_skip->t == got_skip->t && ref_skip->prim != ref->prim &&
                                      got_skip->prim != ref->prim &&
                                      (ref_skip->prim == got_skip->prim || ties_allowed)));
        if (!skip_ok) c.fail(c.hit_mismatch, "closest_hit skipping a primitive differs", ray);
        double a = shadow_transmission(scene, nullptr, ray, Range::forward(), nullptr, ref->prim);
        double b = shadow_transmission(scene, &bvh, ray, Range::forward(), nullptr, ref->prim);
        if (a != b) c.fail(c.shadow_mismatch, "shadow_transmission skipping one differs", ray);
    }

    // Shadow rays over part of the ray, and over all of it.
    for (double reach : {ref ? 0.5 * ref->t : 1.0, kInfinity}) {
        double a = shadow_transmission(scene, nullptr, ray, Range{0.0, reach});
        double b = shadow_transmission(scene, &bvh, ray, Range{0.0, reach});
        if (a != b) c.fail(c.shadow_mismatch, "shadow_transmission differs", ray);
        // A stale cached blocker (from an earlier, unrelated ray) must not change the answer.
        c.cache_tries += c.occluder >= 0 ? 1 : 0;
        double cached = shadow_transmission(scene, &bvh, ray, Range{0.0, reach}, &c.occluder);
        if (cached != b) c.fail(c.shadow_mismatch, "shadow_transmission with cache differs", ray);
        if (c.occluder >= 0 &&
            scene.materials[static_cast<size_t>(
                                scene.primitives[static_cast<size_t>(c.occluder)].material)]
                    .transparency > 0.0)
            c.fail(c.shadow_mismatch, "the shadow cache holds a transparent primitive", ray);
        c.shadowed += a == 0.0 ? 1 : 0;
        c.partly_lit += a > 0.0 && a < 1.0 ? 1 : 0;
    }

    CrossingList ra, rb;
    all_crossings(scene, nullptr, ray, ra);
    all_crossings(scene, &bvh, ray, rb);
    bool cross_ok =
        ra.size() == rb.size() && std::equal(ra.begin(), ra.end(), rb.begin(), rb.end(), same);
    if (!cross_ok) {
        std::ostringstream os;
        os << "all_crossings differ (" << ra.size() << " by the loop, " << rb.size()
           << " with the BVH)";
        c.fail(c.crossing_mismatch, os.str(), ray);
    }
    c.crossings += static_cast<int>(ra.size());
}

Comparison compare_many(const Scene& scene, const Bvh& bvh, std::uint64_t seed, int n,
                        bool ties_allowed = false) {
    std::mt19937_64 rng(seed);
    Bounds box = scene_bounds(scene);
    Comparison c;
    for (int i = 0; i < n; ++i) compare(scene, bvh, random_ray(box, i, rng), c, ties_allowed);
    return c;
}

void check(const Comparison& c) {
    INFO(c.rays << " rays: " << c.hits << " hits, " << c.shadowed << " shadowed, " << c.partly_lit
                << " partly lit, " << c.crossings << " crossings");
    INFO(c.first_failure);
    CHECK(c.hit_mismatch == 0);
    CHECK(c.shadow_mismatch == 0);
    CHECK(c.crossing_mismatch == 0);
}

Material with_transparency(double t) {
    Material m;
    m.transparency = t;
    return m;
}

Primitive prim(Shape s, int material) {
    Primitive p;
    p.shape = std::move(s);
    p.material = material;
    return p;
}

/// A random scene of every shape kind inside [-10, 10]³ (transformed and CSG ones too), plus a
/// plane and an infinite cylinder. Materials: 0 opaque, 1 and 2 transparent (0.5 and 0.25: powers
/// of two, so a product of them is exact in any order), 3 opaque.
Scene random_scene(int count, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    Scene s;
    s.materials = {Material{}, with_transparency(0.5), with_transparency(0.25), Material{}};
    auto point = [&] {
        return Vec3{uniform(rng, -10, 10), uniform(rng, -10, 10), uniform(rng, -10, 10)};
    };
    auto size = [&] { return 0.2 + 1.5 * uniform(rng) * uniform(rng); };
    for (int i = 0; i < count; ++i) {
        int material = static_cast<int>(uniform(rng, 0.0, 4.0));
        Vec3 c = point();
        Shape shape;
        switch (i % 14) {
            case 0: shape = Sphere{c, size()}; break;
            case 1:
            case 2: {
                Vec3 h = size() * random_unit(rng);
                shape = make_cylinder(c - h, c + h, 0.5 * size(),
                                      i % 13 == 1 ? CylinderKind::capped : CylinderKind::open);
                break;
            }
            case 3:
            case 4: {
                Vec3 h = size() * random_unit(rng);
                double rt = i % 2 == 0 ? 0.0 : 0.3 * size();
                shape = make_cone(c - h, 0.6 * size(), c + h, rt, i % 13 == 3);
                break;
            }
            case 5: {
                double r = size();
                shape = Triangle{c + r * random_unit(rng), c + r * random_unit(rng),
                                 c + r * random_unit(rng)};
                break;
            }
            case 6: {
                // A flat, axis-aligned square (its box has zero thickness, like SPD's backdrop).
                double r = size();
                int axis = static_cast<int>(uniform(rng, 0.0, 3.0));
                Vec3 u{0.0}, v{0.0};
                u[(axis + 1) % 3] = r;
                v[(axis + 2) % 3] = r;
                shape = make_polygon({c - u - v, c + u - v, c + u + v, c - u + v});
                break;
            }
            case 7: {
                // A concave L in an oblique plane.
                double r = size();
                Vec3 n = random_unit(rng);
                Vec3 u = glm::normalize(glm::cross(n, random_unit(rng)));
                Vec3 v = glm::cross(n, u);
                std::vector<Vec3> pts;
                for (Vec2 q :
                     {Vec2{0, 0}, Vec2{3, 0}, Vec2{3, 1}, Vec2{1, 1}, Vec2{1, 3}, Vec2{0, 3}})
                    pts.push_back(c + 0.5 * r * (q.x * u + q.y * v));
                shape = make_polygon(pts);
                break;
            }
            case 8: {
                Vec3 h{size(), size(), size()};
                shape = Box{c - 0.5 * h, c + 0.5 * h};
                break;
            }
            case 9: {
                double major = size();
                shape = Torus{c, random_unit(rng), major, major * uniform(rng, 0.1, 0.8)};
                break;
            }
            case 11: {
                // A box or a torus, turned and stretched unevenly.
                Affine m = translation(c) * rotation(random_unit(rng), uniform(rng, 0, 360)) *
                           scaling(Vec3{size(), size(), 0.5 * size()});
                Shape local = i % 2 == 0 ? Shape{Box{Vec3{-0.5}, Vec3{0.5}}}
                                         : Shape{Torus{Vec3{0.0}, Vec3{0, 1, 0}, 0.8, 0.3}};
                shape = transformed(local, m);
                break;
            }
            case 12: {
                // A sphere with a bite out of it, cut by a half-space; or a lens, moved.
                double r = size();
                Vec3 h = 0.6 * r * random_unit(rng);
                if (i % 2 == 0) {
                    shape = make_csg(CsgOp::subtract, {Sphere{c, r}, Sphere{c + h, 0.7 * r},
                                                       Plane{c - 0.3 * h, glm::normalize(-h)}});
                } else {
                    shape = transformed(make_csg(CsgOp::intersect, {Sphere{-h, r}, Sphere{h, r}}),
                                        translation(c) * scaling(Vec3{1.0, 0.6, 1.3}));
                }
                break;
            }
            case 13: {
                // A closed mesh: one shape with a tree of its own.
                Mesh ball = make_icosphere(2, size());
                std::vector<std::array<Vec3, 3>> corners;
                for (const auto& t : ball.triangles)
                    corners.push_back({c + ball.positions[static_cast<size_t>(t[0])],
                                       c + ball.positions[static_cast<size_t>(t[1])],
                                       c + ball.positions[static_cast<size_t>(t[2])]});
                shape = make_triangle_mesh(corners, {});
                break;
            }
            default: {
                // A smooth triangle lying exactly in an axis plane.
                Triangle t{c, c + Vec3{size(), 0.0, 0.0}, c + Vec3{0.0, size(), 0.0}};
                t.n0 = t.n1 = t.n2 = Vec3{0.0, 0.0, 1.0};
                t.has_normals = true;
                shape = t;
                break;
            }
        }
        s.primitives.push_back(prim(shape, material));
    }
    s.primitives.push_back(prim(Plane{Vec3{0.0, -12.0, 0.0}, Vec3{0.0, 1.0, 0.0}}, 0));
    s.primitives.push_back(prim(
        make_cylinder(Vec3{11.0, 0.0, 0.0}, Vec3{11.0, 0.0, 1.0}, 0.5, CylinderKind::infinite), 1));
    return s;
}

fs::path spd_scene(const char* name) {
    return fs::path(STRAHL_SOURCE_DIR) / "scenes" / "spd" / name;
}

}  // namespace

namespace {

void check_spd_scene(const char* name) {
    Scene scene = load_scene(spd_scene(name).string());
    // Make every other material transparent so shadow rays walk on through them.
    for (size_t m = 1; m < scene.materials.size(); m += 2) scene.materials[m].transparency = 0.5;
    Bvh bvh = build_bvh(scene.primitives, 1, true);
    CHECK(bvh.unbounded.empty());  // SPD's backdrop is a polygon, not a plane
    check_structure(bvh, scene);
    Comparison c = compare_many(scene, bvh, 0xba115, kRaysPerScene);
    check(c);
    // Guard the comparison: the rays really hit, shadow and cross things.
    CHECK(c.hits > kRaysPerScene / 4);
    CHECK(c.shadowed > 0);
    CHECK(c.partly_lit > 0);
    CHECK(c.cache_tries > 0);
    CHECK(c.skips > kRaysPerScene / 20);
}

void check_random_scene(int count) {
    // The single-ray walk runs over the octs in AVX-512 or AVX2 where the processor has them,
    // and in portable code: each must give the loop's answers. The largest scene runs at the
    // best level only (the smaller ones cover the others; under the sanitizers each level of
    // it takes 18 s).
    const SimdLevel level = count > 1000
                                ? SimdLevel::avx512
                                : GENERATE(SimdLevel::avx512, SimdLevel::avx2, SimdLevel::portable);
    const strahl::testing::SimdLimit limit(level);
    INFO(strahl::testing::describe(level));
    Scene scene = random_scene(count, 1000 + static_cast<std::uint64_t>(count));
    Bvh bvh = build_bvh(scene.primitives, 1, true);
    // The plane and the infinite cylinder are outside the tree, and only they.
    REQUIRE(bvh.unbounded.size() == 2);
    CHECK(bvh.unbounded[0] == count);
    CHECK(bvh.unbounded[1] == count + 1);
    check_structure(bvh, scene);
    Comparison c = compare_many(scene, bvh, 77 + static_cast<std::uint64_t>(count), kRaysPerScene);
    check(c);
    CHECK(c.hits > kRaysPerScene / 4);
    CHECK(c.partly_lit > 0);
}

}  // namespace

TEST_CASE("bvh: SPD balls size 3, BVH against the loop", "[bvh][spd]") {
    check_spd_scene("balls-s3.nff");
}
TEST_CASE("bvh: SPD balls size 4, BVH against the loop", "[bvh][spd]") {
    check_spd_scene("balls-s4.nff");
}
TEST_CASE("bvh: SPD rings size 3, BVH against the loop", "[bvh][spd]") {
    check_spd_scene("rings-s3.nff");
}

TEST_CASE("bvh: a random scene of 10 primitives of every kind, BVH against the loop", "[bvh]") {
    check_random_scene(10);
}
TEST_CASE("bvh: a random scene of 200 primitives of every kind, BVH against the loop", "[bvh]") {
    check_random_scene(200);
}
TEST_CASE("bvh: a random scene of 1500 primitives of every kind, BVH against the loop", "[bvh]") {
    check_random_scene(1500);
}

TEST_CASE("bvh: spheres tested in an oct's lanes give first_hit's answers to the bit", "[bvh]") {
    // The walk tests the one-sphere leaves of an oct eight at once (sphere_hits,
    // accel/lane_shapes.h), with first_hit's arithmetic step for step: the same hits at the same t,
    // and the same misses, at every SIMD level. Rays that decide on the last bits: tangent and
    // nearly tangent ones (the touch threshold), from inside a sphere (its far root), and ranges
    // that end just before or after a hit.
    const SimdLevel level = GENERATE(SimdLevel::avx512, SimdLevel::avx2, SimdLevel::portable);
    const strahl::testing::SimdLimit limit(level);
    INFO(strahl::testing::describe(level));
    std::mt19937_64 rng(2718);
    Scene scene;
    scene.materials.push_back(Material{});
    scene.materials.push_back(with_transparency(0.5));
    const double scale = GENERATE(1e-3, 1.0, 1e4);
    for (int i = 0; i < 400; ++i) {
        Sphere s{scale * Vec3{uniform(rng, -10, 10), uniform(rng, -10, 10), uniform(rng, -10, 10)},
                 scale * uniform(rng, 0.05, 1.5)};
        scene.primitives.push_back(prim(s, i % 4 == 0 ? 1 : 0));
    }
    const Bvh bvh = build_bvh(scene.primitives, 1, true);
    check_structure(bvh, scene);
    REQUIRE_FALSE(bvh.oct_spheres.empty());
    int differ = 0, hits = 0, far_roots = 0, touches = 0;
    std::string first_failure;
    auto compare_ray = [&](const Ray& ray, Range range) {
        auto ref = closest_hit(scene, nullptr, ray, range);
        auto got = closest_hit(scene, &bvh, ray, range);
        const bool same_hit =
            ref.has_value() == got.has_value() &&
            (!ref || (ref->t == got->t && ref->prim == got->prim && ref->part == got->part));
        const bool same_shadow = shadow_transmission(scene, nullptr, ray, range) ==
                                 shadow_transmission(scene, &bvh, ray, range);
        if (!(same_hit && same_shadow) && first_failure.empty())
            first_failure = (same_hit ? "shadow_transmission differs: " : "closest_hit differs: ") +
                            describe(ray);
        differ += same_hit && same_shadow ? 0 : 1;
        hits += ref ? 1 : 0;
        return ref;
    };
    for (int i = 0; i < 6000; ++i) {
        const auto& target = std::get<Sphere>(scene.primitives[static_cast<size_t>(i % 400)].shape);
        const Vec3 d = random_unit(rng) * uniform(rng, 0.5, 2.0);
        const Vec3 across = glm::normalize(glm::cross(d, random_unit(rng)));
        Ray ray;
        switch (i % 3) {
            case 0: {
                // Passing the centre at 1 ± 1e-15 to 1 ± 1e-5 radii: across the touch threshold
                // (a chord of kTouchRel radii, 1 - 1.25e-13) and the quick miss's margin.
                const double off =
                    1.0 + (i % 2 == 0 ? 1.0 : -1.0) * std::pow(10.0, uniform(rng, -15.0, -5.0));
                ray = Ray{target.center + off * target.radius * across - 30.0 * scale * d, d};
                break;
            }
            case 1:  // from inside the sphere: the far root
                ray = Ray{target.center + 0.9 * target.radius * random_unit(rng), d};
                ++far_roots;
                break;
            default:  // through it anywhere
                ray = Ray{target.center + target.radius * random_unit(rng) - 30.0 * scale * d, d};
                break;
        }
        auto hit = compare_ray(ray, Range::forward());
        if (!hit) {
            touches += i % 3 == 0 ? 1 : 0;
            continue;
        }
        // Ranges ending one ulp before, at and one ulp after the hit, and starting at it.
        for (double hi : {std::nextafter(hit->t, 0.0), hit->t, std::nextafter(hit->t, kInfinity)})
            compare_ray(ray, Range{0.0, hi});
        compare_ray(ray, Range{hit->t, kInfinity});
    }
    INFO(first_failure);
    INFO(hits << " hits, " << far_roots << " rays from inside, " << touches
              << " near-tangent rays that missed");
    CHECK(differ == 0);
    CHECK(hits > 6000);
    CHECK(touches > 100);
}

TEST_CASE("bvh: a cylinder in pieces gives each crossing once, at the joints too", "[bvh]") {
    // A long tilted cylinder goes into the tree as pieces, each with its own box; a query
    // meets the whole cylinder from each piece it reaches, and crossings are kept only by
    // the piece they belong to. Lines through the joints (where one piece's box ends) and
    // along the surface must give the loop's crossings and transmissions exactly.
    const CylinderKind kind = GENERATE(CylinderKind::open, CylinderKind::capped);
    Scene scene;
    scene.materials.push_back(with_transparency(0.5));
    const Cylinder c = make_cylinder(Vec3{-3.0, -2.0, 1.0}, Vec3{4.0, 3.5, -2.0}, 0.25, kind);
    scene.primitives.push_back(prim(c, 0));
    const Bvh bvh = build_bvh(scene.primitives, 1, true);
    check_structure(bvh, scene);
    const size_t pieces = piece_boxes(c).size();
    REQUIRE(pieces >= 2);
    REQUIRE(bvh.order.size() == pieces);
    std::mt19937_64 rng(99);
    Comparison result;
    const Vec3 across = glm::normalize(glm::cross(c.axis, Vec3{0.0, 0.0, 1.0}));
    for (int i = 0; i < 4000; ++i) {
        // A height on a joint, or anywhere; a point on the surface or near it there.
        const double joint =
            c.height * static_cast<double>(1 + i % (pieces - 1)) / static_cast<double>(pieces);
        const double h = i % 2 == 0 ? joint : uniform(rng, -0.1, 1.1) * c.height;
        const double angle = uniform(rng, 0.0, 6.3);
        const Vec3 radial = std::cos(angle) * across + std::sin(angle) * glm::cross(c.axis, across);
        const Vec3 point =
            c.base + h * c.axis + c.radius * uniform(rng, 0.0, i % 3 == 0 ? 1.0 : 1.2) * radial;
        const Vec3 dir = i % 5 == 0 ? c.axis : random_unit(rng);
        compare(scene, bvh, Ray{point - 5.0 * dir, dir}, result);
    }
    check(result);
    CHECK(result.crossings > 4000);
    CHECK(result.partly_lit > 0);
}

TEST_CASE("bvh: rays with negative-zero direction components", "[bvh]") {
    // Why: negating a vector turns its zero components into -0 (a directional light's shadow
    // ray is -direction). 1/-0 is -inf, so the slab test must take the far and near planes by
    // the sign bit, not by `dir < 0`.
    Scene scene;
    scene.materials = {Material{}};
    scene.primitives.push_back(prim(Sphere{Vec3{0.0, 5.0, 0.0}, 1.0}, 0));
    scene.primitives.push_back(prim(Sphere{Vec3{3.0, 0.0, 0.0}, 1.0}, 0));
    Bvh bvh = build_bvh(scene.primitives, 1, true);
    const Vec3 down{0.0, -1.0, 0.0};
    Ray up{Vec3{0.2, 0.0, 0.1}, -down};  // (-0, 1, -0)
    REQUIRE(std::signbit(up.dir.x));
    auto ref = closest_hit(scene, nullptr, up, Range::forward());
    REQUIRE(ref);
    CHECK(ref->prim == 0);
    auto got = closest_hit(scene, &bvh, up, Range::forward());
    REQUIRE(got);
    CHECK(got->prim == 0);
    CHECK(got->t == ref->t);
    CHECK(shadow_transmission(scene, &bvh, up, Range::forward()) == 0.0);
}

TEST_CASE("bvh: lines behind their origin meet flat boxes too", "[bvh]") {
    // Why: all_crossings asks for the whole line, so boxes behind the origin (negative t) must
    // pass the slab test; a box of zero thickness (an axis-aligned polygon, SPD's backdrop)
    // has t0 = t1 on that axis, and widening t1 by a relative factor moves a negative t1 the
    // wrong way.
    Scene scene;
    scene.materials = {Material{}};
    scene.primitives.push_back(
        prim(make_polygon({Vec3{-1, -1, 0}, Vec3{1, -1, 0}, Vec3{1, 1, 0}, Vec3{-1, 1, 0}}), 0));
    scene.primitives.push_back(prim(Sphere{Vec3{5.0, 5.0, 5.0}, 1.0}, 0));
    Bvh bvh = build_bvh(scene.primitives, 1, true);
    Ray line{Vec3{0.1, 0.2, 3.0}, Vec3{0.0, 0.0, 1.0}};  // the square is at t = -3
    CrossingList ref, got;
    all_crossings(scene, nullptr, line, ref);
    all_crossings(scene, &bvh, line, got);
    REQUIRE(ref.size() == 1);
    CHECK(ref[0].t == -3.0);
    REQUIRE(got.size() == 1);
    CHECK(got[0].t == -3.0);
    CHECK(got[0].prim == 0);
}

TEST_CASE("bvh: degenerate builds", "[bvh]") {
    SECTION("no primitives: no nodes, and every query finds nothing") {
        Scene scene;
        scene.materials = {Material{}};
        Bvh bvh = build_bvh(scene.primitives, 1, true);
        CHECK(bvh.nodes.empty());
        CHECK(bvh.order.empty());
        CHECK(bvh.unbounded.empty());
        CHECK(bvh.depth == 0);
        Ray ray{Vec3{0.0}, Vec3{1.0, 0.0, 0.0}};
        CHECK_FALSE(closest_hit(scene, &bvh, ray, Range::forward()));
        CHECK(shadow_transmission(scene, &bvh, ray, Range::forward()) == 1.0);
        CrossingList x{Crossing{}};
        all_crossings(scene, &bvh, ray, x);
        CHECK(x.empty());  // cleared, nothing added
    }
    SECTION("one primitive: a lone leaf") {
        Scene scene;
        scene.materials = {Material{}, with_transparency(0.5)};
        scene.primitives.push_back(
            prim(make_cone(Vec3{0.0}, 1.0, Vec3{0.0, 0.0, 2.0}, 0.5, true), 1));
        Bvh bvh = build_bvh(scene.primitives, 1, true);
        REQUIRE(bvh.nodes.size() == 1);
        CHECK(bvh.nodes[0].count == 1);
        CHECK(bvh.depth == 1);
        check_structure(bvh, scene);
        Comparison c = compare_many(scene, bvh, 5, 2000);
        check(c);
        CHECK(c.hits > 0);
        CHECK(c.partly_lit > 0);
    }
    SECTION("1000 identical spheres: the build ends, leaves stay small, queries agree") {
        // Every centroid is the same, so no split can separate them: the builder must fall
        // back to halving. Coincident spheres tie in closest_hit; only the t is compared.
        Scene scene;
        scene.materials = {Material{}, with_transparency(0.5)};
        for (int i = 0; i < 1000; ++i)
            scene.primitives.push_back(prim(Sphere{Vec3{1.0, 2.0, 3.0}, 0.5}, i % 2));
        Bvh bvh = build_bvh(scene.primitives, 1, true);
        int depth = check_structure(bvh, scene);
        CHECK(depth <= 12);  // halving 1000 down to leaves of 4: about log2(250) + 1
        Comparison c = compare_many(scene, bvh, 6, 2000, true);
        check(c);
        CHECK(c.hits > 0);
    }
    SECTION("1000 concentric spheres: one centroid, distinct answers") {
        Scene scene;
        scene.materials = {Material{}, with_transparency(0.5)};
        for (int i = 0; i < 1000; ++i)
            scene.primitives.push_back(prim(Sphere{Vec3{-1.0, 0.5, 2.0}, 0.01 * (i + 1)}, 1));
        Bvh bvh = build_bvh(scene.primitives, 1, true);
        check_structure(bvh, scene);
        Comparison c = compare_many(scene, bvh, 7, 2000);
        check(c);
        CHECK(c.hits > 0);
    }
    SECTION("only unbounded primitives: no tree, all of them in `unbounded`") {
        Scene scene;
        scene.materials = {Material{}, with_transparency(0.5)};
        scene.primitives.push_back(prim(Plane{Vec3{0.0}, Vec3{0.0, 1.0, 0.0}}, 1));
        scene.primitives.push_back(
            prim(Plane{Vec3{0.0, 0.0, 4.0}, glm::normalize(Vec3{1.0, 0.0, 1.0})}, 1));
        scene.primitives.push_back(
            prim(make_cylinder(Vec3{0.0}, Vec3{0.0, 0.0, 1.0}, 2.0, CylinderKind::infinite), 1));
        Bvh bvh = build_bvh(scene.primitives, 1, true);
        CHECK(bvh.nodes.empty());
        CHECK(bvh.order.empty());
        CHECK(bvh.unbounded == std::vector<std::int32_t>{0, 1, 2});
        check_structure(bvh, scene);
        std::mt19937_64 rng(8);
        Comparison c;
        for (int i = 0; i < 2000; ++i) {
            Ray ray{Vec3{uniform(rng, -5, 5), uniform(rng, -5, 5), uniform(rng, -5, 5)},
                    random_unit(rng)};
            compare(scene, bvh, ray, c);
        }
        check(c);
        CHECK(c.hits > 1000);
    }
}

TEST_CASE("bvh: the depth stays bounded for a pathological distribution", "[bvh]") {
    // Spheres at exponentially growing distances: each SAH split peels off one primitive, so
    // without the median fallback below kMaxSahDepth the tree would be as deep as the count.
    Scene scene;
    scene.materials = {Material{}};
    for (int i = 0; i < 3000; ++i) {
        double x = std::pow(1.02, i);
        scene.primitives.push_back(prim(Sphere{Vec3{x, 0.0, 0.0}, 0.001 * x}, 0));
    }
    Bvh bvh = build_bvh(scene.primitives, 1, true);
    int depth = check_structure(bvh, scene);
    CHECK(depth <= kMaxDepth);
    // Rays along the row and across it.
    std::mt19937_64 rng(9);
    Comparison c;
    for (int i = 0; i < 2000; ++i) {
        double x = std::pow(1.02, uniform(rng, 0.0, 3000.0));
        Vec3 target{x, 0.0, 0.0};
        Vec3 origin =
            target + x * Vec3{uniform(rng, -0.01, 0.01), 0.0, 0.0} + 0.01 * x * random_unit(rng);
        compare(scene, bvh, Ray{origin, target - origin}, c);
    }
    check(c);
    CHECK(c.hits > 100);
}

TEST_CASE("bvh: packets of lines give each line's own crossings", "[bvh]") {
    // Volume mode walks neighbouring lattice lines together (traverse_packet); every line must
    // get exactly what it gets alone, meshes and unbounded primitives included, with the
    // AVX-512 and AVX2 walks (where the processor has them) and the portable one.
    const SimdLevel level = GENERATE(SimdLevel::avx512, SimdLevel::avx2, SimdLevel::portable);
    const strahl::testing::SimdLimit limit(level);
    INFO(strahl::testing::describe(level));
    Scene scene = random_scene(300, 4242);
    Bvh bvh = build_bvh(scene.primitives, 1, true);
    std::mt19937_64 rng(99);
    int differ = 0, crossed = 0;
    for (int bundle = 0; bundle < 3000; ++bundle) {
        const int n = 1 + bundle % kMaxPacket;
        // Half the bundles are parallel neighbours (as in a lattice), half any lines at all.
        Vec3 dir = random_unit(rng), side = glm::normalize(glm::cross(dir, random_unit(rng)));
        Vec3 origin{uniform(rng, -12, 12), uniform(rng, -12, 12), uniform(rng, -12, 12)};
        Ray lines[kMaxPacket];
        for (int r = 0; r < n; ++r)
            lines[r] =
                bundle % 2 == 0
                    ? Ray{origin + 0.01 * r * side, dir}
                    : Ray{Vec3{uniform(rng, -12, 12), uniform(rng, -12, 12), uniform(rng, -12, 12)},
                          random_unit(rng)};
        CrossingList got[kMaxPacket];
        CrossingList* out[kMaxPacket];
        for (int r = 0; r < kMaxPacket; ++r) out[r] = &got[r];
        all_crossings(scene, &bvh, lines, n, out);
        for (int r = 0; r < n; ++r) {
            CrossingList alone;
            all_crossings(scene, &bvh, lines[r], alone);
            bool equal = alone.size() == got[r].size() &&
                         std::equal(alone.begin(), alone.end(), got[r].begin(), same);
            differ += equal ? 0 : 1;
            crossed += alone.size() > 2 ? 1 : 0;  // more than the plane's two
        }
    }
    CHECK(differ == 0);
    CHECK(crossed > 1000);
}

TEST_CASE("bvh: packets of rays give each ray's own nearest hit and shadow", "[bvh]") {
    // Renders trace neighbouring camera rays, and then their shadow rays toward each light, as
    // packets (closest_hits, shadow_transmissions): every ray must get what it gets alone,
    // with transparent surfaces, stale shadow caches, and at every SIMD level.
    const SimdLevel level = GENERATE(SimdLevel::avx512, SimdLevel::avx2, SimdLevel::portable);
    const strahl::testing::SimdLimit limit(level);
    INFO(strahl::testing::describe(level));
    const bool spd = GENERATE(true, false);
    Scene scene = spd ? load_scene(spd_scene("balls-s3.nff").string()) : random_scene(300, 4343);
    if (spd) {
        // SPD has one material for all the balls: a glass one for every third ball.
        Material glass = scene.materials.back();
        glass.transparency = 0.5;
        scene.materials.push_back(glass);
        int ball = 0;
        for (Primitive& p : scene.primitives)
            if (std::holds_alternative<Sphere>(p.shape) && ball++ % 3 == 0)
                p.material = static_cast<int>(scene.materials.size() - 1);
    } else {
        for (size_t m = 1; m < scene.materials.size(); m += 2)
            scene.materials[m].transparency = 0.5;
    }
    const Bvh bvh = build_bvh(scene.primitives, 1, true);
    // Aimed at the balls, not at SPD's backdrop, which is far larger.
    Bounds box = scene_bounds(scene);
    if (spd) {
        box = Bounds{};
        for (const Primitive& p : scene.primitives)
            if (std::holds_alternative<Sphere>(p.shape)) box.expand(bounds(p.shape));
    }
    const double radius = glm::length(box.extent());
    std::mt19937_64 rng(spd ? 7 : 8);
    int differ = 0, hits = 0, shadowed = 0, partly_lit = 0;
    std::int32_t cache[kRayPacket];
    std::fill(cache, cache + kRayPacket, -1);
    std::string first_failure;
    for (int bundle = 0; bundle < 2000; ++bundle) {
        const int n = 1 + bundle % kRayPacket;
        Ray rays[kRayPacket];
        // Even bundles: neighbouring rays from one eye; odd ones: any rays at all.
        const Vec3 eye = box.center() + radius * random_unit(rng);
        const Vec3 target = random_in(box, rng);
        const Vec3 side = glm::normalize(glm::cross(target - eye, random_unit(rng)));
        for (int r = 0; r < n; ++r)
            rays[r] = bundle % 2 == 0 ? Ray{eye, target + 0.002 * radius * r * side - eye}
                                      : random_ray(box, bundle * 4 + r, rng);
        std::optional<Hit> got[kRayPacket];
        closest_hits(scene, bvh, rays, n, got);
        Ray shadow[kRayPacket];
        Range ranges[kRayPacket];
        std::int32_t* occluders[kRayPacket];
        std::int32_t leaving[kRayPacket];
        for (int r = 0; r < n; ++r) {
            auto ref = closest_hit(scene, &bvh, rays[r], Range::forward());
            bool same_hit =
                ref.has_value() == got[r].has_value() &&
                (!ref || (ref->t == got[r]->t && ref->part == got[r]->part &&
                          ref->element == got[r]->element && ref->prim == got[r]->prim));
            if (!same_hit && first_failure.empty())
                first_failure = "closest_hits differs: " + describe(rays[r]);
            differ += same_hit ? 0 : 1;
            hits += ref ? 1 : 0;
            // Shadow rays over part of the ray (to short of its hit) or all of it.
            shadow[r] = rays[r];
            ranges[r] = Range{0.0, ref && bundle % 3 != 0 ? 0.5 * ref->t : kInfinity};
            occluders[r] = bundle % 5 == 0 ? nullptr : &cache[r];
            // Some rays skip a primitive they would meet (what the shader does with the one a
            // ray leaves): the packet must skip it too.
            leaving[r] = ref && bundle % 4 == 1 ? ref->prim : -1;
        }
        double passed[kRayPacket];
        shadow_transmissions(scene, bvh, shadow, ranges, n, occluders, leaving, passed);
        for (int r = 0; r < n; ++r) {
            double alone =
                shadow_transmission(scene, &bvh, shadow[r], ranges[r], nullptr, leaving[r]);
            if (alone != passed[r] && first_failure.empty())
                first_failure = "shadow_transmissions differs: " + describe(shadow[r]);
            differ += alone == passed[r] ? 0 : 1;
            shadowed += alone == 0.0 ? 1 : 0;
            partly_lit += alone > 0.0 && alone < 1.0 ? 1 : 0;
        }
    }
    INFO(first_failure);
    INFO((spd ? "SPD balls: " : "random scene: ")
         << hits << " hits, " << shadowed << " shadowed, " << partly_lit << " partly lit");
    CHECK(differ == 0);
    // Guard the test: rays hit, are blocked, and pass through glass.
    CHECK(hits > 1000);
    CHECK(shadowed > 500);
    CHECK(partly_lit > 50);
}

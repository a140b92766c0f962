// The tree a parallel build makes: node for node, pair for pair and oct for oct the serial
// build's, for any number of threads, on random, clustered and degenerate boxes and on SPD
// scenes.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "accel/bvh_tree.h"
#include "geometry/triangle_mesh.h"
#include "intersect/scene_bvh.h"
#include "scene/load.h"

using namespace strahl;

namespace {

bool same_box(const Bounds& a, const Bounds& b) {
    return a.lo == b.lo && a.hi == b.hi;
}

/// How many entries of the two trees differ, over every array the build fills.
int differences(const BvhTree& a, const BvhTree& b) {
    int wrong = 0;
    wrong += a.nodes.size() == b.nodes.size() ? 0 : 1;
    for (size_t i = 0; i < std::min(a.nodes.size(), b.nodes.size()); ++i) {
        const BvhNode &x = a.nodes[i], &y = b.nodes[i];
        wrong += same_box(x.box, y.box) && x.offset == y.offset && x.count == y.count ? 0 : 1;
    }
    wrong += a.pairs.size() == b.pairs.size() ? 0 : 1;
    for (size_t i = 0; i < std::min(a.pairs.size(), b.pairs.size()); ++i) {
        const BvhPair &x = a.pairs[i], &y = b.pairs[i];
        for (int c = 0; c < 2; ++c) {
            for (int ax = 0; ax < 3; ++ax)
                wrong += x.lo[ax][c] == y.lo[ax][c] && x.hi[ax][c] == y.hi[ax][c] ? 0 : 1;
            wrong += x.index[c] == y.index[c] && x.count[c] == y.count[c] ? 0 : 1;
        }
    }
    wrong += a.octs.size() == b.octs.size() ? 0 : 1;
    for (size_t i = 0; i < std::min(a.octs.size(), b.octs.size()); ++i) {
        const BvhOct &x = a.octs[i], &y = b.octs[i];
        wrong += x.slots == y.slots && x.sphere_lanes == y.sphere_lanes ? 0 : 1;
        for (int c = 0; c < kOctWidth; ++c) {
            for (int ax = 0; ax < 3; ++ax)
                wrong += x.lo[ax][c] == y.lo[ax][c] && x.hi[ax][c] == y.hi[ax][c] ? 0 : 1;
            wrong += x.index[c] == y.index[c] && x.count[c] == y.count[c] ? 0 : 1;
        }
    }
    wrong += a.order == b.order ? 0 : 1;
    wrong += a.unbounded == b.unbounded ? 0 : 1;
    wrong += a.depth == b.depth ? 0 : 1;
    return wrong;
}

/// Builds over `boxes` with one thread and with several; every build must be the first.
void check_all_thread_counts(const std::vector<Bounds>& boxes, double traversal_cost) {
    BvhTree serial = build_bvh(boxes, traversal_cost, 1);
    collapse_to_octs(serial);
    for (int threads : {2, 3, 4, 7, 16, 0}) {
        CAPTURE(threads, boxes.size());
        BvhTree parallel = build_bvh(boxes, traversal_cost, threads);
        collapse_to_octs(parallel);
        CHECK(differences(serial, parallel) == 0);
    }
}

/// n boxes of random sizes, half of them in a few tight clusters (uneven subtrees, median
/// splits where centroids coincide).
std::vector<Bounds> random_boxes(size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-100.0, 100.0), size(0.0, 3.0);
    std::vector<Vec3> clusters;
    for (int k = 0; k < 5; ++k) clusters.push_back(Vec3{u(rng), u(rng), u(rng)});
    std::vector<Bounds> boxes;
    for (size_t i = 0; i < n; ++i) {
        Vec3 c = i % 2 == 0 ? Vec3{u(rng), u(rng), u(rng)} : clusters[i % clusters.size()];
        if (i % 7 == 0) c = clusters[0];  // exactly coincident centroids
        const Vec3 half{size(rng), size(rng), size(rng)};
        boxes.push_back(Bounds{c - half, c + half});
    }
    return boxes;
}

}  // namespace

TEST_CASE("bvh build: random boxes give the serial tree on any number of threads", "[bvh][build]") {
    for (size_t n : {size_t{1}, size_t{2}, size_t{5}, size_t{4097}, size_t{30000}, size_t{70001}})
        for (double cost : {kMeshTraversalCost, kSceneTraversalCost})
            check_all_thread_counts(random_boxes(n, static_cast<unsigned>(n)), cost);
}

TEST_CASE("bvh build: boxes in file order (sorted along x) give the serial tree too",
          "[bvh][build]") {
    // As scene files list them: neighbours next to each other, so each slice of a large node
    // that is gathered on a worker of its own covers a region of its own.
    std::vector<Bounds> boxes = random_boxes(90000, 3);
    std::sort(boxes.begin(), boxes.end(),
              [](const Bounds& a, const Bounds& b) { return a.center().x < b.center().x; });
    check_all_thread_counts(boxes, kSceneTraversalCost);
}

TEST_CASE("bvh build: degenerate boxes give the serial tree on any number of threads",
          "[bvh][build]") {
    SECTION("all boxes equal: median splits all the way down") {
        check_all_thread_counts(
            std::vector<Bounds>(40000, Bounds{Vec3{1.0, 2.0, 3.0}, Vec3{2.0, 3.0, 4.0}}),
            kSceneTraversalCost);
    }
    SECTION("points (flat boxes) on one plane") {
        std::vector<Bounds> boxes;
        for (int i = 0; i < 30000; ++i) {
            const Vec3 p{static_cast<double>(i % 173), static_cast<double>(i / 173), 0.0};
            boxes.push_back(Bounds{p, p});
        }
        check_all_thread_counts(boxes, kMeshTraversalCost);
    }
    SECTION("infinite and empty boxes among finite ones stay outside the tree") {
        std::vector<Bounds> boxes = random_boxes(20000, 7);
        std::vector<std::int32_t> outside;
        for (size_t i = 0; i < boxes.size(); ++i) {
            if (i % 97 == 0) boxes[i] = Bounds{};
            if (i % 101 == 5) boxes[i] = Bounds{Vec3{-kInfinity}, Vec3{kInfinity}};
            if (i % 97 == 0 || i % 101 == 5) outside.push_back(static_cast<std::int32_t>(i));
        }
        BvhTree serial = build_bvh(boxes, kSceneTraversalCost, 1);
        CHECK(serial.unbounded == outside);
        check_all_thread_counts(boxes, kSceneTraversalCost);
    }
    SECTION("only unbounded boxes: no tree") {
        std::vector<Bounds> boxes(9000, Bounds{Vec3{-kInfinity}, Vec3{kInfinity}});
        BvhTree tree = build_bvh(boxes, kSceneTraversalCost, 4);
        CHECK(tree.nodes.empty());
        CHECK(tree.unbounded.size() == 9000);
        check_all_thread_counts(boxes, kSceneTraversalCost);
    }
    SECTION("no boxes") {
        check_all_thread_counts({}, kSceneTraversalCost);
    }
}

TEST_CASE("bvh build: the scene's tree is the same on any number of threads", "[bvh][build]") {
    for (const char* name : {"balls-s4.nff", "rings-s3.nff"}) {
        CAPTURE(name);
        const Scene scene = load_scene(std::string(STRAHL_SOURCE_DIR) + "/scenes/spd/" + name);
        const Bvh serial = build_bvh(scene.primitives, 1);
        for (int threads : {2, 5, 0}) {
            CAPTURE(threads);
            const Bvh parallel = build_bvh(scene.primitives, threads);
            CHECK(differences(serial, parallel) == 0);
            CHECK(parallel.oct_spheres.size() == serial.oct_spheres.size());
            CHECK(parallel.pieces.size() == serial.pieces.size());
            CHECK(parallel.shapes.size() == serial.shapes.size());
        }
    }
}

TEST_CASE("bvh build: a mesh's tree and leaf order are the same on any number of threads",
          "[bvh][build]") {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-10.0, 10.0), d(-0.2, 0.2);
    std::vector<std::array<Vec3, 3>> corners(80000);
    for (auto& c : corners) {
        const Vec3 p{u(rng), u(rng), u(rng)};
        c = {p, p + Vec3{d(rng), d(rng), d(rng)}, p + Vec3{d(rng), d(rng), d(rng)}};
    }
    const TriangleMesh serial = make_triangle_mesh(corners, {}, 1);
    for (int threads : {2, 3, 0}) {
        CAPTURE(threads);
        const TriangleMesh parallel = make_triangle_mesh(corners, {}, threads);
        CHECK(differences(serial.geometry->bvh, parallel.geometry->bvh) == 0);
        CHECK(parallel.geometry->input_index == serial.geometry->input_index);
        CHECK(parallel.geometry->corners == serial.geometry->corners);
        CHECK(same_box(parallel.geometry->box, serial.geometry->box));
    }
}

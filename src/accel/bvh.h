// A bounding volume hierarchy over the scene's bounded primitives, built with the surface area
// heuristic, flattened into one array and packed in pairs of children for traversal. Unbounded
// primitives (planes, infinite cylinders) stay outside it and are tested on every ray.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/bounds.h"
#include "scene/scene.h"

namespace strahl {

/// One node of the flattened tree. An interior node's first child follows it in the array;
/// `offset` is the index of the second. A leaf holds `count` > 0 primitives starting at
/// `offset` in Bvh::order.
struct BvhNode {
    Bounds box;
    std::int32_t offset = 0;
    std::uint16_t count = 0;
};

/// The same tree packed for traversal: one entry per interior node, holding its two children's
/// boxes side by side ([axis][child]), so a pair of SIMD lanes tests both children at once.
struct BvhPair {
    double lo[3][2];
    double hi[3][2];
    std::int32_t index[2];   ///< an interior child's BvhPair, or a leaf's first slot in order
    std::uint16_t count[2];  ///< 0 for an interior child, else the leaf's primitive count
};

struct Bvh {
    std::vector<BvhNode> nodes;           ///< nodes[0] is the root (empty: no bounded primitive)
    std::vector<BvhPair> pairs;           ///< pairs[0] holds the root's children (if any)
    std::vector<std::int32_t> order;      ///< primitive indices, leaf by leaf
    std::vector<Shape> shapes;            ///< the shapes in the same order, contiguous for speed
    std::vector<std::int32_t> unbounded;  ///< primitives outside the tree
    double build_seconds = 0.0;
    int depth = 0;  ///< longest root-to-leaf path (1 for a lone leaf)
};

/// Builds the hierarchy (binned SAH, at most kMaxLeafSize primitives per leaf).
Bvh build_bvh(const std::vector<Primitive>& primitives);

inline constexpr int kMaxLeafSize = 4;

}  // namespace strahl

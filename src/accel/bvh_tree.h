// A bounding volume hierarchy over boxes, built with the surface area heuristic, flattened
// and packed in pairs of children for traversal (accel/bvh_traversal.h). The scene's BVH
// (intersect/scene_bvh.h) and each triangle mesh (geometry/triangle_mesh.h) are one of these.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/bounds.h"
#include "core/zeroed_pages.h"

namespace strahl {

/// One node of the flattened tree. An interior node's first child follows it in the array;
/// `offset` is the index of the second. A leaf holds `count` > 0 primitives starting at
/// `offset` in BvhTree::order.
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

/// The tree collapsed for the single-ray walk: each entry holds up to eight children's boxes
/// ([axis][child], the eight lanes of an AVX-512 register, or two AVX2 ones), taken from up
/// to three levels of the binary tree, so a ray takes about a third of the steps. Unused slots
/// hold an empty box no ray meets.
inline constexpr int kOctWidth = 8;
struct BvhOct {
    double lo[3][kOctWidth];
    double hi[3][kOctWidth];
    std::int32_t index[kOctWidth];   ///< an interior child's BvhOct, or a leaf's first slot
    std::uint16_t count[kOctWidth];  ///< 0 for an interior child, else the leaf's primitive count
    std::uint8_t slots = 0;          ///< children in use (2 to 8), the first ones
    /// Bit c set: child c is a leaf of one sphere, which the walk tests in the oct's own
    /// lanes (BvhTree::oct_spheres) instead of visiting the leaf.
    std::uint8_t sphere_lanes = 0;
};

/// The spheres of an oct's one-sphere leaves, [axis][child] as the boxes, for the walk to test
/// eight at once (accel/lane_shapes.h, sphere_hits) with the sphere's own arithmetic.
struct OctSpheres {
    double center[3][kOctWidth];
    double radius[kOctWidth];
};

struct BvhTree {
    /// nodes[0] is the root (empty: no bounded primitive). Traversal reads only the root and
    /// `pairs`, so the rest may be dropped once built (a mesh does, to save memory).
    BigArray<BvhNode> nodes;
    BigArray<BvhPair> pairs;  ///< pairs[0] holds the root's children (if any)
    /// octs[0] holds the root's children and their descendants; empty unless collapse_to_octs
    /// was called (the scene's tree: mesh trees serve packets of lines, which walk the pairs).
    BigArray<BvhOct> octs;
    /// oct_spheres[i] belongs to octs[i]; empty unless some oct has sphere lanes (the scene's
    /// tree fills them, intersect/scene_bvh.h).
    BigArray<OctSpheres> oct_spheres;
    BigArray<std::int32_t> order;         ///< primitive indices, leaf by leaf
    std::vector<std::int32_t> unbounded;  ///< primitives outside the tree
    double build_seconds = 0.0;
    int depth = 0;  ///< longest root-to-leaf path (1 for a lone leaf)
};

inline constexpr int kMaxLeafSize = 4;
/// Most lines a packet walk (traverse_packet in accel/bvh_traversal.h) takes at once.
inline constexpr int kMaxPacket = 16;
/// Most rays a ray packet walk (traverse_rays) takes at once: neighbouring camera rays, or
/// their shadow rays toward one light.
inline constexpr int kRayPacket = 16;

/// What visiting a node costs against testing one primitive, for the surface area heuristic.
/// A mesh's triangles are cheap (they meet a packet of lines in SIMD lanes) and its tree is
/// walked by packets: 1. The scene's primitives are quadrics with a square root, or whole
/// meshes, and single rays walk its tree eight children at a time: a quarter, which splits
/// more finely. For a mesh's tree that would split too finely for its cheap triangles.
inline constexpr double kMeshTraversalCost = 1.0;
inline constexpr double kSceneTraversalCost = 0.25;

/// Builds the tree over `boxes` (binned SAH, at most kMaxLeafSize boxes per leaf):
/// BvhTree::order indexes `boxes`. Empty or infinite boxes go to BvhTree::unbounded. Subtrees
/// are built on `threads` workers (0: all cores); the tree is the same for any number.
BvhTree build_bvh(std::span<const Bounds> boxes, double traversal_cost = kMeshTraversalCost,
                  int threads = 1);

/// Fills BvhTree::octs from the binary tree (which must still have its nodes): each oct
/// takes a node's children and opens the interior ones of largest area until it has eight.
void collapse_to_octs(BvhTree& bvh);

}  // namespace strahl

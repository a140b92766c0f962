// The scene's bounding volume hierarchy: the generic tree (accel/bvh_tree.h) over the bounded
// primitives, with their shapes copied in leaf order and the spheres of one-sphere leaves
// beside their octs (BvhTree::oct_spheres). Unbounded primitives (planes, infinite cylinders)
// stay outside it and are tested on every ray.
#pragma once

#include <vector>

#include "accel/bvh_tree.h"
#include "scene/scene.h"

namespace strahl {

/// Which piece of its primitive a slot of the tree holds: a long, tilted cylinder goes in as a
/// few pieces along its axis, each with a box of its own, far tighter than the whole one's
/// (intersect/pieces.h makes them and undoes them).
struct BvhPiece {
    std::uint8_t index = 0;
    std::uint8_t count = 1;  ///< 1: the whole primitive
};

struct Bvh : BvhTree {
    BigArray<Shape> shapes;  ///< the shapes in leaf order (as `order`), contiguous for speed
    /// pieces[k] for slot k; empty when no primitive is in pieces. A query meets a piece's
    /// primitive whole (so a nearest hit may come from another piece's box, and the same hit
    /// twice), and a query that counts crossings keeps only the piece's own (keep_own).
    std::vector<BvhPiece> pieces;
};

/// Builds the hierarchy over the scene's primitives; BvhTree::order indexes Scene::primitives.
/// Its build_seconds include the meshes' own trees, built when they were loaded. The tree is
/// built on `threads` workers (0: all cores), the same for any number. The walks read the
/// root node, the pairs and the octs; the other nodes are dropped before the shapes are copied
/// (two fifths of the tree's memory) unless `keep_nodes` (for tests of the tree's structure).
Bvh build_bvh(const Primitives& primitives, int threads = 1, bool keep_nodes = false);

}  // namespace strahl

// The scene's bounding volume hierarchy: the tree (accel/bvh_tree.h) over the bounded
// primitives, with their shapes copied in leaf order and the spheres of one-sphere leaves
// beside their octs (BvhTree::oct_spheres). Unbounded primitives (planes, infinite cylinders)
// stay outside it and are tested on every ray.
#pragma once

#include <vector>

#include "accel/bvh_tree.h"
#include "scene/scene.h"

namespace strahl {

struct Bvh : BvhTree {
    std::vector<Shape> shapes;  ///< the shapes in leaf order (as `order`), contiguous for speed
};

/// Builds the hierarchy over the scene's primitives; BvhTree::order indexes Scene::primitives.
/// Its build_seconds include the meshes' own trees, built when they were loaded.
Bvh build_bvh(const std::vector<Primitive>& primitives);

}  // namespace strahl

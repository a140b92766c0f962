// Walking the BVH along a ray: the slab test and the ordered, stack-based traversal that the
// scene-level queries (render/intersect.cpp) build on.
#pragma once

#include "accel/bvh.h"
#include "core/range.h"
#include "core/ray.h"

namespace strahl {

/// The ray's reciprocal direction, computed once per ray for the slab tests.
struct RayBoxTest {
    Vec3 origin;
    Vec3 inv_dir;
    bool negative[3];

    explicit RayBoxTest(const Ray& ray)
        : origin(ray.origin), inv_dir(1.0 / ray.dir.x, 1.0 / ray.dir.y, 1.0 / ray.dir.z) {
        for (int a = 0; a < 3; ++a) negative[a] = ray.dir[a] < 0.0;
    }

    /// Whether the ray meets the box within [lo, hi]. Comparisons are written so that the NaN
    /// of 0·inf (a ray in a box's face plane, parallel to it) leaves the interval unchanged.
    bool hits(const Bounds& b, double lo, double hi) const {
        for (int a = 0; a < 3; ++a) {
            double t0 = ((negative[a] ? b.hi[a] : b.lo[a]) - origin[a]) * inv_dir[a];
            double t1 = ((negative[a] ? b.lo[a] : b.hi[a]) - origin[a]) * inv_dir[a];
            // Widen the far side by a few ulps so rounding never culls a box the ray touches
            // (pbrt's 1 + 2γ₃).
            t1 *= 1.0 + 4.0 * std::numeric_limits<double>::epsilon();
            lo = t0 > lo ? t0 : lo;
            hi = t1 < hi ? t1 : hi;
            if (lo > hi) return false;
        }
        return true;
    }
};

/// Visits every leaf whose box the ray meets within `range`, nearer child first. `visit(first,
/// count)` gets a leaf's slice of Bvh::order and returns false to stop the walk. `range` is
/// re-read at every node, so a visitor that shrinks range.hi (closest hit) prunes the rest.
template <class Visit>
void traverse(const Bvh& bvh, const Ray& ray, const Range& range, Visit&& visit) {
    if (bvh.nodes.empty()) return;
    RayBoxTest test(ray);
    std::int32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const BvhNode& node = bvh.nodes[static_cast<size_t>(stack[--top])];
        if (!test.hits(node.box, range.lo, range.hi)) continue;
        if (node.count > 0) {
            if (!visit(node.offset, node.count)) return;
            continue;
        }
        std::int32_t first = static_cast<std::int32_t>(&node - bvh.nodes.data()) + 1;
        std::int32_t second = node.offset;
        if (test.negative[node.axis]) std::swap(first, second);
        stack[top++] = second;
        stack[top++] = first;
    }
}

}  // namespace strahl

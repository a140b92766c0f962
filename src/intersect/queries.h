// Scene-level queries over all primitives: the nearest hit (rendering), the light a shadow ray
// lets through, and every crossing of a line (volume mode, the ray explainer). Each runs over
// the scene's BVH when given one, or else as a plain loop over every primitive: the loop is
// the reference the BVH is tested against.
#pragma once

#include <optional>

#include "core/range.h"
#include "core/ray.h"
#include "geometry/crossing.h"
#include "intersect/scene_bvh.h"
#include "scene/scene.h"

namespace strahl {

/// The nearest hit with t strictly inside `range`. `bvh` may be null (plain loop). `leaving`
/// names a primitive the ray leaves and cannot meet again (-1: none), which is not tested:
/// the shader passes it for rays leaving a flat surface or the outside of a convex solid
/// (left_behind in intersect/surface.h), where the test would only find nothing.
std::optional<Hit> closest_hit(const Scene& scene, const Bvh* bvh, const Ray& ray, Range range,
                               std::int32_t leaving = -1);

/// The fraction of light that passes along the shadow ray within `range`: 0 behind any opaque
/// surface (the walk stops at the first one); each crossing of a transparent surface multiplies
/// it by that material's transparency. The product does not depend on the order (up to the
/// last bit, which can differ between the BVH and the loop), so no sorting is needed.
/// `occluder`, if given, names an opaque primitive to try first (-1: none) and is set to the
/// opaque primitive that blocked this ray: a cache of the last blocker, which never changes
/// the result. `leaving` as for closest_hit.
double shadow_transmission(const Scene& scene, const Bvh* bvh, const Ray& ray, Range range,
                           std::int32_t* occluder = nullptr, std::int32_t leaving = -1);

/// closest_hit(scene, &bvh, rays[r], Range::forward()) for `count` (at most kRayPacket) rays
/// at once, into out[r]: neighbouring camera rays walk the BVH together
/// (accel/bvh_traversal.h, traverse_rays). The same nearest hits; of two primitives hit at
/// exactly one distance, either may be named.
void closest_hits(const Scene& scene, const Bvh& bvh, const Ray* rays, int count,
                  std::optional<Hit>* out);

/// shadow_transmission(scene, &bvh, rays[r], ranges[r], occluders[r], leaving[r]) for `count`
/// (at most kRayPacket) rays from t = 0 at once, into passed[r]: the shadow rays of
/// neighbouring points toward one light walk together, each stopping at its first opaque
/// blocker. A ray that meets a transparent surface is finished alone, so the result is the
/// same.
void shadow_transmissions(const Scene& scene, const Bvh& bvh, const Ray* rays, const Range* ranges,
                          int count, std::int32_t* const* occluders, const std::int32_t* leaving,
                          double* passed);

/// Every crossing of every primitive along the whole line, sorted by t (ties keep primitive
/// order), each tagged with its primitive.
void all_crossings(const Scene& scene, const Bvh* bvh, const Ray& line, CrossingList& out);
/// The same for `count` (at most kMaxPacket) lines at once, *out[r] for lines[r]: the lines
/// walk the BVH, and each mesh's own tree, together (accel/bvh_traversal.h, traverse_packet),
/// with the same answers as one line at a time. For neighbouring parallel lines (a volume
/// lattice) that is cheaper.
void all_crossings(const Scene& scene, const Bvh* bvh, const Ray* lines, int count,
                   CrossingList* const* out);

// The plain loops, for tests and tiny scenes.
inline std::optional<Hit> closest_hit(const Scene& scene, const Ray& ray, Range range) {
    return closest_hit(scene, nullptr, ray, range);
}
inline double shadow_transmission(const Scene& scene, const Ray& ray, Range range) {
    return shadow_transmission(scene, nullptr, ray, range);
}
inline void all_crossings(const Scene& scene, const Ray& line, CrossingList& out) {
    all_crossings(scene, nullptr, line, out);
}

}  // namespace strahl

// The recursive Whitted shader: ambient, Lambert and Phong terms with hard shadows, mirror
// reflection and Snell refraction weighted by Schlick's Fresnel term. The rules are written
// out for students in docs/rendering.md.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/ray.h"
#include "intersect/scene_bvh.h"
#include "render/ray_counts.h"
#include "render/shading_record.h"
#include "scene/scene.h"

namespace strahl {

/// Entries of a thread's shadow cache (TraceContext::occluders): 64 KiB, whatever the scene.
inline constexpr std::size_t kShadowCacheEntries = std::size_t{1} << 14;

/// One thread's view of a render. `occluders` is the shadow cache (Haines and Greenberg's
/// light buffer in its simplest form): for each light and each primitive a shadow ray leaves,
/// the opaque primitive that last blocked such a ray, tried before the BVH walk. Rays leaving
/// the same object toward the same light are mostly blocked by the same neighbour, which one
/// entry per light and depth would forget each time the ray tree moves on. The pairs share
/// kShadowCacheEntries slots, so a large scene's pairs overwrite each other; an opaque blocker
/// gives 0 whichever one is found, so the image does not change.
struct TraceContext {
    const Scene& scene;
    RayCounts& counts;
    const Bvh* bvh = nullptr;  ///< the scene's BVH; null: plain loops over the primitives
    /// kShadowCacheEntries entries, -1 = none yet; null: no cache
    std::int32_t* occluders = nullptr;
};

/// Radiance arriving along `ray` (not counted here: the caller counts its own ray by kind).
/// `depth` is the ray's depth (camera ray = 1); `weight` its weight in the pixel, for the
/// optional cutoff.
/// With `record`, everything the shader does for this ray and its descendants is written into
/// it (see render/shading_record.h). `leaving`: the primitive the ray leaves, if it cannot meet
/// it again (closest_hit in intersect/queries.h), else -1.
Color trace(const TraceContext& ctx, const Ray& ray, int depth, double weight,
            ShadingRecord* record = nullptr, std::int32_t leaving = -1);

/// trace(ctx, rays[r], depth, weights[r]) for `count` (at most kRayPacket, intersect/queries.h)
/// rays, into out[r], with the same colours: for neighbouring camera rays, whose nearest hits,
/// and then whose shadow rays toward each light, walk the BVH as packets.
void trace_rays(const TraceContext& ctx, const Ray* rays, int count, int depth,
                const double* weights, Color* out);

}  // namespace strahl

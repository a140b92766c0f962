// The recursive Whitted shader: ambient, Lambert and Phong terms with hard shadows, mirror
// reflection and Snell refraction weighted by Schlick's Fresnel term. The rules are written
// out for students in docs/rendering.md.
#pragma once

#include "accel/bvh.h"
#include "core/ray.h"
#include "render/ray_counts.h"
#include "scene/scene.h"

namespace strahl {

struct TraceContext {
    const Scene& scene;
    RayCounts& counts;
    const Bvh* bvh = nullptr;  ///< the scene's BVH; null: plain loops over the primitives
};

/// Radiance arriving along `ray` (not counted here: the caller counts its own ray by kind).
/// `depth` is the ray's depth (camera ray = 1); `weight` its weight in the pixel, for the
/// optional cutoff.
Color trace(const TraceContext& ctx, const Ray& ray, int depth, double weight);

}  // namespace strahl

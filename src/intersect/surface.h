// The shading record, computed once for the winning hit: where, which way the surface faces,
// which material. The nearest-hit search itself carries only the cheap Hit.
#pragma once

#include "core/ray.h"
#include "geometry/hit.h"
#include "scene/scene.h"

namespace strahl {

struct SurfacePoint {
    Vec3 point{0.0};   ///< on the surface (re-projected, so its error is relative to |point|)
    Vec3 normal{0.0};  ///< outward unit normal of the solid
    Vec3 facing{0.0};  ///< the normal turned to face the incoming ray
    /// The normal to shade with: interpolated for smooth triangles, facing the incoming ray
    /// (where the interpolation turns away from it, `facing`).
    Vec3 shading{0.0};
    bool front_face = true;  ///< the ray arrived from outside (against the outward normal)
    int prim = -1;
    int material = 0;
};

SurfacePoint surface_point(const Scene& scene, const Ray& ray, const Hit& hit);

/// The primitive that rays leaving `sp` on its facing side (shadow and reflected rays) cannot
/// meet again, for the shader's queries to skip (closest_hit in intersect/queries.h), or -1: a
/// flat surface, whichever its side, or the outside of a convex solid. Its test would find
/// nothing, the rays starting off the surface (offset_origin in core/numeric.h). On SPD rings a
/// sixth of the cylinder tests were such, each a costly one: the ray starts within the radius,
/// so the quick miss cannot reject it.
std::int32_t left_behind(const Scene& scene, const SurfacePoint& sp);

}  // namespace strahl

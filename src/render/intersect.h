// Scene-level queries over all primitives: the nearest hit (rendering), the light a shadow ray
// lets through, and every crossing of a line (volume mode, the ray explainer). A plain loop for
// now; an acceleration structure answers the same questions and is tested against this loop.
#pragma once

#include <optional>

#include "core/range.h"
#include "core/ray.h"
#include "geometry/crossing.h"
#include "scene/scene.h"

namespace strahl {

std::optional<Hit> closest_hit(const Scene& scene, const Ray& ray, Range range);

/// The fraction of light that passes along the shadow ray within `range`: 0 behind any opaque
/// surface; each crossing of a transparent surface multiplies it by that material's
/// transparency. The product does not depend on the order, so no sorting is needed.
double shadow_transmission(const Scene& scene, const Ray& ray, Range range);

/// Every crossing of every primitive along the whole line, sorted by t (ties keep primitive
/// order), each tagged with its primitive.
void all_crossings(const Scene& scene, const Ray& line, CrossingList& out);

}  // namespace strahl

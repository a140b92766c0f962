// Debug images ("arbitrary output values") instead of the shaded one: what the camera rays hit,
// seen as normals, distances, crossing counts or object ids. They show what the intersection
// core computes before any shading rule is applied.
#pragma once

#include <optional>
#include <string_view>

#include "core/image.h"
#include "render/render.h"
#include "scene/scene.h"

namespace strahl {

enum class Aov {
    normal,  ///< the shading normal at the nearest hit, as colour 0.5 + 0.5·n (background black)
    depth,   ///< distance to the nearest hit, log scale: white nearest, dark at the 98th percentile
    hits,    ///< how many surfaces the camera ray crosses beyond the eye (98th percentile: white)
    object,  ///< a colour per primitive, from its index (background black)
};

std::optional<Aov> aov_from_name(std::string_view name);

/// One ray through each pixel's centre (ids and counts do not average), on all cores. Honours
/// options.threads, region, cancel and on_progress like render().
RenderResult render_aov(const Scene& scene, const RenderOptions& options, Aov aov);

}  // namespace strahl

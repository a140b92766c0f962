// The figure of one ray as SVG, the picture the coursework's sheet draws by hand for the
// segment categories: the ray as an axis of t with every crossing marked and labelled (enter,
// exit or touch; t; the point; the object; the Probe's F) and its pieces coloured by category
// with their lengths; below it, the ray over the scene's objects seen along the world axis most
// nearly perpendicular to it (for the exercise's cylinder about z: the view from above).
#pragma once

#include <string>

#include "explain/ray_path.h"
#include "intersect/scene_bvh.h"
#include "scene/scene.h"

namespace strahl {

/// The SVG document (UTF-8, standalone). `title` heads it: the command that asked for it. The
/// view's outlines come from casting lines along the view axis through the scene, as the
/// volume estimate does: a cell is an object's where its line crosses the object.
std::string ray_figure_svg(const Scene& scene, const Bvh& bvh, const RayPath& path,
                           const std::string& title);

}  // namespace strahl

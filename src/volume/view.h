// Where volume rays come from: a window of parallel rays, or a camera at a point with an image
// plane (central projection). Fitted around the solids' bounds from a direction, or taken from
// the scene's camera; and the fixed set of directions that --views K uses.
#pragma once

#include <string>
#include <vector>

#include "core/bounds.h"
#include "core/math.h"
#include "scene/scene.h"

namespace strahl {

enum class VolumeProjection { parallel, central };

/// A rectangle of rays. Parallel: rays of direction `forward` start on the window centred at
/// `origin` spanned by half_width·right and half_height·up. Central: rays start at the eye
/// `origin` and pass through the image plane at distance 1 along `forward`, whose rectangle has
/// half extents half_width and half_height (the tangents of the half angles).
struct VolumeView {
    VolumeProjection projection = VolumeProjection::parallel;
    Vec3 origin{0.0};
    Vec3 forward{0.0, 0.0, 1.0};
    Vec3 right{1.0, 0.0, 0.0};
    Vec3 up{0.0, 1.0, 0.0};
    double half_width = 1.0;
    double half_height = 1.0;
    /// The scene's camera (scene_camera_view) rather than a view fitted around the solids: what
    /// a user changes when a solid does not fit in it.
    bool scene_camera = false;
};

/// The default direction the solids are seen from: oblique to every axis, so no face of an
/// axis-aligned box lines up with the rays (40° around, 40° down).
Vec3 default_view_direction();

/// Parallel rays along `dir` through a window around the solids' projection (each solid
/// bounded by its box and, where tighter, its bounding sphere), enlarged by `margin` (> 1, so
/// no ray on the border can meet them), in front of them all.
VolumeView fit_parallel_view(const Primitives& solids, const Vec3& dir, double margin);

/// A camera on the line through the centre of the solids' box along `dir`, `distance` times
/// the box's half-diagonal away (> 1), looking at that centre, with an image just wide enough
/// (times `margin`) for the box.
VolumeView fit_central_view(const Primitives& solids, const Vec3& dir, double distance,
                            double margin);

/// The scene's camera as a view: perspective → central, orthographic → parallel; the image's
/// aspect ratio is kept.
VolumeView scene_camera_view(const Camera& camera, int width, int height);

/// Whether a shape lies wholly in the view: in front of the eye (central) or of the window's
/// plane (parallel), and within the image or window. Inside and the two outsides are proven by
/// the shape's own points (a box's corners, a mesh's vertices) or its ball; where its box or
/// ball only fails to prove it inside, the answer is unknown and the view's rays must tell.
enum class InView { inside, beside, behind, unknown };
InView shape_in_view(const VolumeView& view, const Shape& shape);

/// The scene camera moved to K positions around its look_at point at its distance, the first
/// its own, the others spread over the sphere (a spherical Fibonacci set), each looking at
/// look_at with the camera's field of view: the coursework's average over eye positions.
std::vector<Camera> cameras_around(const Camera& camera, int k);

/// K fixed directions spread over a hemisphere (a spherical Fibonacci set; opposite directions
/// would give the same parallel projection), the first being default_view_direction().
std::vector<Vec3> fixed_view_directions(int k);

}  // namespace strahl

// Camera rays: the central (perspective) and the parallel (orthographic) projection.
#pragma once

#include "core/ray.h"
#include "scene/scene.h"

namespace strahl {

/// The camera's orthonormal frame and the half-extent of its view, ready to make rays.
/// Right-handed: right = forward × up, so a camera looking down +z with +y up has right = -x.
struct CameraRig {
    Projection projection = Projection::perspective;
    Vec3 eye{0.0};
    Vec3 forward{0.0, 0.0, 1.0};
    Vec3 right{-1.0, 0.0, 0.0};
    Vec3 up{0.0, 1.0, 0.0};
    double half_width = 1.0;  ///< perspective: tan of half the horizontal angle; ortho: world units
    double half_height = 1.0;
    int width = 1;
    int height = 1;
};

/// Requires a valid camera (eye != look_at, up not parallel to the view), as the builder ensures.
CameraRig make_camera_rig(const Camera& camera, int width, int height);

/// The ray through image position (px, py), in pixels from the top-left corner of the full
/// image: the centre of pixel (i, j) is (i + 0.5, j + 0.5). Directions are unit length.
Ray camera_ray(const CameraRig& rig, double px, double py);

}  // namespace strahl

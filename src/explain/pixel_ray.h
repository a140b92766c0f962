// The camera ray through one pixel, exactly as the renderer makes it: the pixel's samples at the
// render's positions (render/sampling.h) through the scene's camera (scene/camera_rig.h), or the
// pixel's centre, where the AOVs look. Pixels count from 0, x to the right and y down from the
// top-left corner, as in --region; samples count from 0 in the pattern's order.
#pragma once

#include "core/ray.h"
#include "scene/scene.h"

namespace strahl {

struct PixelRay {
    int x = 0, y = 0;
    int sample = -1;     ///< index into the pixel's pattern, or -1: the pixel's centre
    int samples = 1;     ///< the pattern's size, the scene's samples per pixel
    Vec2 position{0.0};  ///< where the ray crosses the image, in pixels from the top-left
    Ray ray;
};

/// The ray of sample `sample` (-1: the centre) of pixel (x, y) of an image of `image`'s size
/// and samples seen through `camera`. Throws InputError naming the flag for a pixel outside
/// the image or a sample outside the pattern.
PixelRay pixel_ray(const Camera& camera, const ImageSettings& image, int x, int y, int sample);

}  // namespace strahl

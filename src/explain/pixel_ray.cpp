// A pixel's camera rays, made as render() makes them.
#include "explain/pixel_ray.h"

#include <fmt/core.h>

#include "core/diag.h"
#include "render/sampling.h"
#include "scene/camera_rig.h"

namespace strahl {

PixelRay pixel_ray(const Camera& camera, const ImageSettings& image, int x, int y, int sample) {
    if (x < 0 || x >= image.width || y < 0 || y >= image.height)
        throw InputError(
            fmt::format("--pixel {} {}: the image is {}x{}, so x must be 0 to {} and "
                        "y 0 to {} (from the top-left corner)",
                        x, y, image.width, image.height, image.width - 1, image.height - 1));
    if (sample < -1 || sample >= image.samples)
        throw InputError(
            fmt::format("--sample {}: the pixel has {} sample{} (counted from 0), so "
                        "the sample must be 0{}",
                        sample, image.samples, image.samples == 1 ? "" : "s",
                        image.samples == 1 ? "" : fmt::format(" to {}", image.samples - 1)));
    PixelRay r;
    r.x = x;
    r.y = y;
    r.sample = sample;
    r.samples = image.samples;
    Vec2 offset{0.5, 0.5};
    if (sample >= 0) offset = pixel_samples(image.samples)[static_cast<size_t>(sample)];
    // The renderer's own sum, x + s.x, so the ray is the same to the last bit.
    r.position = {x + offset.x, y + offset.y};
    r.ray =
        camera_ray(make_camera_rig(camera, image.width, image.height), r.position.x, r.position.y);
    return r;
}

}  // namespace strahl

// One ray explained in full, for `strahl ray` and a click in `strahl view`: its crossings with
// the Probe, its pieces, its volume contribution and the shader's tree; for a camera ray, also
// every sample of its pixel and the colour the render writes there. Written out as text here;
// the command line writes the same as JSON.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "explain/pixel_ray.h"
#include "explain/ray_path.h"
#include "render/shading_record.h"

namespace strahl {

/// One sample of a pixel as the renderer traces it.
struct PixelSample {
    Vec2 position{0.0};  ///< in pixels from the image's top-left corner
    bool hit = false;
    int prim = -1;  ///< the first primitive hit
    Color color{0.0};
};

/// A pixel as the renderer computes it: every sample, and their mean.
struct PixelReport {
    PixelRay explained;  ///< the ray explained above it (a sample, or the centre)
    Projection projection = Projection::perspective;
    int width = 0, height = 0;
    std::vector<PixelSample> samples;
    Color mean{0.0};              ///< what the render stores (linear, as an EXR keeps it)
    unsigned char srgb8[3] = {};  ///< what an 8-bit file (PNG) gets
};

struct Explanation {
    std::string command;  ///< how to ask for it again: "scene.scene --pixel 3 4"
    RayPath path;
    ShadingRecord shading;
    int max_depth = 1;
    std::optional<PixelReport> pixel;
};

/// The ray's path (with `rule` for the inside) and the shader's tree for it.
Explanation explain_ray(const Scene& scene, const Bvh& bvh, const Ray& ray, InsideRule rule);

/// The ray of `pixel` (made by pixel_ray with `camera` and the scene's image settings)
/// explained, with the pixel's samples traced as render() traces them. The camera is the
/// scene's, or the one the preview has moved.
Explanation explain_pixel(const Scene& scene, const Bvh& bvh, const Camera& camera,
                          const PixelRay& pixel, InsideRule rule);

/// The explanation as `strahl ray` prints it.
std::string explanation_text(const Scene& scene, const Explanation& e);

/// "'label'" for a labelled primitive, else "sphere at file:line:col".
std::string object_name(const Scene& scene, int prim);
/// "ray", "reflection", "refraction".
const char* kind_name(ShadingRecord::Kind k);

}  // namespace strahl

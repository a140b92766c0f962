// The debug images, one camera ray per pixel.
#include "render/aov.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>

#include "core/parallel.h"
#include "core/srgb.h"
#include "intersect/queries.h"
#include "intersect/surface.h"
#include "scene/camera_rig.h"

namespace strahl {

namespace {

/// A well-spread colour for an index: the golden-ratio hue walk, full saturation.
Color id_color(int id) {
    double h = std::fmod(0.61803398875 * (id + 1), 1.0) * 6.0;
    double x = 1.0 - std::abs(std::fmod(h, 2.0) - 1.0);
    Color c = h < 1   ? Color{1, x, 0}
              : h < 2 ? Color{x, 1, 0}
              : h < 3 ? Color{0, 1, x}
              : h < 4 ? Color{0, x, 1}
              : h < 5 ? Color{x, 0, 1}
                      : Color{1, 0, x};
    return 0.15 + 0.85 * c;
}

/// Debug values are meant to be seen as they are: decoded here so that the file's sRGB
/// encoding gives them back (0.5 is written as 128).
Color display(const Color& c) {
    return {linear_from_srgb(static_cast<float>(c.r)), linear_from_srgb(static_cast<float>(c.g)),
            linear_from_srgb(static_cast<float>(c.b))};
}

}  // namespace

std::optional<Aov> aov_from_name(std::string_view name) {
    if (name == "normal") return Aov::normal;
    if (name == "depth") return Aov::depth;
    if (name == "hits") return Aov::hits;
    if (name == "object") return Aov::object;
    return std::nullopt;
}

RenderResult render_aov(const Scene& scene, const RenderOptions& options, Aov aov) {
    const ImageSettings& settings = scene.image;
    Region region;
    RenderResult result = blank_result(scene, options, region);
    const Bvh bvh = build_bvh(scene.primitives, options.threads);
    result.build_seconds = bvh.build_seconds;
    const CameraRig rig = make_camera_rig(scene.camera, settings.width, settings.height);
    result.threads = worker_count(options.threads);

    // Depths and counts are normalised by the image's largest, so they are kept raw first.
    std::vector<double> raw(static_cast<size_t>(region.pixels()), 0.0);
    std::vector<CrossingList> scratch(static_cast<size_t>(result.threads));
    std::vector<std::uint64_t> cast(static_cast<size_t>(result.threads), 0);  // per worker
    auto start = std::chrono::steady_clock::now();
    parallel_for(
        static_cast<size_t>(region.height()), options.threads,
        [&](size_t row, int worker) {
            if (options.cancel && options.cancel->load(std::memory_order_relaxed)) return;
            int y = region.y0 + static_cast<int>(row);
            cast[static_cast<size_t>(worker)] += static_cast<std::uint64_t>(region.width());
            for (int x = region.x0; x < region.x1; ++x) {
                Ray ray = camera_ray(rig, x + 0.5, y + 0.5);
                size_t i =
                    row * static_cast<size_t>(region.width()) + static_cast<size_t>(x - region.x0);
                if (aov == Aov::hits) {
                    CrossingList& c = scratch[static_cast<size_t>(worker)];
                    all_crossings(scene, &bvh, ray, c);
                    raw[i] = static_cast<double>(std::count_if(
                        c.begin(), c.end(), [](const Crossing& k) { return k.t > 0.0; }));
                    continue;
                }
                auto hit = closest_hit(scene, &bvh, ray, Range::forward());
                if (!hit) continue;
                SurfacePoint sp = surface_point(scene, ray, *hit);
                Color c{0.0};
                if (aov == Aov::normal) c = 0.5 + 0.5 * sp.shading;
                if (aov == Aov::object) c = id_color(sp.prim);
                if (aov == Aov::depth) raw[i] = hit->t * glm::length(ray.dir);
                result.image.set(x - region.x0, static_cast<int>(row), display(c));
            }
        },
        options.on_progress);
    if (aov == Aov::depth || aov == Aov::hits) {
        // Scaled up to the 98th percentile, so a few far pixels do not set the scale.
        std::vector<double> seen;
        for (double v : raw)
            if (v > 0.0) seen.push_back(v);
        double top = 0.0, near = 0.0;
        if (!seen.empty()) {
            auto k = static_cast<std::ptrdiff_t>(0.98 * static_cast<double>(seen.size() - 1));
            std::nth_element(seen.begin(), seen.begin() + k, seen.end());
            top = seen[static_cast<size_t>(k)];
            near = *std::min_element(seen.begin(), seen.end());
        }
        for (int y = 0; y < region.height(); ++y)
            for (int x = 0; x < region.width(); ++x) {
                double v = raw[static_cast<size_t>(y) * static_cast<size_t>(region.width()) +
                               static_cast<size_t>(x)];
                // Depth: near is white, far grey, nothing black; hits: more is brighter.
                double f = 0.0;
                if (aov == Aov::hits && top > 0.0) f = std::min(1.0, v / top);
                // Distances on a log scale: a plane to the horizon spans orders of magnitude.
                if (aov == Aov::depth && v > 0.0 && top > near)
                    f = std::clamp(std::log(v / near) / std::log(top / near), 0.0, 1.0);
                if (aov == Aov::depth && v > 0.0) f = 1.0 - 0.8 * f;
                result.image.set(x, y, display(Color{f}));
            }
    }
    for (std::uint64_t n : cast) result.counts.camera += n;
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.cancelled = options.cancel && options.cancel->load();
    return result;
}

}  // namespace strahl

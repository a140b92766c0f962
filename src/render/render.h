// The pixel loop: tiles of the image shared out to worker threads, each pixel the average of
// its samples. Every pixel is computed alone from the same inputs, so the image is the same
// bytes for any thread count.
#pragma once

#include <atomic>
#include <functional>

#include "core/image.h"
#include "render/ray_counts.h"
#include "scene/scene.h"

namespace strahl {

/// A rectangle of pixels, x0 <= x < x1 and y0 <= y < y1, in full-image coordinates.
struct Region {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
    long long pixels() const { return static_cast<long long>(width()) * height(); }
};

struct RenderOptions {
    int threads = 0;  ///< 0: one per hardware thread
    /// Only these pixels; an empty region (the default) means the whole image.
    Region region;
    /// Called on the calling thread about ten times a second with the fraction done.
    std::function<void(double)> on_progress;
    /// When set to true by another thread (Ctrl-C), workers stop after their current tile.
    const std::atomic<bool>* cancel = nullptr;
};

struct RenderResult {
    Image image;
    RayCounts counts;
    double build_seconds = 0.0;  ///< building the BVH (SPD reports preprocessing apart)
    double seconds = 0.0;        ///< wall time of the pixel loop
    int threads = 1;
    bool cancelled = false;
};

/// Renders scene.image.width × height (or options.region of it) with scene.image.samples
/// samples per pixel. The calling thread only waits and reports progress.
RenderResult render(const Scene& scene, const RenderOptions& options);

/// Where every render starts (render, render_aov): `region` set to the pixels to render
/// (options.region, or the whole image when that is empty), and a result holding a black
/// image of that size placed in the full frame.
RenderResult blank_result(const Scene& scene, const RenderOptions& options, Region& region);

}  // namespace strahl

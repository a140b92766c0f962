// Tiles, threads and the per-pixel sample loop.
#include "render/render.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <vector>

#include "core/parallel.h"
#include "core/worker_pool.h"
#include "intersect/queries.h"
#include "render/sampling.h"
#include "render/whitted.h"
#include "scene/camera_rig.h"

namespace strahl {

namespace {

constexpr int kTileSize = 16;

struct Tile {
    int x0, y0, x1, y1;
};

std::vector<Tile> make_tiles(const Region& r) {
    std::vector<Tile> tiles;
    for (int y = r.y0; y < r.y1; y += kTileSize)
        for (int x = r.x0; x < r.x1; x += kTileSize)
            tiles.push_back({x, y, std::min(x + kTileSize, r.x1), std::min(y + kTileSize, r.y1)});
    return tiles;
}

}  // namespace

RenderResult blank_result(const Scene& scene, const RenderOptions& options, Region& region) {
    const ImageSettings& settings = scene.image;
    region = options.region;
    if (region.pixels() <= 0) region = {0, 0, settings.width, settings.height};
    RenderResult result;
    result.image = Image(region.width(), region.height());
    result.image.x_origin = region.x0;
    result.image.y_origin = region.y0;
    result.image.full_width = settings.width;
    result.image.full_height = settings.height;
    return result;
}

RenderResult render(const Scene& scene, const RenderOptions& options) {
    const ImageSettings& settings = scene.image;
    Region region;
    RenderResult result = blank_result(scene, options, region);

    const Bvh bvh = build_bvh(scene.primitives, options.threads);
    result.build_seconds = bvh.build_seconds;
    const CameraRig rig = make_camera_rig(scene.camera, settings.width, settings.height);
    const std::vector<Vec2> samples = pixel_samples(settings.samples);
    const std::vector<Tile> tiles = make_tiles(region);
    const int threads =
        std::min(worker_count(options.threads), std::max(1, static_cast<int>(tiles.size())));
    result.threads = threads;

    std::atomic<size_t> next_tile{0};
    std::atomic<long long> pixels_done{0};
    std::vector<RayCounts> counts(static_cast<size_t>(threads));
    // A worker that throws (out of memory) stops the others; run_on_workers rethrows.
    std::atomic<bool> failed{false};

    auto render_tiles = [&](size_t id) {
        std::vector<std::int32_t> occluders(kShadowCacheEntries, -1);
        // Counted here and handed over at the end: every ray counts, and the threads' counters
        // side by side in `counts` would share a cache line and slow each other down.
        RayCounts local;
        TraceContext ctx{scene, local, &bvh, occluders.data()};
        const double inv_samples = 1.0 / static_cast<double>(samples.size());
        for (size_t t = next_tile++; t < tiles.size(); t = next_tile++) {
            if (failed.load(std::memory_order_relaxed)) break;
            if (options.cancel && options.cancel->load(std::memory_order_relaxed)) break;
            const Tile& tile = tiles[t];
            // The tile's camera rays in packets of neighbours: blocks of 4x4 pixels, each
            // pixel's samples in turn. Each pixel adds its samples up in their order.
            Ray rays[kRayPacket];
            Color colors[kRayPacket];
            size_t pixel_of[kRayPacket];
            int n = 0;
            const int tile_width = tile.x1 - tile.x0;
            std::vector<Color> sums(static_cast<size_t>(tile_width * (tile.y1 - tile.y0)),
                                    Color{0.0});
            double weights[kRayPacket];
            std::fill(weights, weights + kRayPacket, 1.0);
            auto flush = [&] {
                trace_rays(ctx, rays, n, 1, weights, colors);
                for (int k = 0; k < n; ++k) sums[pixel_of[k]] += colors[k];
                n = 0;
            };
            for (int by = tile.y0; by < tile.y1; by += 4)
                for (int bx = tile.x0; bx < tile.x1; bx += 4)
                    for (int y = by; y < std::min(by + 4, tile.y1); ++y)
                        for (int x = bx; x < std::min(bx + 4, tile.x1); ++x)
                            for (const Vec2& s : samples) {
                                rays[n] = camera_ray(rig, x + s.x, y + s.y);
                                pixel_of[n++] =
                                    static_cast<size_t>((y - tile.y0) * tile_width + (x - tile.x0));
                                ++ctx.counts.camera;
                                if (n == kRayPacket) flush();
                            }
            if (n > 0) flush();
            for (int y = tile.y0; y < tile.y1; ++y)
                for (int x = tile.x0; x < tile.x1; ++x)
                    result.image.set(
                        x - region.x0, y - region.y0,
                        sums[static_cast<size_t>((y - tile.y0) * tile_width + (x - tile.x0))] *
                            inv_samples);
            pixels_done += static_cast<long long>(tile.x1 - tile.x0) * (tile.y1 - tile.y0);
        }
        counts[id] = local;
    };
    auto worker = [&](int id) {
        try {
            render_tiles(static_cast<size_t>(id));
        } catch (...) {
            failed = true;
            throw;
        }
    };

    auto start = std::chrono::steady_clock::now();
    const double total = static_cast<double>(region.pixels());
    run_on_workers(threads, worker, [&] {
        if (options.on_progress) options.on_progress(static_cast<double>(pixels_done) / total);
    });
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (options.on_progress) options.on_progress(1.0);
    for (const RayCounts& c : counts) result.counts += c;
    result.cancelled =
        options.cancel && options.cancel->load() && pixels_done.load() < region.pixels();
    return result;
}

}  // namespace strahl

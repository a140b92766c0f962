// `strahl render SCENE`: load, check every setting, render, write the image, report.
#include <fmt/core.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include "app/commands.h"
#include "app/flag_checks.h"
#include "app/interrupt.h"
#include "app/progress.h"
#include "core/diag.h"
#include "core/limits.h"
#include "core/memory_budget.h"
#include "core/parallel.h"
#include "core/worker_pool.h"
#include "io/image_formats.h"
#include "io/save_image.h"
#include "render/aov.h"
#include "render/render.h"
#include "scene/load.h"

namespace strahl {

namespace {

struct RenderArgs {
    std::string scene;
    std::string output;
    int width = 0, height = 0, spp = 0, max_depth = 0, threads = 0;
    std::vector<int> region;
    bool quiet = false;
    bool stats = false;
    bool save_partial = false;
    std::string aov;
};

std::string default_output(const std::string& scene) {
    return std::filesystem::path(scene).stem().string() + ".png";
}

/// "12.3 M" style counts for the one-line summary.
std::string short_count(std::uint64_t n) {
    if (n >= 1'000'000) return fmt::format("{:.2f} M", static_cast<double>(n) / 1e6);
    if (n >= 10'000) return fmt::format("{:.1f} k", static_cast<double>(n) / 1e3);
    return std::to_string(n);
}

Region parse_region(const std::vector<int>& v, int width, int height) {
    if (v.empty()) return {};
    Region r{v[0], v[1], v[2], v[3]};
    if (r.x0 < 0 || r.y0 < 0 || r.x1 > width || r.y1 > height || r.x0 >= r.x1 || r.y0 >= r.y1)
        throw InputError(fmt::format(
            "--region {} {} {} {} is not a non-empty rectangle inside the {}x{} image "
            "(X0 Y0 inclusive, X1 Y1 exclusive: 0 <= X0 < X1 <= {}, 0 <= Y0 < Y1 <= {})",
            r.x0, r.y0, r.x1, r.y1, width, height, width, height));
    return r;
}

int run_render(const RenderArgs& args) {
    std::string output = args.output.empty() ? default_output(args.scene) : args.output;
    check_output_path(output);
    // For a format strahl does not encode itself, the image library loads in the background
    // while the scene is read, its tree built and its pixels rendered. The render's threads are
    // made first: while the loader maps the library, making a thread would wait for it.
    reserve_workers(worker_count(args.threads));
    prepare_image_output(output);

    auto load_start = std::chrono::steady_clock::now();
    std::vector<std::string> warnings;
    Scene scene = load_scene(args.scene, &warnings, true, args.threads);
    double load_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - load_start).count();
    for (const std::string& w : warnings) fmt::print(stderr, "{}\n", w);

    // Flags override the scene's settings.
    ImageSettings& image = scene.image;
    if (args.width) image.width = args.width;
    if (args.height) image.height = args.height;
    if (args.spp) image.samples = args.spp;
    if (args.max_depth) image.max_depth = args.max_depth;

    RenderOptions options;
    options.threads = args.threads;
    options.region = parse_region(args.region, image.width, image.height);
    // Refused before any work: a frame this process cannot hold would fail only at the end.
    int out_w = options.region.pixels() > 0 ? options.region.width() : image.width;
    int out_h = options.region.pixels() > 0 ? options.region.height() : image.height;
    check_fits_in_memory(image_bytes(out_w, out_h), fmt::format("a {}x{} image", out_w, out_h),
                         "lower --width and --height, or render it in pieces with --region");

    ProgressBar bar("rendering", !args.quiet && ProgressBar::stderr_is_terminal());
    options.on_progress = [&](double f) { bar.update(f); };
    InterruptGuard guard;
    options.cancel = &interrupted();
    RenderResult result = args.aov.empty() ? render(scene, options)
                                           : render_aov(scene, options, *aov_from_name(args.aov));
    bar.finish();
    if (result.cancelled) {
        // Tiles not rendered are black; without --save-partial nothing is written, so an
        // earlier image of the same name stays as it was.
        if (!args.save_partial) {
            fmt::print(stderr,
                       "strahl: interrupted: nothing written (--save-partial keeps "
                       "the finished tiles)\n");
            return kInterruptedExit;
        }
        save_image(output, result.image);
        fmt::print(stderr, "strahl: interrupted: wrote the finished tiles to {}\n", output);
        return kInterruptedExit;
    }

    auto write_start = std::chrono::steady_clock::now();
    save_image(output, result.image);
    double write_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - write_start).count();

    if (args.quiet) return 0;
    const RayCounts& c = result.counts;
    double rays_per_second =
        result.seconds > 0 ? static_cast<double>(c.total()) / result.seconds : 0;
    fmt::print(
        "{}x{}{}, {} spp, {:.3f} s on {} threads; rays: {} camera, {} shadow, {} reflection, "
        "{} refraction; {:.2f} Mrays/s\n",
        result.image.width, result.image.height,
        options.region.pixels() > 0 ? fmt::format(" (region of {}x{})", image.width, image.height)
                                    : "",
        args.aov.empty() ? image.samples : 1, result.seconds, result.threads, short_count(c.camera),
        short_count(c.shadow), short_count(c.reflection), short_count(c.refraction),
        rays_per_second / 1e6);
    if (args.stats) {
        fmt::print(
            "rays\n  camera      {:>14}\n  camera hits {:>14}\n  shadow      {:>14}\n"
            "  reflection  {:>14}\n  refraction  {:>14}\n  total       {:>14}\n",
            c.camera, c.camera_hits, c.shadow, c.reflection, c.refraction, c.total());
        fmt::print(
            "time\n  load        {:>10.3f} s\n  build       {:>10.3f} s\n"
            "  render      {:>10.3f} s\n  write       {:>10.3f} s\n",
            load_seconds, result.build_seconds, result.seconds, write_seconds);
        fmt::print("scene\n  primitives  {:>14}\n  lights      {:>14}\n  materials   {:>14}\n",
                   scene.primitives.size(), scene.lights.size(), scene.materials.size() - 1);
    }
    fmt::print("wrote {}\n", output);
    return 0;
}

}  // namespace

std::function<int()> add_render_command(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand("render", "Render a scene to an image file");
    cmd->add_option("scene", args->scene, kSceneFileHelp)->required();
    cmd->add_option("-o,--output", args->output,
                    "Output image; the extension picks the format (" + supported_output_formats() +
                        "). Default: the scene's name with .png, in the current folder")
        ->check(file_name());
    cmd->add_option("--width", args->width, "Image width in pixels (overrides the scene)")
        ->transform(in_range(1, limits::kMaxImageSide));
    cmd->add_option("--height", args->height, "Image height in pixels (overrides the scene)")
        ->transform(in_range(1, limits::kMaxImageSide));
    cmd->add_option("--spp", args->spp,
                    "Samples per pixel: a square (1, 4, 9, 16, ...) is a stratified k x k grid; "
                    "any other count a golden-ratio (Fibonacci) lattice")
        ->transform(in_range(1, limits::kMaxSamples));
    cmd->add_option("--max-depth", args->max_depth,
                    "Maximum ray depth, the camera ray counting as 1 (default 5)")
        ->transform(in_range(1, limits::kMaxDepth));
    cmd->add_option("--threads", args->threads, "Worker threads (default: all cores)")
        ->transform(in_range(1, limits::kMaxThreads));
    cmd->add_option("--region", args->region,
                    "Render only pixels X0 <= x < X1, Y0 <= y < Y1 (same pixels as the full image)")
        ->expected(4)
        ->type_name("X0 Y0 X1 Y1")
        ->transform(decimal<int>());
    cmd->add_option("--aov", args->aov,
                    "Write a debug image instead of the shaded one: normal, depth, hits (surfaces "
                    "crossed) or object (a colour per primitive); one ray per pixel")
        ->check(CLI::IsMember({"normal", "depth", "hits", "object"}));
    cmd->add_flag("--save-partial", args->save_partial,
                  "On Ctrl-C, write the tiles finished so far (the rest black) instead of "
                  "nothing");
    cmd->add_flag("-q,--quiet", args->quiet, "Print nothing but errors");
    cmd->add_flag("--stats", args->stats, "Print ray counts and timings in full");
    return [args] { return run_render(*args); };
}

}  // namespace strahl

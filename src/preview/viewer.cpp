// The window loop. The main thread polls events, turns drags and keys into camera changes and
// commands, shows each finished step and keeps the title current; the render runs on the
// ProgressiveRenderer's worker, so the window never waits for a pass.
#include "preview/viewer.h"

#include <fmt/core.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "core/diag.h"
#include "core/memory_budget.h"
#include "explain/explanation.h"
#include "intersect/scene_bvh.h"
#include "io/image_formats.h"
#include "io/save_image.h"
#include "preview/camera_controls.h"
#include "preview/camera_statement.h"
#include "preview/progressive.h"
#include "preview/window_module.h"
#include "scene/load.h"

namespace strahl {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// The longest the loop sleeps without events: how often the title's progress moves.
constexpr double kPollSeconds = 0.1;
/// How often the scene file's modification time is checked.
constexpr auto kWatchInterval = std::chrono::milliseconds(500);
/// How long a message (saved, reloaded, the key help) stays in the title.
constexpr auto kMessageTime = std::chrono::seconds(4);

const char* kKeyHelp =
    "  left click   explain the pixel's ray on stdout, as strahl ray SCENE --pixel X Y\n"
    "  left drag    orbit around look_at\n"
    "  right drag   pan (middle drag too)\n"
    "  wheel        zoom towards look_at\n"
    "  C            print the view as a camera statement to paste into the scene\n"
    "  S            save the image shown (--save-as)\n"
    "  R            reload the scene (it also reloads when its file changes)\n"
    "  V            volume thickness map on/off\n"
    "  H            this help\n"
    "  Q, Esc       quit\n";

/// A finished render, kept so that leaving the thickness map shows it again without a render.
struct Finished {
    Frame frame;
    Camera camera;
    std::shared_ptr<const Scene> scene;
};

struct Viewer {
    Viewer(const ViewerOptions& o, const PreviewWindowApi& a, void* w, ProgressiveRenderer& r)
        : options(o), api(a), window(w), renderer(&r) {}

    const ViewerOptions& options;
    const PreviewWindowApi& api;
    void* window;
    ProgressiveRenderer* renderer;

    std::shared_ptr<const Scene> scene;
    Camera file_camera;  ///< the file's camera: a reload that changes it takes the new one
    Camera camera;       ///< the view shown
    bool thickness = false;

    std::optional<Frame> shown;
    std::optional<Finished> finished;
    std::string rate;   ///< rays per second of the last finished render step
    std::string error;  ///< the last reload's diagnostic, until one succeeds
    std::string message;
    Clock::time_point message_until;
    std::string title;

    /// The BVH of `bvh_scene`, built at the first click on a scene.
    std::shared_ptr<const Scene> bvh_scene;
    std::unique_ptr<Bvh> bvh;

    fs::file_time_type mtime;
    Clock::time_point next_watch;
    bool image_output_prepared = false;
    bool done = false;  ///< scripted: the last step asked for has been shown
};

Scene load(const ViewerOptions& o) {
    std::vector<std::string> warnings;
    Scene scene = load_scene(o.scene, &warnings);
    for (const std::string& w : warnings) fmt::print(stderr, "{}\n", w);
    // Flags override the scene's settings, as for `strahl render`.
    ImageSettings& image = scene.image;
    if (o.width) image.width = o.width;
    if (o.height) image.height = o.height;
    if (o.samples) image.samples = o.samples;
    if (o.max_depth) image.max_depth = o.max_depth;
    check_fits_in_memory(image_bytes(image.width, image.height),
                         fmt::format("a {}x{} image", image.width, image.height),
                         "lower --width and --height");
    return scene;
}

bool same_camera(const Camera& a, const Camera& b) {
    return a.projection == b.projection && a.eye == b.eye && a.look_at == b.look_at &&
           a.up == b.up && a.fov == b.fov && a.view_width == b.view_width;
}

fs::file_time_type modification_time(const std::string& path) {
    std::error_code ec;
    fs::file_time_type t = fs::last_write_time(path, ec);
    return ec ? fs::file_time_type{} : t;
}

void say(Viewer& v, std::string message) {
    v.message = std::move(message);
    v.message_until = Clock::now() + kMessageTime;
}

void show(Viewer& v, Frame frame) {
    const Image& image = frame.image;
    std::vector<unsigned char> bytes(image.rgb.size());
    encode_srgb8(image.rgb, bytes.data());
    v.api.show(v.window, bytes.data(), image.width, image.height);
    v.shown = std::move(frame);
}

/// Starts the job the viewer's state asks for, or shows the render kept from before.
void restart(Viewer& v) {
    if (!v.thickness && v.finished && v.finished->scene == v.scene &&
        same_camera(v.finished->camera, v.camera)) {
        v.renderer->stop();
        show(v, v.finished->frame);
        return;
    }
    v.renderer->start({v.scene, v.camera, v.thickness});
}

void reload(Viewer& v) {
    v.mtime = modification_time(v.options.scene);
    try {
        Scene scene = load(v.options);
        // The user's view survives edits elsewhere in the file; an edited camera wins.
        if (!same_camera(scene.camera, v.file_camera)) {
            v.file_camera = scene.camera;
            v.camera = scene.camera;
        }
        v.scene = std::make_shared<const Scene>(std::move(scene));
        v.error.clear();
        say(v, "reloaded");
        restart(v);
    } catch (const InputError& e) {
        // Keep the last good scene and image; the diagnostic stays in the title until fixed.
        v.error = e.diagnostic();
        fmt::print(stderr, "{}\n", v.error);
    } catch (const RuntimeFailure& e) {
        v.error = std::string("error: ") + e.what();
        fmt::print(stderr, "strahl: {}\n", v.error);
    }
}

/// Where key S writes: --save-as, or by default the scene's name with -view.png in the current
/// folder. The default is not checked before the window opens: a folder that takes no new
/// file should not stop a look at a scene, and a failed save is reported in the window.
std::string save_path(const ViewerOptions& options) {
    if (!options.save_as.empty()) return options.save_as;
    return fs::path(options.scene).stem().string() + "-view.png";
}

void save(Viewer& v, const std::string& path) {
    if (!v.shown) throw RuntimeFailure("there is no image yet to write to '" + path + "'");
    save_image(path, v.shown->image);
    const Frame& f = *v.shown;
    fmt::print("wrote {} ({}x{}{})\n", path, f.image.width, f.image.height,
               f.thickness ? ", thickness map" : fmt::format(", {} spp", f.samples));
    std::fflush(stdout);
}

void on_key(Viewer& v, int key) {
    switch (key) {
        case 'C':
            fmt::print("{}\n", camera_statement(v.camera));
            std::fflush(stdout);
            say(v, "camera statement printed to stdout");
            break;
        case 'S':
            try {
                save(v, save_path(v.options));
                say(v, "wrote " + save_path(v.options));
            } catch (const std::runtime_error& e) {
                fmt::print(stderr, "strahl: error: {}\n", e.what());
                say(v, std::string("cannot save: ") + e.what());
            }
            break;
        case 'R': reload(v); break;
        case 'V':
            v.thickness = !v.thickness;
            restart(v);
            break;
        case 'H':
            fmt::print("strahl view: keys and mouse\n{}", kKeyHelp);
            std::fflush(stdout);
            say(v,
                "click: explain the pixel; drag L orbit, R pan, wheel zoom; C camera, S save, "
                "R reload, V thickness, Q quit");
            break;
        default: break;
    }
}

/// A click on the image: the explanation of the clicked pixel's ray (its centre, as `strahl
/// ray --pixel` gives it) through the view's camera, on stdout.
void on_click(Viewer& v, double fx, double fy) {
    const ImageSettings& image = v.scene->image;
    if (!(fx >= 0.0 && fx < 1.0 && fy >= 0.0 && fy < 1.0)) {
        say(v, "the click is beside the image");
        return;
    }
    int x = std::min(image.width - 1, static_cast<int>(fx * image.width));
    int y = std::min(image.height - 1, static_cast<int>(fy * image.height));
    if (v.bvh_scene != v.scene) {
        v.bvh = std::make_unique<Bvh>(build_bvh(v.scene->primitives));
        v.bvh_scene = v.scene;
    }
    PixelRay pixel = pixel_ray(v.camera, image, x, y, -1);
    Explanation e = explain_pixel(*v.scene, *v.bvh, v.camera, pixel, InsideRule::winding);
    e.command = fmt::format("{} --pixel {} {}", v.options.scene, x, y);
    if (!same_camera(v.camera, v.file_camera))
        fmt::print("(through the view's camera, not the scene file's: {})\n",
                   camera_statement(v.camera));
    fmt::print("{}", explanation_text(*v.scene, e));
    std::fflush(stdout);
    say(v, fmt::format("pixel ({}, {}) explained on stdout", x, y));
}

/// Applies the drags and wheel steps; true if the camera moved.
bool on_motion(Viewer& v, const PreviewInput& in) {
    double h = in.window_height;
    bool moved = false;
    if (in.orbit_dx != 0.0 || in.orbit_dy != 0.0) {
        orbit(v.camera, in.orbit_dx / h, in.orbit_dy / h);
        moved = true;
    }
    if (in.pan_dx != 0.0 || in.pan_dy != 0.0) {
        const ImageSettings& image = v.scene->image;
        pan(v.camera, in.pan_dx / h, in.pan_dy / h,
            static_cast<double>(image.width) / static_cast<double>(image.height));
        moved = true;
    }
    if (in.scroll != 0.0) {
        zoom(v.camera, in.scroll);
        moved = true;
    }
    return moved;
}

void on_frame(Viewer& v, Frame frame) {
    const bool scripted = v.options.frames > 0 || !v.options.screenshot.empty();
    if (!frame.error.empty()) {
        if (scripted) throw RuntimeFailure(frame.error);
        fmt::print(stderr, "strahl: error: {}\n", frame.error);
        say(v, frame.error);
        return;
    }
    if (!frame.thickness) {
        double rays = static_cast<double>(frame.counts.total());
        if (frame.seconds > 0.0) v.rate = fmt::format("{:.2f} Mrays/s", rays / frame.seconds / 1e6);
        if (frame.last()) v.finished = Finished{frame, v.camera, v.scene};
        if (scripted && (frame.last() || (v.options.frames > 0 && frame.step >= v.options.frames)))
            v.done = true;
    }
    show(v, std::move(frame));
    // The input is good and the window is up: where an image it may write needs the image
    // library, load it while the render runs.
    if (!v.image_output_prepared) {
        prepare_image_output(save_path(v.options));
        if (!v.options.screenshot.empty()) prepare_image_output(v.options.screenshot);
        v.image_output_prepared = true;
    }
}

/// "strahl view: a.scene  |  640x480, 1 spp  |  refining 3/3: 42%  |  2.31 Mrays/s  |  H: help":
/// what is shown, what is being computed, the speed of the last render step, and a message.
std::string make_title(const Viewer& v) {
    std::string title = "strahl view: " + fs::path(v.options.scene).filename().string();
    if (v.shown) {
        const Frame& f = *v.shown;
        if (f.thickness)
            title += fmt::format("  |  thickness map, 0 to {:.3g}", f.max_thickness);
        else
            title += fmt::format("  |  {}x{}, {} spp{}", f.width, f.height, f.samples,
                                 f.last() ? fmt::format(" in {:.2f} s", f.seconds) : "");
    }
    WorkerStatus s = v.renderer->status();
    if (s.busy && s.step == 0)
        title += "  |  starting";
    else if (s.busy && v.thickness)
        title += fmt::format("  |  casting the map {}/{}", s.step, s.steps);
    else if (s.busy)
        title += fmt::format("  |  refining {}/{}: {:.0f}%", s.step, s.steps, 100.0 * s.fraction);
    if (!v.rate.empty() && !v.thickness) title += "  |  " + v.rate;
    if (!v.error.empty())
        title += "  |  " + v.error + " (showing the last good image)";
    else if (!v.message.empty() && Clock::now() < v.message_until)
        title += "  |  " + v.message;
    else
        title += "  |  H: help";
    return title;
}

}  // namespace

const char* viewer_key_help() {
    return kKeyHelp;
}

int run_viewer(const ViewerOptions& options) {
    if (!options.save_as.empty()) check_output_path(options.save_as);
    if (!options.screenshot.empty()) check_output_path(options.screenshot);
    // A change while the scene loads is caught by the next check.
    fs::file_time_type mtime = modification_time(options.scene);
    auto scene = std::make_shared<const Scene>(load(options));

    const PreviewWindowApi& api = load_preview_module();
    char error[1024] = {};
    std::string title = "strahl view: " + fs::path(options.scene).filename().string();
    void* window =
        api.open(title.c_str(), scene->image.width, scene->image.height, error, sizeof error);
    if (!window)
        throw RuntimeFailure(fmt::format(
            "{}\n  strahl view needs a display; without one, 'strahl render {}' writes the "
            "image to a file",
            error, options.scene));
    // Declared before the renderer, so the window closes only after the worker has stopped.
    struct Closer {
        const PreviewWindowApi& api;
        void* window;
        ~Closer() { api.close(window); }
    } closer{api, window};

    ProgressiveRenderer renderer(preview_threads(options.threads), [&api] { api.wake(); });
    Viewer v(options, api, window, renderer);
    v.scene = scene;
    v.file_camera = v.camera = scene->camera;
    v.mtime = mtime;
    v.next_watch = Clock::now() + kWatchInterval;
    restart(v);

    for (;;) {
        PreviewInput in;
        api.poll(window, kPollSeconds, &in);
        if (in.close_requested) break;
        bool quit = false;
        for (int i = 0; i < in.key_count && !quit; ++i) {
            int key = in.keys[i];
            quit = key == 'Q' || key == kPreviewKeyEscape;
            if (!quit) on_key(v, key);
        }
        if (quit) break;
        for (int i = 0; i < in.click_count; ++i) on_click(v, in.click_x[i], in.click_y[i]);
        if (on_motion(v, in)) restart(v);
        for (std::optional<Frame> f; !v.done && (f = renderer.take_frame());)
            on_frame(v, std::move(*f));
        if (v.done) break;
        if (Clock::now() >= v.next_watch) {
            v.next_watch = Clock::now() + kWatchInterval;
            if (modification_time(options.scene) != v.mtime) reload(v);
        }
        std::string t = make_title(v);
        if (t != v.title) {
            api.set_title(window, t.c_str());
            v.title = std::move(t);
        }
    }
    if (!options.screenshot.empty()) save(v, options.screenshot);
    return 0;
}

}  // namespace strahl

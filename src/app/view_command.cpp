// `strahl view SCENE`: the render live in a window, refined step by step, with mouse camera
// controls (src/preview/viewer.h); the window code is a module only this command loads.
#include <memory>

#include "app/commands.h"
#include "app/flag_checks.h"
#include "core/limits.h"
#include "io/image_formats.h"
#include "preview/viewer.h"

namespace strahl {

std::function<int()> add_view_command(CLI::App& app) {
    auto o = std::make_shared<ViewerOptions>();
    CLI::App* cmd = app.add_subcommand(
        "view", "Show a scene's render live in a window, with mouse camera controls");
    cmd->add_option("scene", o->scene, kSceneFileHelp)->required();
    cmd->add_option("--width", o->width, "Image width in pixels (overrides the scene)")
        ->transform(in_range(1, limits::kMaxImageSide));
    cmd->add_option("--height", o->height, "Image height in pixels (overrides the scene)")
        ->transform(in_range(1, limits::kMaxImageSide));
    cmd->add_option("--spp", o->samples,
                    "Samples per pixel of the last refinement step (overrides the scene)")
        ->transform(in_range(1, limits::kMaxSamples));
    cmd->add_option("--max-depth", o->max_depth,
                    "Maximum ray depth, the camera ray counting as 1 (default 5)")
        ->transform(in_range(1, limits::kMaxDepth));
    cmd->add_option("--threads", o->threads,
                    "Render threads (default: all cores but one, which runs the window)")
        ->transform(in_range(1, limits::kMaxThreads));
    cmd->add_option("--save-as", o->save_as,
                    "Where key S writes the image shown; the extension picks the format (" +
                        supported_output_formats() +
                        "). Default: the scene's name with -view.png, in the current folder")
        ->check(file_name());
    cmd->add_option("--frames", o->frames,
                    "Quit after N refinement steps (1/8 size, full size at 1 spp, the scene's "
                    "spp), or when the last is done")
        ->transform(in_range(1, 1000000));
    cmd->add_option("--screenshot", o->screenshot,
                    "Write the last image shown to this file and quit once the render is done "
                    "(or after --frames steps)")
        ->check(file_name());
    cmd->footer(std::string("Mouse and keys in the window:\n") + viewer_key_help() +
                "The title shows the step, its progress, samples per pixel and rays per second. "
                "Without a display the command fails with exit code 1: use 'strahl render'.");
    return [o] { return run_viewer(*o); };
}

}  // namespace strahl

// `strahl view`'s window loop: the render shown live and refined step by step, mouse camera
// controls, keys (save, reload, camera statement, thickness map, help, quit), the scene
// reloaded when its file changes, and a scripted mode for tests (--frames, --screenshot).
#pragma once

#include <string>

namespace strahl {

struct ViewerOptions {
    std::string scene;
    int width = 0, height = 0, samples = 0, max_depth = 0;  ///< > 0 overrides the scene's
    int threads = 0;                                        ///< render threads; 0: cores - 1
    std::string save_as;     ///< where key S writes; empty: the scene's name with -view.png
    std::string screenshot;  ///< scripted: write the last image here, then exit
    int frames = 0;          ///< scripted: stop after this many refinement steps (0: no limit)
};

/// The keys and mouse controls, one per line, for --help, key H and the README.
const char* viewer_key_help();

/// Loads the scene (InputError before any window opens), opens the window (RuntimeFailure
/// without a display) and runs until the user quits or the script is done. Returns 0.
int run_viewer(const ViewerOptions& options);

}  // namespace strahl

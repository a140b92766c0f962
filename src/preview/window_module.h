// The executable's way to the preview window: libstrahl-preview.so, beside the executable, is
// loaded with dlopen by `strahl view` alone, so GLFW and OpenGL stay off every other command's
// start-up (and a machine without them can still render).
#pragma once

#include "preview/window_api.h"

namespace strahl {

/// Loads the module (once) and returns its functions. Throws RuntimeFailure if it is missing,
/// cannot be loaded or is of another version.
const PreviewWindowApi& load_preview_module();

}  // namespace strahl

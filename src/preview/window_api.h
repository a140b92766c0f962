// The boundary between `strahl view` and the preview module (libstrahl-preview.so): plain C
// types only, so the module needs nothing of strahl, and no exception or GLFW type crosses it.
#pragma once

#include <cstddef>

namespace strahl {

/// Bumped whenever PreviewWindowApi or PreviewInput change, so a stale module is refused.
inline constexpr int kPreviewApiVersion = 2;

/// Keys are reported as upper-case ASCII letters, and these.
inline constexpr int kPreviewKeyEscape = 27;
inline constexpr int kPreviewMaxKeys = 16;
inline constexpr int kPreviewMaxClicks = 4;

/// What the user did since the previous poll. Drags are in screen coordinates, y down.
struct PreviewInput {
    int close_requested = 0;
    int window_width = 1;  ///< screen coordinates, for turning drags into fractions
    int window_height = 1;
    double orbit_dx = 0.0, orbit_dy = 0.0;  ///< dragged with the left button
    double pan_dx = 0.0, pan_dy = 0.0;      ///< dragged with the right (or middle) button
    double scroll = 0.0;                    ///< wheel steps, positive away from the user
    int key_count = 0;
    int keys[kPreviewMaxKeys] = {};  ///< presses in order; more in one poll are dropped
    /// Left clicks (the button released where it went down, give or take a few screen
    /// pixels, which then do not orbit): where on the image shown, as fractions of its width
    /// and height from its top-left corner; outside [0, 1) the click missed the image.
    int click_count = 0;
    double click_x[kPreviewMaxClicks] = {}, click_y[kPreviewMaxClicks] = {};
};

/// The module's functions. All but wake() must be called from the thread that called open()
/// (GLFW wants the process's main thread).
struct PreviewWindowApi {
    int version;
    /// A window for an image of this size (shrunk to fit the screen, enlarged if tiny), or
    /// nullptr with the reason in `error` (no display, no OpenGL 2.1).
    void* (*open)(const char* title, int image_width, int image_height, char* error,
                  std::size_t error_size);
    /// Waits up to `timeout_seconds` for events (wake() ends the wait early), redraws if the
    /// window needs it, and reports what happened since the previous poll.
    void (*poll)(void* window, double timeout_seconds, PreviewInput* input);
    /// Shows 8-bit sRGB pixels, rows top to bottom, scaled to fit the window.
    void (*show)(void* window, const unsigned char* rgb, int width, int height);
    void (*set_title)(void* window, const char* title);
    /// Ends a poll's wait from any thread (a render pass has finished).
    void (*wake)();
    /// Closes the window (GLFW itself stays loaded until the process exits).
    void (*close)(void* window);
};

}  // namespace strahl

// The module exports one symbol, `extern "C" const strahl::PreviewWindowApi*
// strahl_preview_api()`, looked up by name.

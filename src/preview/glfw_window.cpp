// The preview window: GLFW, and legacy OpenGL 2.1 drawing the image as a texture on one quad
// (what Mesa's software rasteriser under Xvfb runs as well as any GPU). The only code that
// includes GLFW or OpenGL; built as libstrahl-preview.so, which only `strahl view` loads.
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

#include "preview/window_api.h"

namespace {

using strahl::PreviewInput;

/// GLFW reports errors through a callback; the latest one explains a failed call.
std::string g_last_error;

void on_error(int /*code*/, const char* description) {
    g_last_error = description ? description : "unknown GLFW error";
}

/// How far (screen pixels, |dx| + |dy| added up) the cursor may move with the left button
/// down and still make a click: a hand that clicks trembles.
constexpr double kClickSlop = 3.0;

struct Window {
    GLFWwindow* glfw = nullptr;
    GLuint texture = 0;
    int image_width = 0, image_height = 0;    ///< 0: nothing shown yet
    int opened_width = 1, opened_height = 1;  ///< the image size open() was given
    bool dirty = true;
    double cursor_x = 0.0, cursor_y = 0.0;
    // The left button, while it may still be a click: where it went down, how far the cursor
    // has moved since, and that motion, held back from orbiting until it is a drag.
    bool left_down = false;
    double press_x = 0.0, press_y = 0.0;
    double travel = 0.0;
    double held_dx = 0.0, held_dy = 0.0;
    PreviewInput pending;
};

Window& window_of(GLFWwindow* glfw) {
    return *static_cast<Window*>(glfwGetWindowUserPointer(glfw));
}

void draw(Window& w) {
    int fb_width = 0, fb_height = 0;
    glfwGetFramebufferSize(w.glfw, &fb_width, &fb_height);
    glViewport(0, 0, fb_width, fb_height);
    glClearColor(0.12f, 0.12f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (w.image_width > 0 && fb_width > 0 && fb_height > 0) {
        // The image keeps its aspect ratio, centred; the rest stays grey.
        double scale = std::min(static_cast<double>(fb_width) / w.image_width,
                                static_cast<double>(fb_height) / w.image_height);
        auto sx = static_cast<float>(scale * w.image_width / fb_width);
        auto sy = static_cast<float>(scale * w.image_height / fb_height);
        glEnable(GL_TEXTURE_2D);
        glBindTexture(GL_TEXTURE_2D, w.texture);
        glBegin(GL_QUADS);
        // Texture rows run top to bottom, clip space y runs up.
        glTexCoord2f(0.0f, 0.0f);
        glVertex2f(-sx, sy);
        glTexCoord2f(1.0f, 0.0f);
        glVertex2f(sx, sy);
        glTexCoord2f(1.0f, 1.0f);
        glVertex2f(sx, -sy);
        glTexCoord2f(0.0f, 1.0f);
        glVertex2f(-sx, -sy);
        glEnd();
        glDisable(GL_TEXTURE_2D);
    }
    glfwSwapBuffers(w.glfw);
    w.dirty = false;
}

void on_cursor(GLFWwindow* glfw, double x, double y) {
    Window& w = window_of(glfw);
    double dx = x - w.cursor_x, dy = y - w.cursor_y;
    w.cursor_x = x;
    w.cursor_y = y;
    if (glfwGetMouseButton(glfw, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) {
        if (w.left_down && w.travel <= kClickSlop) {
            w.travel += std::abs(dx) + std::abs(dy);
            w.held_dx += dx;
            w.held_dy += dy;
            if (w.travel <= kClickSlop) return;
            // A drag after all: it orbits from where the button went down.
            dx = w.held_dx;
            dy = w.held_dy;
        }
        w.pending.orbit_dx += dx;
        w.pending.orbit_dy += dy;
    } else if (glfwGetMouseButton(glfw, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
               glfwGetMouseButton(glfw, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS) {
        w.pending.pan_dx += dx;
        w.pending.pan_dy += dy;
    }
}

/// A click at window position (x, y) as fractions of the image drawn there (draw() centres it,
/// keeping its aspect ratio).
void add_click(Window& w, double x, double y) {
    PreviewInput& in = w.pending;
    if (in.click_count >= strahl::kPreviewMaxClicks) return;
    int ww = 1, wh = 1;
    glfwGetWindowSize(w.glfw, &ww, &wh);
    double iw = w.image_width > 0 ? w.image_width : w.opened_width;
    double ih = w.image_width > 0 ? w.image_height : w.opened_height;
    double scale = std::min(std::max(ww, 1) / iw, std::max(wh, 1) / ih);
    in.click_x[in.click_count] = (x - 0.5 * (ww - scale * iw)) / (scale * iw);
    in.click_y[in.click_count] = (y - 0.5 * (wh - scale * ih)) / (scale * ih);
    ++in.click_count;
}

void on_button(GLFWwindow* glfw, int button, int action, int /*mods*/) {
    Window& w = window_of(glfw);
    // A drag starts where the button went down, not where the cursor was last reported.
    if (action == GLFW_PRESS) glfwGetCursorPos(glfw, &w.cursor_x, &w.cursor_y);
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    if (action == GLFW_PRESS) {
        w.left_down = true;
        w.press_x = w.cursor_x;
        w.press_y = w.cursor_y;
        w.travel = w.held_dx = w.held_dy = 0.0;
    } else if (action == GLFW_RELEASE && w.left_down) {
        w.left_down = false;
        if (w.travel <= kClickSlop) add_click(w, w.press_x, w.press_y);
    }
}

void on_scroll(GLFWwindow* glfw, double /*dx*/, double dy) {
    window_of(glfw).pending.scroll += dy;
}

void on_key(GLFWwindow* glfw, int key, int scancode, int action, int /*mods*/) {
    if (action != GLFW_PRESS) return;  // a held key does not repeat its command
    int code = 0;
    // GLFW's key codes name positions on a US keyboard; the layout's own letter is what the
    // user pressed (Q on a French keyboard sits where US has A).
    const char* name = glfwGetKeyName(key, scancode);
    if (name && std::isalpha(static_cast<unsigned char>(name[0])) && name[1] == '\0')
        code = std::toupper(static_cast<unsigned char>(name[0]));
    else if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z)
        code = 'A' + (key - GLFW_KEY_A);
    if (key == GLFW_KEY_ESCAPE) code = strahl::kPreviewKeyEscape;
    PreviewInput& in = window_of(glfw).pending;
    if (code != 0 && in.key_count < strahl::kPreviewMaxKeys) in.keys[in.key_count++] = code;
}

void on_refresh(GLFWwindow* glfw) {
    window_of(glfw).dirty = true;
}

void on_framebuffer_size(GLFWwindow* glfw, int /*width*/, int /*height*/) {
    window_of(glfw).dirty = true;
}

/// The window's size for an image: the image's own, enlarged by a whole factor when tiny and
/// shrunk to 90 % of the screen when too big, keeping its aspect ratio.
void window_size(int image_width, int image_height, int& width, int& height) {
    constexpr int kMinLongerSide = 400;
    double scale = 1.0;
    int longer = std::max(image_width, image_height);
    if (longer < kMinLongerSide) scale = std::ceil(static_cast<double>(kMinLongerSide) / longer);
    if (GLFWmonitor* monitor = glfwGetPrimaryMonitor())
        if (const GLFWvidmode* mode = glfwGetVideoMode(monitor))
            scale =
                std::min(scale, 0.9 * std::min(static_cast<double>(mode->width) / image_width,
                                               static_cast<double>(mode->height) / image_height));
    width = std::max(1, static_cast<int>(std::lround(scale * image_width)));
    height = std::max(1, static_cast<int>(std::lround(scale * image_height)));
}

void* open_window(const char* title, int image_width, int image_height, char* error,
                  std::size_t error_size) {
    auto fail = [&](const char* what) -> void* {
        std::snprintf(error, error_size, "%s: %s", what, g_last_error.c_str());
        return nullptr;
    };
    glfwSetErrorCallback(on_error);
    if (!glfwInit()) return fail("cannot open a window");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    int width = 0, height = 0;
    window_size(image_width, image_height, width, height);
    GLFWwindow* glfw = glfwCreateWindow(width, height, title, nullptr, nullptr);
    if (!glfw) {
        fail("cannot create an OpenGL 2.1 window");
        glfwTerminate();
        return nullptr;
    }
    auto* w = new Window;
    w->glfw = glfw;
    w->opened_width = std::max(1, image_width);
    w->opened_height = std::max(1, image_height);
    glfwSetWindowUserPointer(glfw, w);
    glfwMakeContextCurrent(glfw);
    // Frames are drawn only when something changed, so waiting for vertical sync buys nothing.
    glfwSwapInterval(0);
    glfwSetCursorPosCallback(glfw, on_cursor);
    glfwSetMouseButtonCallback(glfw, on_button);
    glfwSetScrollCallback(glfw, on_scroll);
    glfwSetKeyCallback(glfw, on_key);
    glfwSetWindowRefreshCallback(glfw, on_refresh);
    glfwSetFramebufferSizeCallback(glfw, on_framebuffer_size);
    glGenTextures(1, &w->texture);
    glBindTexture(GL_TEXTURE_2D, w->texture);
    // Nearest: the coarse first pass shows its big pixels instead of a blur.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    draw(*w);
    return w;
}

void poll_window(void* handle, double timeout_seconds, PreviewInput* input) {
    Window& w = *static_cast<Window*>(handle);
    glfwWaitEventsTimeout(timeout_seconds);
    if (w.dirty) draw(w);
    *input = w.pending;
    w.pending = PreviewInput{};
    glfwGetWindowSize(w.glfw, &input->window_width, &input->window_height);
    input->window_width = std::max(1, input->window_width);
    input->window_height = std::max(1, input->window_height);
    input->close_requested = glfwWindowShouldClose(w.glfw) ? 1 : 0;
}

void show_image(void* handle, const unsigned char* rgb, int width, int height) {
    Window& w = *static_cast<Window*>(handle);
    glBindTexture(GL_TEXTURE_2D, w.texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of 3·width bytes, unpadded
    if (width != w.image_width || height != w.image_height)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, width, height, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    else
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    w.image_width = width;
    w.image_height = height;
    draw(w);
}

void set_title(void* handle, const char* title) {
    glfwSetWindowTitle(static_cast<Window*>(handle)->glfw, title);
}

void wake() {
    glfwPostEmptyEvent();
}

void close_window(void* handle) {
    auto* w = static_cast<Window*>(handle);
    glDeleteTextures(1, &w->texture);
    glfwDestroyWindow(w->glfw);
    delete w;
    // No glfwTerminate(): it would unload libGL, and its driver's allocations would then look
    // leaked to LeakSanitizer (the sanitize preset); the process ends right after anyway.
}

const strahl::PreviewWindowApi kApi{strahl::kPreviewApiVersion,
                                    open_window,
                                    poll_window,
                                    show_image,
                                    set_title,
                                    wake,
                                    close_window};

}  // namespace

extern "C" __attribute__((visibility("default"))) const strahl::PreviewWindowApi*
strahl_preview_api() {
    return &kApi;
}

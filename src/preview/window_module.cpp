// Loading libstrahl-preview.so with dlopen.
#include "preview/window_module.h"

#include <dlfcn.h>

#include <string>

#include "core/diag.h"
#include "core/module_file.h"

namespace strahl {

namespace {

constexpr const char* kModuleName = "libstrahl-preview.so";

using ApiFn = const PreviewWindowApi* (*)();

}  // namespace

const PreviewWindowApi& load_preview_module() {
    static const PreviewWindowApi* api = nullptr;
    if (api) return *api;
    std::string path = module_file(kModuleName);
    // RTLD_NOW: every GLFW and OpenGL call is bound here, on the window's thread, so none
    // waits later for the dynamic loader while the image module loads in the background.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* why = dlerror();
        throw RuntimeFailure("cannot load the preview module '" + path +
                             "': " + (why ? why : "unknown error") +
                             " (strahl render writes the image to a file without it)");
    }
    auto entry = reinterpret_cast<ApiFn>(dlsym(handle, "strahl_preview_api"));
    if (!entry) throw RuntimeFailure("the preview module has no strahl_preview_api");
    const PreviewWindowApi* found = entry();
    if (!found || found->version != kPreviewApiVersion)
        throw RuntimeFailure("the preview module '" + path +
                             "' is of another strahl version: rebuild it");
    api = found;
    return *api;
}

}  // namespace strahl

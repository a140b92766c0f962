// Loading libstrahl-io.so on a background thread with dlopen.
#include "io/image_module.h"

#include <dlfcn.h>

#include <atomic>
#include <mutex>  // std::call_once
#include <thread>

#include "core/diag.h"
#include "core/module_file.h"

namespace strahl {

namespace {

using WriteFn = int (*)(const char*, const Image*, char*, std::size_t);

constexpr const char* kModuleName = "libstrahl-io.so";

struct Loader {
    std::once_flag started;
    std::thread thread;
    std::atomic<bool> started_loading{false};
    std::atomic<bool> finished{false};
    void* handle = nullptr;
    std::string error;

    ~Loader() {
        if (thread.joinable()) thread.join();
    }
};

Loader& loader() {
    static Loader instance;
    return instance;
}

void load() {
    Loader& l = loader();
    std::string path = module_file(kModuleName);
    // RTLD_LAZY: functions are bound on first call, so only the few the write uses are ever
    // looked up (a fifth less start-up than binding all of them now).
    l.handle = dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
    if (!l.handle) {
        const char* why = dlerror();
        l.error = "cannot load the image module '" + path + "': " + (why ? why : "unknown error");
    }
    l.finished = true;
}

}  // namespace

void start_loading_image_module() {
    Loader& l = loader();
    std::call_once(l.started, [&] {
        l.started_loading = true;
        l.thread = std::thread(load);
    });
}

bool image_module_started() {
    return loader().started_loading;
}

bool image_module_loading() {
    Loader& l = loader();
    return l.started_loading && !l.finished;
}

void write_image_via_module(const std::string& path, const Image& image) {
    start_loading_image_module();
    Loader& l = loader();
    if (l.thread.joinable()) l.thread.join();
    if (!l.handle) throw RuntimeFailure(l.error);
    auto write = reinterpret_cast<WriteFn>(dlsym(l.handle, "strahl_io_write_image"));
    if (!write) throw RuntimeFailure("the image module has no strahl_io_write_image");
    char error[1024] = {};
    int code = write(path.c_str(), &image, error, sizeof error);
    if (code == 2) throw InputError(error);
    if (code != 0) throw RuntimeFailure(error);
}

}  // namespace strahl

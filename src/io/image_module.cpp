// Loading libstrahl-io.so on a background thread with dlopen.
#include "io/image_module.h"

#include <dlfcn.h>
#include <malloc.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <fstream>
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

/// How much the load yields to the render. On a machine whose every core renders, the load
/// either takes time from the render (the render's own time grows) or waits for it (the whole
/// process grows): at nice 0 it takes half a core for as long as it lasts, idle-only it
/// follows the render, and the sum of the two times stays about the same. At nice +5 its
/// scheduling weight is 335 against a render thread's 1024, a quarter of the core it shares:
/// the setting that balances the render's own time against the whole process's on the SPD
/// benchmark (docs/performance.md).
/// Where a core is free (fewer render threads, the scene being read, the render's ragged end,
/// after it) the load runs at full speed whatever its weight.
constexpr int kLoadNice = 5;

/// Linux specific (a thread's own nice value); where it is refused, the load runs as any
/// thread does.
void yield_to_the_render() {
    setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), kLoadNice);
}

/// The libraries' static constructors fill ~30 MiB of the loading thread's malloc arena (most of
/// it OpenImageIO's ustring table and GDCM's DICOM dictionaries). In 4 KiB pages that is ~7,000
/// page faults, a fifth of the load on a virtual machine, where each costs ~9 us. So the arena is
/// grown by that much at once and the kernel asked for transparent huge pages there: the same
/// memory then comes in ~15 faults of 2 MiB. glibc and Linux specific; where either declines,
/// the arena grows page by page.
void grow_arena_in_huge_pages() {
    constexpr std::size_t kHugePage = std::size_t{2} << 20;
    // glibc accepts an mmap threshold of at most 32 MiB; the block must stay under it to be
    // carved from the arena rather than mapped on its own.
    constexpr int kThreshold = 32 << 20;
    constexpr std::size_t kGrowth = std::size_t{31} << 20;
    constexpr int kDefaultThreshold = 128 << 10;  // glibc's own starting value
    if (mallopt(M_MMAP_THRESHOLD, kThreshold) != 1) return;
    if (void* block = std::malloc(kGrowth)) {
        const auto start = reinterpret_cast<std::uintptr_t>(block);
        const std::uintptr_t first = (start + kHugePage - 1) & ~(kHugePage - 1);
        const std::uintptr_t last = (start + kGrowth) & ~(kHugePage - 1);
        // The advice stays with the arena's mapping after the block is freed and trimmed.
        if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
        std::free(block);
    }
    // Large blocks are mapped on their own again (glibc no longer adapts the threshold).
    mallopt(M_MMAP_THRESHOLD, kDefaultThreshold);
}

/// Opens the libraries the module needs one by one, in the order of the list the build wrote
/// beside it (io/list_dependencies.cmake), before the module. Each dlopen binds the symbols its
/// new libraries use by walking its scope, the libraries it loaded in order, until one defines
/// each. Opened together with the module, every one of ~260 libraries looks up its symbols
/// along all of them, and most of ~250,000 lookups (a C++ library's references to its own
/// vtables and functions) walk far: half the load's time. Opened leaves first, a library's
/// scope is itself and what it needs, and the same libraries load in a third less time. A
/// library that cannot open alone (one that uses a sibling it does not name) fails here and
/// loads with the module; a missing or stale list only costs that time back. What changes is which
/// copy a symbol defined twice binds to: the ones seen are copies of the same code (C++ template
/// and inline functions, BLAS's error handler), and objects that must be one per process (C++
/// static locals and template members) are "unique" symbols, which the loader keeps one of whatever
/// the scope.
void open_dependencies_leaves_first(const std::string& module) {
    std::ifstream list(module + ".deps");
    std::string library;
    while (std::getline(list, library))
        if (!library.empty()) dlopen(library.c_str(), RTLD_LAZY | RTLD_LOCAL);
    dlerror();  // the failures above are not the module's
}

void load() {
    Loader& l = loader();
    std::string path = module_file(kModuleName);
    yield_to_the_render();
    grow_arena_in_huge_pages();
    open_dependencies_leaves_first(path);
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

// The memory budget behind check_fits_in_memory: sysconf for physical memory, getrlimit for
// the limits a shell or a batch system may have set.
#include "core/memory_budget.h"

#include <fmt/core.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>

#include "core/diag.h"

namespace strahl {

namespace {

struct Budget {
    std::uint64_t bytes = 0;
    const char* source = "";
};

Budget budget() {
    Budget b;
    long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    b.bytes = pages > 0 && page > 0
                  ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page)
                  : UINT64_MAX;
    b.source = "physical memory";
    auto lower = [&](int resource, const char* source) {
        rlimit r{};
        if (getrlimit(resource, &r) == 0 && r.rlim_cur != RLIM_INFINITY &&
            static_cast<std::uint64_t>(r.rlim_cur) < b.bytes) {
            b.bytes = static_cast<std::uint64_t>(r.rlim_cur);
            b.source = source;
        }
    };
    lower(RLIMIT_AS, "the address-space limit, ulimit -v");
    lower(RLIMIT_DATA, "the data-size limit, ulimit -d");
    return b;
}

std::string gigabytes(std::uint64_t bytes) {
    return fmt::format("{:.1f} GB", static_cast<double>(bytes) / 1e9);
}

}  // namespace

std::uint64_t memory_budget() {
    return budget().bytes;
}

std::uint64_t image_bytes(std::int64_t width, std::int64_t height) {
    // 12 bytes of linear float RGB per pixel, and up to 12 more for the copy the file is
    // written from (3 for 8-bit formats; float formats convert to half or keep float).
    constexpr std::uint64_t kBytesPerPixel = 24;
    return static_cast<std::uint64_t>(std::max<std::int64_t>(width, 0)) *
           static_cast<std::uint64_t>(std::max<std::int64_t>(height, 0)) * kBytesPerPixel;
}

void check_fits_in_memory(std::uint64_t bytes, const std::string& what, const std::string& hint) {
    Budget b = budget();
    if (bytes <= b.bytes) return;
    throw InputError(
        fmt::format("{} needs about {} of memory, more than the {} this process may use ({}); {}",
                    what, gigabytes(bytes), gigabytes(b.bytes), b.source, hint));
}

}  // namespace strahl

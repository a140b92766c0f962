// Zeroed buffers: mmap for large ones, aligned to huge pages and advised to use them.
#include "core/zeroed_pages.h"

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>

namespace strahl {

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
/// Below this a buffer comes from calloc: a mapping of its own would cost more than it saves.
constexpr std::size_t kMapAtLeast = kHugePage;

std::size_t round_up(std::size_t n, std::size_t to) {
    return (n + to - 1) / to * to;
}

}  // namespace

void* allocate_zeroed(std::size_t bytes) {
    if (bytes < kMapAtLeast) {
        if (void* p = std::calloc(bytes == 0 ? 1 : bytes, 1)) return p;
        throw std::bad_alloc();
    }
    // Map a huge page more than asked and trim to a huge-page boundary: the kernel backs only
    // aligned 2 MiB ranges with huge pages.
    const std::size_t size = round_up(bytes, kHugePage);
    void* raw = mmap(nullptr, size + kHugePage, PROT_READ | PROT_WRITE,
                     MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    auto start = reinterpret_cast<std::uintptr_t>(raw);
    std::uintptr_t aligned = round_up(start, kHugePage);
    if (aligned > start) munmap(raw, aligned - start);
    if (std::uintptr_t tail = start + size + kHugePage - (aligned + size); tail > 0)
        munmap(reinterpret_cast<void*>(aligned + size), tail);
    // Advice only: without huge pages the buffer works the same, in small pages.
    madvise(reinterpret_cast<void*>(aligned), size, MADV_HUGEPAGE);
    return reinterpret_cast<void*>(aligned);
}

void free_zeroed(void* p, std::size_t bytes) noexcept {
    if (!p) return;
    if (bytes < kMapAtLeast)
        std::free(p);
    else
        munmap(p, round_up(bytes, kHugePage));
}

}  // namespace strahl

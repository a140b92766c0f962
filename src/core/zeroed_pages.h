// Large zeroed buffers straight from the kernel, in huge pages where it offers them: an image
// the render threads fill costs a handful of page faults instead of thousands.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace strahl {

/// `bytes` of zeros. Large requests are mapped from the kernel (zero without a pass over
/// them) and asked for transparent huge pages; small ones come from calloc. Throws
/// std::bad_alloc.
void* allocate_zeroed(std::size_t bytes);

/// Frees what allocate_zeroed returned for the same `bytes`.
void free_zeroed(void* p, std::size_t bytes) noexcept;

/// Arrays of anything in those pages: elements are constructed as std::allocator's are.
template <class T>
struct HugePageAllocator {
    using value_type = T;
    HugePageAllocator() = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) {
        if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_alloc();
        return static_cast<T*>(allocate_zeroed(n * sizeof(T)));
    }
    void deallocate(T* p, std::size_t n) noexcept { free_zeroed(p, n * sizeof(T)); }
    template <class U>
    bool operator==(const HugePageAllocator<U>&) const noexcept {
        return true;
    }
};

/// The same pages, with value-initialisation that leaves the zeros alone: a new
/// std::vector<float, ZeroedAllocator<float>>(n) is all 0.0f without touching its pages, so
/// the threads that fill it fault them in, not one thread before them.
template <class T>
struct ZeroedAllocator : HugePageAllocator<T> {
    ZeroedAllocator() = default;
    template <class U>
    ZeroedAllocator(const ZeroedAllocator<U>&) noexcept {}
    /// Value-initialisation: the zero bits are already there.
    template <class U>
    void construct(U*) noexcept {}
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(static_cast<Args&&>(args)...);
    }
};

/// An array of many elements built once (the primitives, a tree's nodes, a mesh's corners), in
/// huge pages where the kernel has them: each fresh 4 KiB page costs a fault, and on the
/// machines measured the faults of a large scene's set-up cost as much as its tree build.
template <class T>
using BigArray = std::vector<T, HugePageAllocator<T>>;

}  // namespace strahl

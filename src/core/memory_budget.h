// What "cannot fit in memory" means for strahl: a request's big buffers, estimated from its
// sizes before any work, against the memory this process may use. Refused as bad input (exit
// 2) at once, rather than failing an hour into a render or being killed by the kernel.
#pragma once

#include <cstdint>
#include <string>

namespace strahl {

/// The bytes this process may use: physical memory, lowered by an address-space or data-size
/// limit (ulimit -v, ulimit -d) when one is set.
std::uint64_t memory_budget();

/// The bytes an image of width × height pixels costs while it is rendered and written: linear
/// float RGB, plus the file's pixels in a copy of their own (8-bit or float).
std::uint64_t image_bytes(std::int64_t width, std::int64_t height);

/// Throws InputError naming the request (`what`, e.g. "a 16384x16384 image"), its estimated
/// size, the budget and where the budget comes from, and `hint` (what to do instead), if
/// `bytes` exceeds the budget.
void check_fits_in_memory(std::uint64_t bytes, const std::string& what, const std::string& hint);

}  // namespace strahl

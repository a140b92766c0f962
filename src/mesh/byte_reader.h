// Numbers of either byte order read from a binary mesh file held in memory, and the form of
// binary diagnostics: the file, then "byte N: ..." (a binary file has no lines to point at).
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>

#include "core/diag.h"

namespace strahl {

/// The T stored at byte `at` (the caller has checked that it is inside `bytes`).
template <class T>
T load(std::string_view bytes, std::size_t at, std::endian order) {
    static_assert(std::is_arithmetic_v<T>);
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, bytes.data() + at, sizeof(T));
    if (order != std::endian::native) std::reverse(raw, raw + sizeof(T));
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return value;
}

inline InputError byte_error(const std::string& file, std::uint64_t at,
                             const std::string& message) {
    return InputError(SourceLoc{file, 0, 0}, "byte " + std::to_string(at) + ": " + message);
}

}  // namespace strahl

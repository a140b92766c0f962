// Running a test at each SIMD level of the BVH walks (accel/bvh_traversal.h): the walks built
// for AVX-512 and AVX2 must give what the portable one gives, bit for bit.
#pragma once

#include <string>

#include "accel/bvh_traversal.h"

namespace strahl::testing {

/// Lowers simd_level_limit for the scope of a test section and puts it back after, so a
/// failing check cannot leave the other tests on a narrower walk.
class SimdLimit {
public:
    explicit SimdLimit(SimdLevel level) { simd_level_limit = level; }
    ~SimdLimit() { simd_level_limit = SimdLevel::avx512; }
    SimdLimit(const SimdLimit&) = delete;
    SimdLimit& operator=(const SimdLimit&) = delete;
};

/// For INFO: the level allowed and the widest this processor has (0 portable, 1 AVX2,
/// 2 AVX-512); a level above the processor's runs as its widest.
inline std::string describe(SimdLevel level) {
    return "widest walk allowed: " + std::to_string(static_cast<int>(level)) + " of " +
           std::to_string(static_cast<int>(best_simd_level()));
}

}  // namespace strahl::testing

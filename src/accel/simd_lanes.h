// The SIMD levels the BVH walks are built for, their lane types, and the few lane operations
// (comparisons into bit masks, square roots) that need instructions of their own.
#pragma once

#include <cmath>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#endif

namespace strahl {

/// Which instructions the walks use: portable code (SSE2 pairs at most), or the lanes of AVX2
/// (four doubles) or AVX-512 (eight) registers, each in functions built for them alone. Every
/// level gives the same answers, bit for bit.
enum class SimdLevel { portable, avx2, avx512 };

/// The widest level this processor runs, asked once.
inline SimdLevel best_simd_level() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
    static const SimdLevel best = __builtin_cpu_supports("avx512f") ? SimdLevel::avx512
                                  : __builtin_cpu_supports("avx2")  ? SimdLevel::avx2
                                                                    : SimdLevel::portable;
    return best;
#else
    return SimdLevel::portable;
#endif
}

/// The widest level the walks may use. Tests lower it to check the narrower walks, which must
/// give the same answers.
inline SimdLevel simd_level_limit = SimdLevel::avx512;

using PacketLanes4 = double __attribute__((vector_size(32)));
using PacketLanes8 = double __attribute__((vector_size(64)));
using PacketMask4 = long long __attribute__((vector_size(32)));
using PacketMask8 = long long __attribute__((vector_size(64)));

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define STRAHL_PACKET_SIMD 1

/// Bit l set where lane l of a and b compare true by kCmp (_CMP_LE_OQ, ...), as the scalar
/// comparison would (the ordered predicates are false for a NaN): one compare into a mask.
/// By reference, so that callers built without the instruction set pass no such registers.
template <int kCmp>
__attribute__((target("avx2"))) inline unsigned lane_bits(const PacketLanes4& a,
                                                          const PacketLanes4& b) {
    return static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(a, b, kCmp)));
}
template <int kCmp>
__attribute__((target("avx512f"))) inline unsigned lane_bits(const PacketLanes8& a,
                                                             const PacketLanes8& b) {
    return _mm512_cmp_pd_mask(a, b, kCmp);
}

#endif

/// The comparisons the walks turn into lane bits; false for a NaN, as in scalar code.
enum class LaneCompare { less, less_equal, greater };

/// Bit l set where lane l of a compares true with lane l of b: one instruction at an AVX
/// level, lane by lane in portable code (which has four lanes).
template <LaneCompare kCmp, SimdLevel kLevel, class V>
[[gnu::always_inline]] inline unsigned compare_lanes(const V& a, const V& b) {
#ifdef STRAHL_PACKET_SIMD
    if constexpr (kLevel != SimdLevel::portable) {
        constexpr int kPredicate = kCmp == LaneCompare::less         ? _CMP_LT_OQ
                                   : kCmp == LaneCompare::less_equal ? _CMP_LE_OQ
                                                                     : _CMP_GT_OQ;
        return lane_bits<kPredicate>(a, b);
    } else
#endif
    {
        static_assert(sizeof(V) == 4 * sizeof(double));
        auto in = kCmp == LaneCompare::less         ? a < b
                  : kCmp == LaneCompare::less_equal ? a <= b
                                                    : a > b;
        return static_cast<unsigned>((in[0] & 1) | (in[1] & 2) | (in[2] & 4) | (in[3] & 8));
    }
}

#ifdef STRAHL_PACKET_SIMD
/// The square root of every lane, correctly rounded (as std::sqrt), at an AVX level.
__attribute__((target("avx2"))) inline void sqrt_lanes(const PacketLanes4& x, PacketLanes4& root) {
    root = _mm256_sqrt_pd(x);
}
__attribute__((target("avx512f"))) inline void sqrt_lanes(const PacketLanes8& x,
                                                          PacketLanes8& root) {
    // The masked form: _mm512_sqrt_pd passes GCC an undefined source it warns about.
    root = _mm512_mask_sqrt_pd(x, static_cast<__mmask8>(0xFF), x);
}
#endif

/// sqrt_lanes at kLevel; lane by lane in portable code.
template <SimdLevel kLevel, class V>
[[gnu::always_inline]] inline void lane_sqrt(const V& x, V& root) {
#ifdef STRAHL_PACKET_SIMD
    if constexpr (kLevel != SimdLevel::portable) {
        sqrt_lanes(x, root);
    } else
#endif
    {
        for (int l = 0; l < static_cast<int>(sizeof(V) / sizeof(double)); ++l)
            root[l] = std::sqrt(x[l]);
    }
}

}  // namespace strahl

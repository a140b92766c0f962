// The shapes the BVH walks test in SIMD lanes instead of visiting their leaves: spheres, with
// first_hit's arithmetic step for step, so each lane's answer is the scalar one to the bit.
// The single-ray walk puts an oct's spheres in the lanes (accel/bvh_traversal.h).
#pragma once

#include "accel/simd_lanes.h"
#include "core/numeric.h"

namespace strahl {

/// The nearest hit of lane l's ray (origin, dir, dd = |dir|² > 0) with lane l's sphere,
/// strictly inside (lo, hi): bit l is set if there is one, and t[l] is where. Step for step
/// first_hit(const Sphere&) (geometry/sphere.cpp, with passes_clear and solve_centered_quadric
/// from core/numeric.h).
template <SimdLevel kLevel, class V>
[[gnu::always_inline]] inline unsigned sphere_hits(const V* center, const V& radius,
                                                   const V* origin, const V* dir, const V& dd,
                                                   const V& lo, const V& hi, V& t) {
    const V zero = V{} + 0.0;
    const V o[3] = {origin[0] - center[0], origin[1] - center[1], origin[2] - center[2]};
    // passes_clear: |o × d|² against (1 + kQuickMissRel)·r²·|d|².
    const V across[3] = {o[1] * dir[2] - dir[1] * o[2], o[2] * dir[0] - dir[2] * o[0],
                         o[0] * dir[1] - dir[0] * o[1]};
    const V across2 = across[0] * across[0] + across[1] * across[1] + across[2] * across[2];
    const V rr = radius * radius;
    unsigned in = ~compare_lanes<LaneCompare::greater, kLevel>(
        across2, (zero + (1.0 + kQuickMissRel)) * rr * dd);
    // solve_centered_quadric, then the nearer root inside the range, else the farther.
    const V t_mid = -(o[0] * dir[0] + o[1] * dir[1] + o[2] * dir[2]) / dd;
    const V closest[3] = {o[0] + t_mid * dir[0], o[1] + t_mid * dir[1], o[2] + t_mid * dir[2]};
    const V h2 = rr - (closest[0] * closest[0] + closest[1] * closest[1] + closest[2] * closest[2]);
    const V touch_h = (zero + 0.5 * kTouchRel) * radius;
    in &= ~compare_lanes<LaneCompare::less, kLevel>(h2, zero);
    in &= ~compare_lanes<LaneCompare::less_equal, kLevel>(h2, touch_h * touch_h);
    if (in == 0) return 0;
    V half;
    lane_sqrt<kLevel>(h2 / dd, half);
    const V t_near = t_mid - half, t_far = t_mid + half;
    const unsigned near_in = compare_lanes<LaneCompare::less, kLevel>(lo, t_near) &
                             compare_lanes<LaneCompare::less, kLevel>(t_near, hi);
    const unsigned far_in = compare_lanes<LaneCompare::less, kLevel>(lo, t_far) &
                            compare_lanes<LaneCompare::less, kLevel>(t_far, hi);
    for (int l = 0; l < static_cast<int>(sizeof(V) / sizeof(double)); ++l)
        t[l] = near_in >> l & 1u ? t_near[l] : t_far[l];
    return in & (near_in | far_in);
}

}  // namespace strahl

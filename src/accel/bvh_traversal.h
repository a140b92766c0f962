// Walking the BVH along a ray: the slab test and the ordered, stack-based traversal that the
// scene-level queries (intersect/queries.cpp) build on.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "accel/bvh_tree.h"
#include "accel/lane_shapes.h"
#include "accel/simd_lanes.h"
#include "core/range.h"
#include "core/ray.h"

namespace strahl {

/// The ray's reciprocal direction and the order in which it meets each pair of slab planes,
/// computed once per ray for the slab tests.
struct RayBoxTest {
    double origin[3];
    double dir[3];  ///< for the spheres an oct tests in its lanes
    double inv_dir[3];
    /// inv_dir widened by kFarWiden, for the far planes of rays that start at t >= 0 (the
    /// forward walks): one product per plane instead of two.
    double far_inv[3];
    bool negative[3];

    RayBoxTest() = default;
    explicit RayBoxTest(const Ray& ray) {
        for (int a = 0; a < 3; ++a) {
            origin[a] = ray.origin[a];
            dir[a] = ray.dir[a];
            inv_dir[a] = 1.0 / ray.dir[a];
            far_inv[a] = inv_dir[a] * kFarWiden;
            // The sign bit, not `< 0`: for a -0 component 1/-0 = -inf, so the near plane is hi.
            negative[a] = std::signbit(ray.dir[a]);
        }
    }

    /// Whether the ray meets the box within [lo, hi], and where it enters it. std::max and
    /// std::min keep their first argument when the second is the NaN of 0·inf (a ray in a box's
    /// face plane, parallel to it), so such an axis leaves the interval unchanged.
    [[gnu::always_inline]] bool hits(const Bounds& b, double lo, double hi, double& t_enter) const {
        const double* box_lo = &b.lo.x;
        const double* box_hi = &b.hi.x;
        for (int a = 0; a < 3; ++a) {
            double near = negative[a] ? box_hi[a] : box_lo[a];
            double far = negative[a] ? box_lo[a] : box_hi[a];
            // Widen both ends by a few ulps so rounding never culls a box the ray touches
            // (pbrt's 1 + 2γ₃), by sign: all_crossings looks behind the origin (t < 0), where
            // scaling up would narrow, and a flat box (an axis-aligned polygon) has t0 == t1.
            double t0 = (near - origin[a]) * inv_dir[a];
            double t1 = (far - origin[a]) * inv_dir[a];
            t0 *= t0 > 0.0 ? kNearWiden : kFarWiden;
            t1 *= t1 > 0.0 ? kFarWiden : kNearWiden;
            lo = std::max(lo, t0);
            hi = std::min(hi, t1);
        }
        t_enter = lo;
        return lo <= hi;
    }

    static constexpr double kFarWiden = 1.0 + 4.0 * std::numeric_limits<double>::epsilon();
    static constexpr double kNearWiden = 1.0 - 4.0 * std::numeric_limits<double>::epsilon();
};

/// One axis of a slab test in the lanes of V: [t0, t1] is where each lane's ray lies between
/// the axis's two planes (near plane first); narrows [t_lo, t_hi] to it. The distances are
/// widened by a few ulps so rounding never loses a box the ray grazes; `kForward` (rays that
/// start at t >= 0, every ray but a volume line) needs only the far one widened, and the
/// caller has: t1 comes from RayBoxTest::far_inv, whose rounding the widening covers as it
/// covers the product's (a negative distance means a box behind the ray whichever way it
/// rounds).
template <bool kForward, class V>
[[gnu::always_inline]] inline void clip_slab(V t0, V t1, V& t_lo, V& t_hi) {
    if constexpr (!kForward) {
        const V zero = V{} + 0.0;
        t0 *= t0 > zero ? zero + RayBoxTest::kNearWiden : zero + RayBoxTest::kFarWiden;
        t1 *= t1 > zero ? zero + RayBoxTest::kFarWiden : zero + RayBoxTest::kNearWiden;
    }
    // A NaN compares false and leaves the bound as it was.
    t_lo = t0 > t_lo ? t0 : t_lo;
    t_hi = t1 < t_hi ? t1 : t_hi;
}

/// The slab test of one ray against as many boxes as V has lanes, stored [axis][box] from
/// `base` (a BvhPair or a BvhOct): narrows [t_lo, t_hi] per lane to where the ray is inside
/// the box; a box is met where t_lo <= t_hi after. `near_offset`/`far_offset` are the byte
/// offsets of each axis's planes the ray meets first and last (so the loads need no branch);
/// `far_inv` is the reciprocal for the far planes (clip_slab says which).
template <bool kForward, class V>
[[gnu::always_inline]] inline void slab_lanes(const char* base, const std::size_t* near_offset,
                                              const std::size_t* far_offset, const V* origin,
                                              const V* inv_dir, const V* far_inv, V& t_lo,
                                              V& t_hi) {
    for (int a = 0; a < 3; ++a) {
        V near, far;
        __builtin_memcpy(&near, base + near_offset[a], sizeof near);
        __builtin_memcpy(&far, base + far_offset[a], sizeof far);
        clip_slab<kForward>((near - origin[a]) * inv_dir[a], (far - origin[a]) * far_inv[a], t_lo,
                            t_hi);
    }
}

/// Both children of a BvhPair against the ray at once, in two SIMD lanes (GCC/Clang vector
/// extensions; SSE2 on x86-64). Same rules as RayBoxTest::hits.
struct RayPairTest {
    using Lanes = double __attribute__((vector_size(16)));
    Lanes origin[3];
    Lanes inv_dir[3];
    Lanes far_inv[3];  ///< the far planes' reciprocal for forward rays (clip_slab)
    // Byte offsets into a BvhPair of the planes the ray meets first and last on each axis, so
    // the loads need no branch.
    std::size_t near_offset[3];
    std::size_t far_offset[3];

    RayPairTest() = default;
    explicit RayPairTest(const RayBoxTest& t) {
        for (int a = 0; a < 3; ++a) {
            origin[a] = Lanes{t.origin[a], t.origin[a]};
            inv_dir[a] = Lanes{t.inv_dir[a], t.inv_dir[a]};
            far_inv[a] = Lanes{t.far_inv[a], t.far_inv[a]};
            std::size_t lo = offsetof(BvhPair, lo) + sizeof(Lanes) * static_cast<std::size_t>(a);
            std::size_t hi = offsetof(BvhPair, hi) + sizeof(Lanes) * static_cast<std::size_t>(a);
            near_offset[a] = t.negative[a] ? hi : lo;
            far_offset[a] = t.negative[a] ? lo : hi;
        }
    }

    /// Bit c of the result is set when the ray meets child c within [lo, hi]; t_enter[c] is
    /// where it enters (slab_lanes has the rules).
    template <bool kForward>
    int hits(const BvhPair& p, double lo, double hi, double t_enter[2]) const {
        Lanes t_lo{lo, lo}, t_hi{hi, hi};
        slab_lanes<kForward>(reinterpret_cast<const char*>(&p), near_offset, far_offset, origin,
                             inv_dir, kForward ? far_inv : inv_dir, t_lo, t_hi);
        t_enter[0] = t_lo[0];
        t_enter[1] = t_lo[1];
        return (t_lo[0] <= t_hi[0] ? 1 : 0) | (t_lo[1] <= t_hi[1] ? 2 : 0);
    }
};

/// Whether a walk's visitor takes the hits of the spheres an oct tests in its lanes:
/// `sphere_hit(slot, t)` for the one-sphere leaf at `slot` of BvhTree::order, met at t inside
/// the range, returning false to stop the walk. Other visitors get those leaves as leaves.
template <class Visit>
concept TakesSphereHits = requires(Visit& v) {
    { v.sphere_hit(std::int32_t{}, 0.0) } -> std::convertible_to<bool>;
};

/// The walk below the root, for rays that start at t >= 0 (kForward) or not, nearer child
/// first (kOrdered, for the nearest hit) or in any order (shadow rays, crossings).
template <bool kForward, bool kOrdered, class Visit>
void traverse_pairs(const BvhTree& bvh, const RayBoxTest& test, double t_root, const Range& range,
                    Visit&& visit) {
    RayPairTest pair_test(test);
    // An entry is a pair of children to test (count 0) or a leaf to visit, with the distance
    // where the ray enters it: one farther than the nearest hit found since is dropped.
    struct Entry {
        std::int32_t index;
        std::uint16_t count;
        double t_enter;
    };
    Entry stack[256];
    int top = 0;
    stack[top++] = {0, 0, t_root};
    while (top > 0) {
        Entry e = stack[--top];
        if (e.t_enter > range.hi) continue;
        if (e.count > 0) {
            if (!visit(e.index, e.count)) return;
            continue;
        }
        const BvhPair& p = bvh.pairs[static_cast<size_t>(e.index)];
        double t[2];
        int mask = pair_test.hits<kForward>(p, range.lo, range.hi, t);
        if (mask == 3) {
            // The nearer child goes on top, to be visited first.
            int near = kOrdered && t[1] < t[0] ? 1 : 0;
            stack[top++] = {p.index[1 - near], p.count[1 - near], t[1 - near]};
            stack[top++] = {p.index[near], p.count[near], t[near]};
        } else if (mask != 0) {
            int c = mask == 1 ? 0 : 1;
            stack[top++] = {p.index[c], p.count[c], t[c]};
        }
    }
}

/// The spheres of an oct in `lanes` against the ray (origin and dir in every lane of V, dd =
/// |dir|²) within `range`: the lanes it hits, and where (t[c]).
template <SimdLevel kLevel, class V>
[[gnu::always_inline]] inline unsigned oct_sphere_hits(const OctSpheres& spheres, unsigned lanes,
                                                       const V* origin, const V* dir, double dd,
                                                       const Range& range, double* t) {
    constexpr int kLanes = sizeof(V) / sizeof(double);
    const V zero = V{} + 0.0;
    unsigned hits = 0;
    for (int h = 0; h < kOctWidth / kLanes; ++h) {
        if ((lanes >> (kLanes * h) & ((1u << kLanes) - 1u)) == 0) continue;
        V center[3], radius, t_lanes = zero;
        for (int a = 0; a < 3; ++a)
            __builtin_memcpy(&center[a], spheres.center[a] + kLanes * h, sizeof(V));
        __builtin_memcpy(&radius, spheres.radius + kLanes * h, sizeof(V));
        hits |= sphere_hits<kLevel>(center, radius, origin, dir, zero + dd, zero + range.lo,
                                    zero + range.hi, t_lanes)
                << (kLanes * h);
        __builtin_memcpy(t + kLanes * h, &t_lanes, sizeof t_lanes);
    }
    return hits & lanes;
}

/// traverse_pairs over the collapsed tree (BvhTree::octs): the eight children of a node against
/// the ray in the eight lanes of PacketLanes8 (one AVX-512 register at kLevel avx512, two AVX2
/// ones at avx2, else SSE2 quarters), with RayPairTest::hits's arithmetic, so the same boxes
/// are entered at the same distances. kOrdered enters the nearest child met next and pushes
/// the others farthest first. For a visitor that TakesSphereHits, the one-sphere leaves of an
/// oct (BvhOct::sphere_lanes) are tested in the oct's lanes too (sphere_hits in
/// accel/lane_shapes.h) and only their hits reach it: no push, no pop, no dispatch on the
/// shape.
template <bool kForward, bool kOrdered, SimdLevel kLevel, class Visit>
[[gnu::always_inline]] inline void walk_octs(const BvhTree& bvh, const RayBoxTest& test,
                                             double t_root, const Range& range, Visit&& visit) {
    // All eight lanes at once with AVX-512; in two halves of four otherwise (as one vector of
    // eight, the compiler would take the halves apart lane by lane).
    using V = std::conditional_t<kLevel == SimdLevel::avx512, PacketLanes8, PacketLanes4>;
    constexpr int kLanes = sizeof(V) / sizeof(double);
    V origin[3], inv_dir[3], far_inv[3];
    std::size_t near_offset[3], far_offset[3];
    for (int a = 0; a < 3; ++a) {
        origin[a] = V{} + test.origin[a];
        inv_dir[a] = V{} + test.inv_dir[a];
        far_inv[a] = V{} + (kForward ? test.far_inv[a] : test.inv_dir[a]);
        std::size_t lo =
            offsetof(BvhOct, lo) + sizeof(double) * kOctWidth * static_cast<std::size_t>(a);
        std::size_t hi =
            offsetof(BvhOct, hi) + sizeof(double) * kOctWidth * static_cast<std::size_t>(a);
        near_offset[a] = test.negative[a] ? hi : lo;
        far_offset[a] = test.negative[a] ? lo : hi;
    }
    const V zero = V{} + 0.0;
    // The one-sphere leaves are tested in the oct's lanes when the visitor takes their hits.
    const OctSpheres* spheres = nullptr;
    V dir[3];
    double dd = 0.0;
    if constexpr (TakesSphereHits<std::remove_reference_t<Visit>>) {
        // |dir|² as glm::dot computes it, for the lanes' bits to be first_hit's.
        dd = test.dir[0] * test.dir[0] + test.dir[1] * test.dir[1] + test.dir[2] * test.dir[2];
        if (!bvh.oct_spheres.empty() && dd > 0.0) spheres = bvh.oct_spheres.data();
        for (int a = 0; a < 3; ++a) dir[a] = zero + test.dir[a];
    }
    struct Entry {
        std::int32_t index;
        std::uint16_t count;
        double t_enter;
    };
    // Each level pushes at most seven entries. The walk goes straight on into the nearest
    // child it meets, without a push and a pop: most octs are left through one child or two.
    Entry stack[1024];
    int top = 0;
    Entry e{0, 0, t_root};
    for (;;) {
        if (e.count > 0) {
            if (!visit(e.index, e.count)) return;
        } else {
            const BvhOct& q = bvh.octs[static_cast<size_t>(e.index)];
            const char* base = reinterpret_cast<const char*>(&q);
            unsigned mask = 0;
            double t[kOctWidth];
            for (int h = 0; h < kOctWidth / kLanes; ++h) {
                const std::size_t lane_offset = sizeof(V) * static_cast<std::size_t>(h);
                V t_lo = zero + range.lo, t_hi = zero + range.hi;
                slab_lanes<kForward>(base + lane_offset, near_offset, far_offset, origin, inv_dir,
                                     far_inv, t_lo, t_hi);
                mask |= compare_lanes<LaneCompare::less_equal, kLevel>(t_lo, t_hi) << (kLanes * h);
                __builtin_memcpy(t + kLanes * h, &t_lo, sizeof t_lo);
            }
            mask &= (1u << q.slots) - 1u;
            if constexpr (TakesSphereHits<std::remove_reference_t<Visit>>) {
                const unsigned in_spheres = mask & q.sphere_lanes;
                if (spheres && in_spheres != 0) {
                    mask &= ~in_spheres;
                    double t_hit[kOctWidth];
                    unsigned hits =
                        oct_sphere_hits<kLevel>(spheres[static_cast<size_t>(e.index)], in_spheres,
                                                origin, dir, dd, range, t_hit);
                    if (hits != 0) {
                        for (; hits != 0; hits &= hits - 1) {
                            const int c = std::countr_zero(hits);
                            if (!visit.sphere_hit(q.index[c], t_hit[c])) return;
                        }
                        // A nearest hit may have shut out children the ray enters beyond it.
                        for (unsigned m = mask; m != 0; m &= m - 1)
                            if (t[std::countr_zero(m)] > range.hi)
                                mask &= ~(1u << std::countr_zero(m));
                    }
                }
            }
            if (mask != 0) {
                int near = std::countr_zero(mask);
                mask &= mask - 1;
                if (mask != 0) {
                    // The children after the first, farthest first (ties keep the slot order),
                    // and the nearest of all kept out to be entered next.
                    int child[kOctWidth], n = 0;
                    for (; mask != 0; mask &= mask - 1) {
                        int c = std::countr_zero(mask);
                        if (kOrdered && t[c] < t[near]) std::swap(c, near);
                        int k = n++;
                        if constexpr (kOrdered)
                            for (; k > 0 && t[child[k - 1]] < t[c]; --k) child[k] = child[k - 1];
                        child[k] = c;
                    }
                    for (int k = 0; k < n; ++k) {
                        int c = child[k];
                        stack[top++] = {q.index[c], q.count[c], t[c]};
                    }
                }
                e = {q.index[near], q.count[near], t[near]};
                continue;
            }
        }
        // The next entry the ray may still reach.
        do {
            if (top == 0) return;
            e = stack[--top];
        } while (e.t_enter > range.hi);
    }
}

#ifdef STRAHL_PACKET_SIMD
template <bool kForward, bool kOrdered, class Visit>
__attribute__((target("avx512f"))) void walk_octs_avx512(const BvhTree& bvh, const RayBoxTest& test,
                                                         double t_root, const Range& range,
                                                         Visit&& visit) {
    walk_octs<kForward, kOrdered, SimdLevel::avx512>(bvh, test, t_root, range, visit);
}
template <bool kForward, bool kOrdered, class Visit>
__attribute__((target("avx2"))) void walk_octs_avx2(const BvhTree& bvh, const RayBoxTest& test,
                                                    double t_root, const Range& range,
                                                    Visit&& visit) {
    walk_octs<kForward, kOrdered, SimdLevel::avx2>(bvh, test, t_root, range, visit);
}
#endif

/// The walk below the root: over the octs where the tree has them, in the widest SIMD the
/// processor has, else over the pairs.
template <bool kForward, bool kOrdered, class Visit>
void walk_below_root(const BvhTree& bvh, const RayBoxTest& test, double t_root, const Range& range,
                     Visit&& visit) {
    if (bvh.octs.empty())
        return traverse_pairs<kForward, kOrdered>(bvh, test, t_root, range, visit);
#ifdef STRAHL_PACKET_SIMD
    const SimdLevel level = std::min(simd_level_limit, best_simd_level());
    if (level == SimdLevel::avx512)
        return walk_octs_avx512<kForward, kOrdered>(bvh, test, t_root, range, visit);
    if (level == SimdLevel::avx2)
        return walk_octs_avx2<kForward, kOrdered>(bvh, test, t_root, range, visit);
#endif
    walk_octs<kForward, kOrdered, SimdLevel::portable>(bvh, test, t_root, range, visit);
}

/// Visits every leaf whose box the ray meets within `range`. `visit(first, count)` gets a
/// leaf's slice of BvhTree::order and returns false to stop the walk. `range` is re-read at every
/// step, so a visitor that shrinks range.hi prunes the rest. kOrdered visits nearer children
/// first, which is what lets a nearest-hit search prune early; without it (shadow rays, all
/// crossings) the order is the tree's, and a little cheaper.
template <bool kOrdered = true, class Visit>
void traverse(const BvhTree& bvh, const Ray& ray, const Range& range, Visit&& visit) {
    if (bvh.nodes.empty()) return;
    RayBoxTest test(ray);
    double t_root;
    if (!test.hits(bvh.nodes[0].box, range.lo, range.hi, t_root)) return;
    if (bvh.nodes[0].count > 0) {
        visit(bvh.nodes[0].offset, bvh.nodes[0].count);
        return;
    }
    if (range.lo >= 0.0)
        walk_below_root<true, kOrdered>(bvh, test, t_root, range, visit);
    else
        walk_below_root<false, kOrdered>(bvh, test, t_root, range, visit);
}

/// The packet walk below the root: kWidth rays or lines (tests[r], bits of `live`) walking the
/// pairs together, one per lane of registers of type V (kWidth / lanes of them). Each child
/// box is tested against every one of them with RayPairTest::hits's arithmetic, lane by lane
/// (so the same answers, bit for bit), from `lo` to its own far end t_hi[r]. Every lane's test
/// runs at every node, whether or not it is still in the node's mask: independent tests
/// overlap in the CPU, and the mask is applied afterwards (a lane outside it is never let back
/// in). The visitor may shrink t_hi (nearest hits), re-read at every step, and returns the
/// lanes it is done with (a shadow ray found blocked), which walk no further. kOrdered takes
/// first the child nearer to the first lane that meets both. kSimd: built for V's instruction
/// set (lane_bits; the per-node test would not inline across target options), else portable.
template <class V, class M, int kWidth, bool kSimd, bool kForward, bool kOrdered, class Visit>
[[gnu::always_inline]] inline void walk_lanes(const BvhTree& bvh, const RayBoxTest* tests,
                                              double lo, const double* t_hi, unsigned live,
                                              Visit&& visit) {
    constexpr int kLanes = static_cast<int>(sizeof(V) / sizeof(double));
    constexpr int kGroups = kWidth / kLanes;
    constexpr SimdLevel kLevel = !kSimd        ? SimdLevel::portable
                                 : kLanes == 8 ? SimdLevel::avx512
                                               : SimdLevel::avx2;
    static_assert(kLanes * kGroups == kWidth && kWidth <= 16);
    V origin[kGroups][3], inv_dir[kGroups][3], far_inv[kGroups][3];
    M negative[kGroups][3];
    for (int g = 0; g < kGroups; ++g)
        for (int a = 0; a < 3; ++a)
            for (int l = 0; l < kLanes; ++l) {
                const RayBoxTest& t = tests[g * kLanes + l];
                origin[g][a][l] = t.origin[a];
                inv_dir[g][a][l] = t.inv_dir[a];
                far_inv[g][a][l] = kForward ? t.far_inv[a] : t.inv_dir[a];
                negative[g][a][l] = t.negative[a] ? -1 : 0;
            }
    const V zero = V{} + 0.0;
    struct Entry {
        std::int32_t index;
        std::uint16_t count;
        std::uint16_t mask;
    };
    Entry stack[256];
    int top = 0;
    stack[top++] = {0, 0, static_cast<std::uint16_t>(live)};
    while (top > 0) {
        Entry e = stack[--top];
        const unsigned mask = e.mask & live;
        if (mask == 0) continue;
        if (e.count > 0) {
            live &= ~visit(e.index, e.count, mask);
            if (live == 0) return;
            continue;
        }
        const BvhPair& p = bvh.pairs[static_cast<size_t>(e.index)];
        unsigned m[2] = {0, 0};
        double enter[2][kWidth];
        for (int c = 0; c < 2; ++c)
            for (int g = 0; g < kGroups; ++g) {
                V t_lo = zero + lo, t_far;
                __builtin_memcpy(&t_far, t_hi + g * kLanes, sizeof t_far);
                for (int a = 0; a < 3; ++a) {
                    // Each lane's near and far planes, by the sign of its direction.
                    const V lo_plane = zero + p.lo[a][c], hi_plane = zero + p.hi[a][c];
                    const V near = negative[g][a] ? hi_plane : lo_plane;
                    const V far = negative[g][a] ? lo_plane : hi_plane;
                    clip_slab<kForward>((near - origin[g][a]) * inv_dir[g][a],
                                        (far - origin[g][a]) * far_inv[g][a], t_lo, t_far);
                }
                m[c] |= compare_lanes<LaneCompare::less_equal, kLevel>(t_lo, t_far) << (g * kLanes);
                __builtin_memcpy(enter[c] + g * kLanes, &t_lo, sizeof t_lo);
            }
        m[0] &= mask;
        m[1] &= mask;
        int near = 0;
        if (kOrdered && (m[0] & m[1])) {
            int l = std::countr_zero(m[0] & m[1]);
            near = enter[1][l] < enter[0][l] ? 1 : 0;
        } else if (kOrdered && m[1] && !m[0]) {
            near = 1;
        }
        for (int c : {1 - near, near})
            if (m[c]) stack[top++] = {p.index[c], p.count[c], static_cast<std::uint16_t>(m[c])};
    }
}

#ifdef STRAHL_PACKET_SIMD
template <int kWidth, bool kForward, bool kOrdered, class Visit>
__attribute__((target("avx2"))) void walk_lanes_avx2(const BvhTree& bvh, const RayBoxTest* tests,
                                                     double lo, const double* t_hi, unsigned live,
                                                     Visit&& visit) {
    walk_lanes<PacketLanes4, PacketMask4, kWidth, true, kForward, kOrdered>(bvh, tests, lo, t_hi,
                                                                            live, visit);
}
template <int kWidth, bool kForward, bool kOrdered, class Visit>
__attribute__((target("avx512f"))) void walk_lanes_avx512(const BvhTree& bvh,
                                                          const RayBoxTest* tests, double lo,
                                                          const double* t_hi, unsigned live,
                                                          Visit&& visit) {
    walk_lanes<PacketLanes8, PacketMask8, kWidth, true, kForward, kOrdered>(bvh, tests, lo, t_hi,
                                                                            live, visit);
}
#endif

/// walk_lanes at the widest SIMD level allowed (simd_level_limit) and available.
template <int kWidth, bool kForward, bool kOrdered, class Visit>
void walk_lanes_best(const BvhTree& bvh, const RayBoxTest* tests, double lo, const double* t_hi,
                     unsigned live, Visit&& visit) {
#ifdef STRAHL_PACKET_SIMD
    const SimdLevel level = std::min(simd_level_limit, best_simd_level());
    if (level == SimdLevel::avx512)
        return walk_lanes_avx512<kWidth, kForward, kOrdered>(bvh, tests, lo, t_hi, live, visit);
    if (level == SimdLevel::avx2)
        return walk_lanes_avx2<kWidth, kForward, kOrdered>(bvh, tests, lo, t_hi, live, visit);
#endif
    walk_lanes<PacketLanes4, PacketMask4, kWidth, false, kForward, kOrdered>(bvh, tests, lo, t_hi,
                                                                             live, visit);
}

/// Up to kRayPacket rays (bits of `live`; tests[r] = RayBoxTest(ray r), kRayPacket entries)
/// from t = 0 to t_hi[r] (kRayPacket entries) walking the tree together: `visit(first, count,
/// mask)` gets each leaf with the rays that meet its box within their current ranges (for
/// every ray every leaf its own walk, traverse, would reach) and returns the rays that are
/// done.
template <bool kOrdered, class Visit>
void traverse_rays(const BvhTree& bvh, const RayBoxTest* tests, const double* t_hi, unsigned live,
                   Visit&& visit) {
    if (bvh.nodes.empty() || live == 0) return;
    unsigned in_root = 0;
    for (int r = 0; r < kRayPacket; ++r) {
        double t;
        if ((live >> r & 1u) && tests[r].hits(bvh.nodes[0].box, 0.0, t_hi[r], t))
            in_root |= 1u << r;
    }
    if (in_root == 0) return;
    if (bvh.nodes[0].count > 0) {
        visit(bvh.nodes[0].offset, bvh.nodes[0].count, in_root);
        return;
    }
    walk_lanes_best<kRayPacket, true, kOrdered>(bvh, tests, 0.0, t_hi, in_root, visit);
}

/// Up to kMaxPacket whole lines (t over all reals) walking the tree together: volume mode's
/// neighbouring lattice lines, which meet nearly the same nodes. A node is entered while any
/// line of `mask` meets its box, and `visit(first, count, mask)` gets each leaf with the lines
/// that meet it: for every line exactly the leaves its own walk would reach, so the answers
/// are the same, while the lines share the walk's loads, branches and stack. `tests` has
/// kMaxPacket entries; those outside `mask` are never used for an answer.
template <class Visit>
void traverse_packet(const BvhTree& bvh, const RayBoxTest* tests, unsigned mask, Visit&& visit) {
    if (bvh.nodes.empty() || mask == 0) return;
    unsigned live = 0;
    bool ahead = true;  // every line meets the root box at t > 0: the forward slab test will do
    for (int r = 0; r < kMaxPacket; ++r) {
        double t;
        if ((mask >> r & 1u) && tests[r].hits(bvh.nodes[0].box, -kInfinity, kInfinity, t)) {
            live |= 1u << r;
            ahead = ahead && t > 0.0;
        }
    }
    if (live == 0) return;
    if (bvh.nodes[0].count > 0) {
        visit(bvh.nodes[0].offset, bvh.nodes[0].count, live);
        return;
    }
    // Whole lines: no far end, and nothing a visitor could be done with.
    double t_hi[kMaxPacket];
    std::fill(t_hi, t_hi + kMaxPacket, kInfinity);
    auto visit_all = [&](std::int32_t first, int count, unsigned lines) {
        visit(first, count, lines);
        return 0u;
    };
    if (ahead)
        walk_lanes_best<kMaxPacket, true, false>(bvh, tests, 0.0, t_hi, live, visit_all);
    else
        walk_lanes_best<kMaxPacket, false, false>(bvh, tests, -kInfinity, t_hi, live, visit_all);
}

}  // namespace strahl

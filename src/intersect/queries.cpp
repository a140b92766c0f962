// The scene-level queries, over the BVH or as loops over the primitives.
#include "intersect/queries.h"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <type_traits>

#include "accel/bvh_traversal.h"
#include "intersect/pieces.h"

namespace strahl {

namespace {

/// A BVH walk's visitor that hands each primitive of a leaf to `fn(index, shape, slot)`, which
/// returns false to stop.
template <class Fn>
struct LeafVisitor {
    const Bvh& bvh;
    Fn& fn;
    bool go_on = true;

    bool operator()(std::int32_t first, int count) {
        for (auto k = static_cast<size_t>(first); k < static_cast<size_t>(first + count); ++k)
            if (!fn(bvh.order[k], bvh.shapes[k], static_cast<std::int32_t>(k)))
                return go_on = false;
        return true;
    }
};

/// The same, and the hits of the spheres an oct tests itself to `on_sphere(index, shape, t)`,
/// which returns false to stop too.
template <class Fn, class OnSphere>
struct CandidateVisitor : LeafVisitor<Fn> {
    OnSphere& on_sphere;

    bool sphere_hit(std::int32_t slot, double t) {
        const auto k = static_cast<size_t>(slot);
        return this->go_on = on_sphere(this->bvh.order[k], this->bvh.shapes[k], t);
    }
};

/// Calls `fn(index, shape, slot)` for every primitive that may meet the ray within `range`:
/// those in the BVH leaves the ray reaches, then the unbounded ones; with no BVH, every
/// primitive. `slot` is where in the BVH's order the primitive came from (-1: not from its
/// tree), for keep_own: a primitive in pieces comes once per piece the ray reaches. With
/// `on_sphere`, a sphere the walk tested itself comes to `on_sphere(index, shape, t)` instead,
/// only when the ray hits it, nearest at t inside `range` (as first_hit would say). Both return
/// false to stop. Primitive `leaving` (closest_hit's, -1: none) comes to neither.
template <bool kOrdered, class AnyFn, class AnyOnSphere = std::nullptr_t>
void for_candidates(const Scene& scene, const Bvh* bvh, const Ray& ray, const Range& range,
                    std::int32_t leaving, AnyFn&& any_fn, AnyOnSphere any_on_sphere = nullptr) {
    auto fn = [&](std::int32_t i, const Shape& shape, std::int32_t slot) {
        return i == leaving || any_fn(i, shape, slot);
    };
    auto on_sphere = [&] {
        if constexpr (std::is_null_pointer_v<AnyOnSphere>)
            return nullptr;
        else
            return [&](std::int32_t i, const Shape& shape, double t) {
                return i == leaving || any_on_sphere(i, shape, t);
            };
    }();
    using Fn = decltype(fn);
    using OnSphere = decltype(on_sphere);
    const auto& prims = scene.primitives;
    if (!bvh) {
        for (size_t i = 0; i < prims.size(); ++i)
            if (!fn(static_cast<std::int32_t>(i), prims[i].shape, -1)) return;
        return;
    }
    bool go_on;
    if constexpr (std::is_null_pointer_v<OnSphere>) {
        LeafVisitor<Fn> visitor{*bvh, fn};
        traverse<kOrdered>(*bvh, ray, range, visitor);
        go_on = visitor.go_on;
    } else {
        CandidateVisitor<Fn, OnSphere> visitor{{*bvh, fn}, on_sphere};
        traverse<kOrdered>(*bvh, ray, range, visitor);
        go_on = visitor.go_on;
    }
    if (!go_on) return;
    for (std::int32_t i : bvh->unbounded)
        if (!fn(i, prims[static_cast<size_t>(i)].shape, -1)) return;
}

}  // namespace

std::optional<Hit> closest_hit(const Scene& scene, const Bvh* bvh, const Ray& ray, Range range,
                               std::int32_t leaving) {
    std::optional<Hit> best;
    for_candidates<true>(
        scene, bvh, ray, range, leaving,
        [&](std::int32_t i, const Shape& shape, std::int32_t) {
            // first_hit only returns hits nearer than range.hi, which shrinks as hits are found.
            // (A primitive in pieces may come again: its hit is no nearer the second time.)
            if (auto hit = first_hit(shape, ray, range)) {
                range.hi = hit->t;
                best = *hit;
                best->prim = i;
            }
            return true;
        },
        [&](std::int32_t i, const Shape&, double t) {
            // Tested against the range as it was when the walk reached the sphere's oct.
            if (t < range.hi) {
                range.hi = t;
                best = Hit{t, i, Part::surface};
            }
            return true;
        });
    return best;
}

double shadow_transmission(const Scene& scene, const Bvh* bvh, const Ray& ray, Range range,
                           std::int32_t* occluder, std::int32_t leaving) {
    if (occluder && *occluder >= 0 && *occluder != leaving &&
        first_hit(scene.primitives[static_cast<size_t>(*occluder)].shape, ray, range))
        return 0.0;
    double passed = 1.0;
    CrossingList crossings_buffer;
    // What a primitive the ray hits does to the light (from `slot`: its crossings there only).
    auto pass = [&](std::int32_t i, const Shape& shape, std::int32_t slot) {
        const Material& m =
            scene.materials[static_cast<size_t>(scene.primitives[static_cast<size_t>(i)].material)];
        if (m.transparency <= 0.0) {
            passed = 0.0;
            if (occluder) *occluder = i;
            return false;
        }
        crossings_buffer.clear();
        crossings(shape, ray, crossings_buffer);
        for (const Crossing& c : crossings_buffer)
            if (c.kind != CrossingKind::touch && range.surrounds(c.t) &&
                slot_owns(bvh, slot, ray, c.t))
                passed *= m.transparency;
        return true;
    };
    for_candidates<false>(
        scene, bvh, ray, range, leaving,
        [&](std::int32_t i, const Shape& shape, std::int32_t slot) {
            return first_hit(shape, ray, range) ? pass(i, shape, slot) : true;
        },
        [&](std::int32_t i, const Shape& shape, double) { return pass(i, shape, -1); });
    return passed;
}

namespace {

/// The four slab tests of a packet; unused lanes repeat the last ray, outside every mask.
void packet_tests(const Ray* rays, int count, RayBoxTest* tests) {
    for (int r = 0; r < kRayPacket; ++r) tests[r] = RayBoxTest(rays[std::min(r, count - 1)]);
}

}  // namespace

void closest_hits(const Scene& scene, const Bvh& bvh, const Ray* rays, int count,
                  std::optional<Hit>* out) {
    if (count <= 0) return;
    RayBoxTest tests[kRayPacket];
    packet_tests(rays, count, tests);
    double t_hi[kRayPacket];
    for (int r = 0; r < kRayPacket; ++r) t_hi[r] = kInfinity;
    for (int r = 0; r < count; ++r) out[r].reset();
    traverse_rays<true>(
        bvh, tests, t_hi, (1u << count) - 1u, [&](std::int32_t first, int n, unsigned mask) {
            for (auto k = static_cast<size_t>(first); k < static_cast<size_t>(first + n); ++k)
                for (unsigned m = mask; m != 0; m &= m - 1) {
                    const int r = std::countr_zero(m);
                    if (auto hit = first_hit(bvh.shapes[k], rays[r], Range{0.0, t_hi[r]})) {
                        t_hi[r] = hit->t;
                        out[r] = *hit;
                        out[r]->prim = bvh.order[k];
                    }
                }
            return 0u;
        });
    for (int r = 0; r < count; ++r)
        for (std::int32_t i : bvh.unbounded)
            if (auto hit = first_hit(scene.primitives[static_cast<size_t>(i)].shape, rays[r],
                                     Range{0.0, t_hi[r]})) {
                t_hi[r] = hit->t;
                out[r] = *hit;
                out[r]->prim = i;
            }
}

void shadow_transmissions(const Scene& scene, const Bvh& bvh, const Ray* rays, const Range* ranges,
                          int count, std::int32_t* const* occluders, const std::int32_t* leaving,
                          double* passed) {
    if (count <= 0) return;
    // First each ray's cached blocker, as shadow_transmission does.
    unsigned open = 0;
    for (int r = 0; r < count; ++r) {
        std::int32_t* occluder = occluders[r];
        passed[r] = 1.0;
        if (occluder && *occluder >= 0 && *occluder != leaving[r] &&
            first_hit(scene.primitives[static_cast<size_t>(*occluder)].shape, rays[r], ranges[r]))
            passed[r] = 0.0;
        else
            open |= 1u << r;
    }
    RayBoxTest tests[kRayPacket];
    packet_tests(rays, count, tests);
    double t_hi[kRayPacket];
    for (int r = 0; r < kRayPacket; ++r) t_hi[r] = r < count ? ranges[r].hi : 0.0;
    unsigned alone = 0;  // rays that met a transparent surface
    auto meet = [&](std::int32_t i, const Shape& shape, int r) {
        if (i == leaving[r] || !first_hit(shape, rays[r], ranges[r])) return false;
        const Material& m =
            scene.materials[static_cast<size_t>(scene.primitives[static_cast<size_t>(i)].material)];
        if (m.transparency > 0.0) {
            alone |= 1u << r;
        } else {
            passed[r] = 0.0;
            if (occluders[r]) *occluders[r] = i;
        }
        return true;
    };
    traverse_rays<false>(bvh, tests, t_hi, open, [&](std::int32_t first, int n, unsigned mask) {
        unsigned done = 0;
        for (auto k = static_cast<size_t>(first); k < static_cast<size_t>(first + n); ++k)
            for (unsigned m = mask & ~done; m != 0; m &= m - 1) {
                const int r = std::countr_zero(m);
                if (meet(bvh.order[k], bvh.shapes[k], r)) done |= 1u << r;
            }
        return done;
    });
    for (int r = 0; r < count; ++r) {
        if (!(open >> r & 1u) || passed[r] == 0.0 || (alone >> r & 1u)) continue;
        for (std::int32_t i : bvh.unbounded)
            if (meet(i, scene.primitives[static_cast<size_t>(i)].shape, r)) break;
    }
    // Through glass, the order of the crossings decides the last bit: those rays go alone.
    for (int r = 0; r < count; ++r)
        if (alone >> r & 1u)
            passed[r] =
                shadow_transmission(scene, &bvh, rays[r], ranges[r], occluders[r], leaving[r]);
}

namespace {

/// Sort by t, ties by primitive, so the order does not depend on the traversal.
void sort_by_t_and_primitive(CrossingList& out) {
    stable_sort_crossings(out, [](const Crossing& a, const Crossing& b) {
        return a.t < b.t || (a.t == b.t && a.prim < b.prim);
    });
}

void tag(CrossingList& out, size_t first, std::int32_t prim) {
    for (size_t k = first; k < out.size(); ++k) out[k].prim = prim;
}

}  // namespace

void all_crossings(const Scene& scene, const Bvh* bvh, const Ray* lines, int count,
                   CrossingList* const* out) {
    if (!bvh || count < 2) {
        for (int r = 0; r < count; ++r) all_crossings(scene, bvh, lines[r], *out[r]);
        return;
    }
    // Unused lanes repeat the last line, outside the mask.
    RayBoxTest tests[kMaxPacket];
    for (int r = 0; r < kMaxPacket; ++r) tests[r] = RayBoxTest(lines[std::min(r, count - 1)]);
    const unsigned all = (1u << count) - 1u;
    for (int r = 0; r < count; ++r) out[r]->clear();
    traverse_packet(*bvh, tests, all, [&](std::int32_t first, int n, unsigned mask) {
        for (auto k = static_cast<size_t>(first); k < static_cast<size_t>(first + n); ++k) {
            const std::int32_t prim = bvh->order[k];
            const Shape& shape = bvh->shapes[k];
            size_t before[kMaxPacket] = {};
            for (int r = 0; r < count; ++r) before[r] = out[r]->size();
            if (const auto* mesh = std::get_if<TriangleMesh>(&shape)) {
                crossings(*mesh, tests, lines, mask, out);
            } else {
                for (int r = 0; r < count; ++r)
                    if (mask >> r & 1u) crossings(shape, lines[r], *out[r]);
            }
            for (int r = 0; r < count; ++r) {
                if (!(mask >> r & 1u)) continue;
                keep_own(bvh, static_cast<std::int32_t>(k), lines[r], *out[r], before[r]);
                tag(*out[r], before[r], prim);
            }
        }
    });
    for (int r = 0; r < count; ++r) {
        for (std::int32_t i : bvh->unbounded) {
            size_t before = out[r]->size();
            crossings(scene.primitives[static_cast<size_t>(i)].shape, lines[r], *out[r]);
            tag(*out[r], before, i);
        }
        sort_by_t_and_primitive(*out[r]);
    }
}

void all_crossings(const Scene& scene, const Bvh* bvh, const Ray& line, CrossingList& out) {
    out.clear();
    for_candidates<false>(scene, bvh, line, Range::universe(), -1,
                          [&](std::int32_t i, const Shape& shape, std::int32_t slot) {
                              size_t first = out.size();
                              crossings(shape, line, out);
                              keep_own(bvh, slot, line, out, first);
                              tag(out, first, i);
                              return true;
                          });
    sort_by_t_and_primitive(out);
}

}  // namespace strahl

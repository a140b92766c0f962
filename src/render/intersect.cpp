// The scene-level queries, over the BVH or as loops over the primitives.
#include "render/intersect.h"

#include <algorithm>

#include "accel/bvh_traversal.h"

namespace strahl {

namespace {

/// Calls `fn(index, shape)` for every primitive that may meet the ray within `range`: those in
/// the BVH leaves the ray reaches, then the unbounded ones; with no BVH, every primitive. `fn`
/// returns false to stop.
template <bool kOrdered, class Fn>
void for_candidates(const Scene& scene, const Bvh* bvh, const Ray& ray, const Range& range,
                    Fn&& fn) {
    const auto& prims = scene.primitives;
    if (!bvh) {
        for (size_t i = 0; i < prims.size(); ++i)
            if (!fn(static_cast<std::int32_t>(i), prims[i].shape)) return;
        return;
    }
    bool go_on = true;
    traverse<kOrdered>(*bvh, ray, range, [&](std::int32_t first, int count) {
        for (auto k = static_cast<size_t>(first); k < static_cast<size_t>(first + count); ++k)
            if (!fn(bvh->order[k], bvh->shapes[k])) return go_on = false;
        return true;
    });
    if (!go_on) return;
    for (std::int32_t i : bvh->unbounded)
        if (!fn(i, prims[static_cast<size_t>(i)].shape)) return;
}

}  // namespace

std::optional<Hit> closest_hit(const Scene& scene, const Bvh* bvh, const Ray& ray, Range range) {
    std::optional<Hit> best;
    for_candidates<true>(scene, bvh, ray, range, [&](std::int32_t i, const Shape& shape) {
        // first_hit only returns hits nearer than range.hi, which shrinks as hits are found.
        if (auto hit = first_hit(shape, ray, range)) {
            range.hi = hit->t;
            best = *hit;
            best->prim = i;
        }
        return true;
    });
    return best;
}

double shadow_transmission(const Scene& scene, const Bvh* bvh, const Ray& ray, Range range,
                           std::int32_t* occluder) {
    if (occluder && *occluder >= 0 &&
        first_hit(scene.primitives[static_cast<size_t>(*occluder)].shape, ray, range))
        return 0.0;
    double passed = 1.0;
    CrossingList crossings_buffer;
    for_candidates<false>(scene, bvh, ray, range, [&](std::int32_t i, const Shape& shape) {
        if (!first_hit(shape, ray, range)) return true;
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
            if (c.kind != CrossingKind::touch && range.surrounds(c.t)) passed *= m.transparency;
        return true;
    });
    return passed;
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
            for (int r = 0; r < count; ++r) tag(*out[r], before[r], prim);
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
    for_candidates<false>(scene, bvh, line, Range::universe(),
                          [&](std::int32_t i, const Shape& shape) {
                              size_t first = out.size();
                              crossings(shape, line, out);
                              tag(out, first, i);
                              return true;
                          });
    sort_by_t_and_primitive(out);
}

}  // namespace strahl

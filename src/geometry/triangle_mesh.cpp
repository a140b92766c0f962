// The mesh shape: building its BVH, and the two queries answered through it.
#include "geometry/triangle_mesh.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "accel/bvh_traversal.h"
#include "core/numeric.h"
#include "core/zeroed_pages.h"

namespace strahl {

TriangleMesh make_triangle_mesh(std::vector<std::array<Vec3, 3>> corners,
                                std::vector<std::array<Vec3, 3>> normals, int threads) {
    auto g = std::make_shared<MeshGeometry>();
    BigArray<Bounds> boxes;
    boxes.reserve(corners.size());
    for (const auto& c : corners) {
        Bounds& box = boxes.emplace_back(Bounds{});
        for (const Vec3& v : c) box.expand(v);
    }
    BvhTree tree = build_bvh(boxes, kMeshTraversalCost, threads);
    // Only the root is walked; the other nodes go before the triangles are copied, and each
    // input array as soon as its copy is made, so that no more than one is held twice.
    tree.nodes.resize(std::min<size_t>(tree.nodes.size(), 1));
    tree.nodes.shrink_to_fit();
    // Degenerate triangles have boxes too (a point is not empty), so none are left out; a
    // non-finite corner would be, and the readers refuse those.
    for (std::int32_t i : tree.order) g->box.expand(boxes[static_cast<size_t>(i)]);
    boxes = {};
    g->input_index.assign(tree.order.begin(), tree.order.end());
    g->corners.reserve(tree.order.size());
    for (std::int32_t i : tree.order) g->corners.push_back(corners[static_cast<size_t>(i)]);
    corners = {};
    if (!normals.empty()) {
        g->normals.reserve(tree.order.size());
        for (std::int32_t i : tree.order) g->normals.push_back(normals[static_cast<size_t>(i)]);
        normals = {};
    }
    // The leaves now index the reordered corners directly.
    for (size_t k = 0; k < tree.order.size(); ++k) tree.order[k] = static_cast<std::int32_t>(k);
    tree.unbounded.clear();
    g->bvh = std::move(tree);
    return TriangleMesh{std::move(g)};
}

std::optional<Hit> first_hit(const TriangleMesh& mesh, const Ray& ray, Range range) {
    const MeshGeometry& g = *mesh.geometry;
    const ShearedRay sheared = shear(ray);
    std::optional<Hit> best;
    traverse<true>(g.bvh, ray, range, [&](std::int32_t first, int count) {
        for (std::int32_t k = first; k < first + count; ++k) {
            const auto& c = g.corners[static_cast<size_t>(k)];
            auto h = intersect(sheared, c[0], c[1], c[2]);
            if (h && range.surrounds(h->t)) {
                range.hi = h->t;
                best = Hit{h->t, -1, Part::surface, k};
            }
        }
        return true;
    });
    return best;
}

namespace {

/// Sorts the crossings from `first_new` on and merges those at one distance (each within the
/// tolerance of the one before):
/// - triangles lying on one another and facing opposite ways (a face doubled with both
///   windings, a pocket's floor on its box's) cancel in pairs: such a sheet has no inside;
/// - what is left of one kind only: the triangles met on an edge or a corner are one crossing
///   told several times, and each triangle met inside is a face of its own (two boxes on one
///   floor are entered twice there);
/// - of both kinds: a line grazing an edge or a corner, or cutting it in a chord too short to
///   tell, a touch.
/// (A line through a saddle vertex would cross there with both kinds around it; a lattice of
/// rays meets a vertex exactly with probability zero.)
void merge_coincident(const MeshGeometry& g, CrossingList& out, size_t first_new) {
    auto mine = out.begin() + static_cast<std::ptrdiff_t>(first_new);
    std::sort(mine, out.end(), [](const Crossing& a, const Crossing& b) {
        return a.t < b.t || (a.t == b.t && a.element < b.element);
    });
    auto normal = [&](const Crossing& c) {
        const auto& v = g.corners[static_cast<size_t>(c.element)];
        return glm::normalize(glm::cross(v[1] - v[0], v[2] - v[0]));
    };
    size_t write = first_new;
    for (size_t i = first_new; i < out.size();) {
        size_t j = i + 1;
        while (j < out.size() &&
               out[j].t - out[j - 1].t <= kSameCrossingRel * (1.0 + std::abs(out[j].t)))
            ++j;
        if (j - i == 1) {  // the rule, not the exception: nothing to merge
            out[write++] = out[i];
            i = j;
            continue;
        }
        // Bit k set: out[i + k] cancelled. A place met by more than 64 triangles (a vertex of
        // a fan) is merged without cancelling.
        std::uint64_t cancelled = 0;
        if (j - i <= 64)
            for (size_t a = i; a < j; ++a) {
                if (cancelled >> (a - i) & 1u || out[a].kind != CrossingKind::enter) continue;
                for (size_t b = i; b < j; ++b)
                    if (!(cancelled >> (b - i) & 1u) && out[b].kind == CrossingKind::exit &&
                        glm::dot(normal(out[a]), normal(out[b])) <= kOppositeFacesDot) {
                        cancelled |= (1ull << (a - i)) | (1ull << (b - i));
                        break;
                    }
            }
        const Crossing* first = nullptr;
        bool mixed = false, border = false;
        int faces = 0;  // the triangles met inside, each a face of its own
        for (size_t k = i; k < j; ++k) {
            if (k - i < 64 && cancelled >> (k - i) & 1u) continue;
            if (!first) first = &out[k];
            mixed = mixed || out[k].kind != first->kind;
            border = border || out[k].on_border;
            faces += out[k].on_border ? 0 : 1;
        }
        if (first) {
            Crossing c = *first;
            c.on_border = false;
            if (mixed) c.kind = CrossingKind::touch;
            const int copies = mixed ? 1 : faces + (border ? 1 : 0);
            for (int k = 0; k < copies; ++k) out[write++] = c;
        }
        i = j;
    }
    out.resize(write);
}

/// The line's crossing of triangle k of `g`, if any, appended to `out`.
inline void cross_triangle(const MeshGeometry& g, std::int32_t k, const Ray& line,
                           const ShearedRay& sheared, CrossingList& out) {
    const auto& c = g.corners[static_cast<size_t>(k)];
    if (auto h = intersect(sheared, c[0], c[1], c[2])) {
        // As for a lone triangle: a line against the normal goes in.
        bool entering = glm::dot(line.dir, glm::cross(c[1] - c[0], c[2] - c[0])) < 0.0;
        out.push_back({h->t, entering ? CrossingKind::enter : CrossingKind::exit, Part::surface, k,
                       -1, h->on_border});
    }
}

}  // namespace

void crossings(const TriangleMesh& mesh, const Ray& line, CrossingList& out) {
    const MeshGeometry& g = *mesh.geometry;
    const ShearedRay sheared = shear(line);
    const size_t first_new = out.size();
    // Volume lines start outside the solids: where the mesh's box lies wholly ahead, the walk
    // can use the cheaper forward slab test.
    Range range = Range::universe();
    if (double t_box; RayBoxTest(line).hits(g.box, -kInfinity, kInfinity, t_box) && t_box > 0.0)
        range.lo = 0.0;
    traverse<false>(g.bvh, line, range, [&](std::int32_t first, int count) {
        for (std::int32_t k = first; k < first + count; ++k)
            cross_triangle(g, k, line, sheared, out);
        return true;
    });
    merge_coincident(g, out, first_new);
}

Triangle triangle_of(const TriangleMesh& mesh, int element) {
    const MeshGeometry& g = *mesh.geometry;
    const auto k = static_cast<size_t>(element);
    Triangle tri;
    tri.v0 = g.corners[k][0];
    tri.v1 = g.corners[k][1];
    tri.v2 = g.corners[k][2];
    if (!g.normals.empty()) {
        tri.n0 = g.normals[k][0];
        tri.n1 = g.normals[k][1];
        tri.n2 = g.normals[k][2];
        tri.has_normals = tri.n0 != Vec3{0.0} && tri.n1 != Vec3{0.0} && tri.n2 != Vec3{0.0};
    }
    return tri;
}

namespace {

/// The triangle nearest p, by a plain search: only the ray explainer asks without a triangle.
int nearest_triangle(const MeshGeometry& g, const Vec3& p) {
    int best = 0;
    double best_d = kInfinity;
    for (size_t k = 0; k < g.corners.size(); ++k) {
        Triangle tri{g.corners[k][0], g.corners[k][1], g.corners[k][2]};
        const auto [q, n] = surface_at(tri, p, Part::surface);
        // The distance to the plane, plus how far the foot lies outside the triangle.
        Vec3 e0 = tri.v1 - tri.v0, e1 = tri.v2 - tri.v1, e2 = tri.v0 - tri.v2;
        double outside = 0.0;
        for (auto [a, e] : {std::pair{tri.v0, e0}, std::pair{tri.v1, e1}, std::pair{tri.v2, e2}})
            outside = std::max(outside, -glm::dot(glm::cross(e, q - a), n) / glm::length(e));
        double d = glm::length(q - p) + outside;
        if (d < best_d) best_d = d, best = static_cast<int>(k);
    }
    return best;
}

}  // namespace

OnSurface surface_at(const TriangleMesh& mesh, const Vec3& p, Part part, int element) {
    if (element < 0 || static_cast<size_t>(element) >= mesh.geometry->corners.size())
        element = nearest_triangle(*mesh.geometry, p);
    return surface_at(triangle_of(mesh, element), p, part);
}

Vec3 shading_normal(const TriangleMesh& mesh, const Vec3& p, int element) {
    if (element < 0 || static_cast<size_t>(element) >= mesh.geometry->corners.size())
        element = nearest_triangle(*mesh.geometry, p);
    return shading_normal(triangle_of(mesh, element), p);
}

Bounds bounds(const TriangleMesh& mesh) {
    return mesh.geometry->box;
}

namespace {

/// A packet of parallel lines (a lattice's), sheared alike: one shear, an origin per line with
/// its coordinates in the shear's axis order, laid out for SIMD loads.
struct ParallelPacket {
    ShearedRay shear;
    Vec3 dir{0.0};
    alignas(64) double origin[3][kMaxPacket] = {};
};

/// Whether the lines of `mask` are parallel (the same direction exactly) and can be sheared:
/// then the watertight test runs on all of them at once.
bool parallel_packet(const Ray* lines, const ShearedRay* sheared, unsigned mask,
                     ParallelPacket& p) {
    const int first = std::countr_zero(mask);
    p.shear = sheared[first];
    p.dir = lines[first].dir;
    if (!p.shear.valid) return false;
    const int axis[3] = {p.shear.kx, p.shear.ky, p.shear.kz};
    for (int r = 0; r < kMaxPacket; ++r) {
        if (!(mask >> r & 1u)) continue;
        if (lines[r].dir != p.dir) return false;
        for (int a = 0; a < 3; ++a) p.origin[a][r] = lines[r].origin[axis[a]];
    }
    return true;
}

#ifdef STRAHL_PACKET_SIMD

/// The triangles [first, first + count) against the lines of `lines_in`, the lines in the lanes
/// of V: intersect()'s arithmetic lane by lane, in its order, so the same crossings bit for bit.
template <class V>
[[gnu::always_inline]] inline void cross_leaf_lanes(const MeshGeometry& g, std::int32_t first,
                                                    int count, const ParallelPacket& p,
                                                    unsigned lines_in, CrossingList* const* out) {
    constexpr int kLanes = static_cast<int>(sizeof(V) / sizeof(double));
    const ShearedRay& r = p.shear;
    const V zero = V{} + 0.0;
    for (std::int32_t k = first; k < first + count; ++k) {
        const auto& c = g.corners[static_cast<size_t>(k)];
        const CrossingKind kind = glm::dot(p.dir, glm::cross(c[1] - c[0], c[2] - c[0])) < 0.0
                                      ? CrossingKind::enter
                                      : CrossingKind::exit;
        for (int g0 = 0; g0 < kMaxPacket; g0 += kLanes) {
            const unsigned group = lines_in >> g0 & ((1u << kLanes) - 1u);
            if (group == 0) continue;
            V o[3];
            for (int a = 0; a < 3; ++a) __builtin_memcpy(&o[a], &p.origin[a][g0], sizeof(V));
            // Each corner less the origin, in the shear's axes, then sheared: as in intersect().
            V x[3], y[3], z[3];
            for (int i = 0; i < 3; ++i) {
                const Vec3& corner = c[static_cast<size_t>(i)];
                z[i] = (zero + corner[r.kz]) - o[2];
                x[i] = ((zero + corner[r.kx]) - o[0]) - r.sx * z[i];
                y[i] = ((zero + corner[r.ky]) - o[1]) - r.sy * z[i];
            }
            const V &ax = x[0], &ay = y[0], &az = z[0], &bx = x[1], &by = y[1], &bz = z[1];
            const V &cx = x[2], &cy = y[2], &cz = z[2];
            const V u = cx * by - cy * bx;
            const V v = ax * cy - ay * cx;
            const V w = bx * ay - by * ax;
            const unsigned negative = lane_bits<_CMP_LT_OQ>(u, zero) |
                                      lane_bits<_CMP_LT_OQ>(v, zero) |
                                      lane_bits<_CMP_LT_OQ>(w, zero);
            const unsigned positive = lane_bits<_CMP_GT_OQ>(u, zero) |
                                      lane_bits<_CMP_GT_OQ>(v, zero) |
                                      lane_bits<_CMP_GT_OQ>(w, zero);
            const V det = u + v + w;
            // Not mixed, and not edge-on (a NaN det, like intersect's, is not edge-on).
            unsigned hits = group & ~(negative & positive) & lane_bits<_CMP_NEQ_UQ>(det, zero);
            if (hits == 0) continue;
            double t[kLanes];
            const V tv = (u * r.sz * az + v * r.sz * bz + w * r.sz * cz) / det;
            __builtin_memcpy(t, &tv, sizeof tv);
            // On an edge or a corner: an edge function exactly 0 (intersect()'s on_border).
            const unsigned border = lane_bits<_CMP_EQ_OQ>(u, zero) |
                                    lane_bits<_CMP_EQ_OQ>(v, zero) | lane_bits<_CMP_EQ_OQ>(w, zero);
            for (; hits != 0; hits &= hits - 1) {
                const int l = std::countr_zero(hits);
                out[g0 + l]->push_back({t[l], kind, Part::surface, k, -1, (border >> l & 1u) != 0});
            }
        }
    }
}

__attribute__((target("avx2"))) void cross_leaf_avx2(const MeshGeometry& g, std::int32_t first,
                                                     int count, const ParallelPacket& p,
                                                     unsigned lines_in, CrossingList* const* out) {
    cross_leaf_lanes<PacketLanes4>(g, first, count, p, lines_in, out);
}

__attribute__((target("avx512f"))) void cross_leaf_avx512(const MeshGeometry& g, std::int32_t first,
                                                          int count, const ParallelPacket& p,
                                                          unsigned lines_in,
                                                          CrossingList* const* out) {
    cross_leaf_lanes<PacketLanes8>(g, first, count, p, lines_in, out);
}

#endif

}  // namespace

void crossings(const TriangleMesh& mesh, const RayBoxTest* tests, const Ray* lines, unsigned mask,
               CrossingList* const* out) {
    const MeshGeometry& g = *mesh.geometry;
    if (mask == 0) return;
    ShearedRay sheared[kMaxPacket];
    size_t first_new[kMaxPacket] = {};
    for (int r = 0; r < kMaxPacket; ++r)
        if (mask >> r & 1u) {
            sheared[r] = shear(lines[r]);
            first_new[r] = out[r]->size();
        }
    // A lattice's lines are parallel: their triangle tests share the shear and run in SIMD
    // lanes, on the widest walk the processor has.
    ParallelPacket packet;
    [[maybe_unused]] const SimdLevel lanes = parallel_packet(lines, sheared, mask, packet)
                                                 ? std::min(simd_level_limit, best_simd_level())
                                                 : SimdLevel::portable;
    traverse_packet(g.bvh, tests, mask, [&](std::int32_t first, int count, unsigned lines_in) {
#ifdef STRAHL_PACKET_SIMD
        if (lanes == SimdLevel::avx512)
            return cross_leaf_avx512(g, first, count, packet, lines_in, out);
        if (lanes == SimdLevel::avx2)
            return cross_leaf_avx2(g, first, count, packet, lines_in, out);
#endif
        for (std::int32_t k = first; k < first + count; ++k)
            for (int r = 0; r < kMaxPacket; ++r)
                if (lines_in >> r & 1u) cross_triangle(g, k, lines[r], sheared[r], *out[r]);
    });
    for (int r = 0; r < kMaxPacket; ++r)
        if (mask >> r & 1u) merge_coincident(g, *out[r], first_new[r]);
}

}  // namespace strahl

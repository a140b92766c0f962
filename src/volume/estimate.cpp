// Casting one lattice of volume rays and summing what they saw.
#include "volume/estimate.h"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "core/cancel.h"
#include "core/diag.h"
#include "core/parallel.h"
#include "intersect/queries.h"
#include "volume/solids.h"

namespace strahl {

namespace {

/// The cells of one view's lattice, row by row, in lattice coordinates: cell (i, row) is a
/// fixed unit square, and its ray passes through the point `offset` within it (sub-cells of a
/// refined cell likewise). The square stands for h × h of the window (parallel) or of the image
/// plane at distance 1 (central), the lattice turned by `angle` there, and only cells whose ray
/// lies in the window or image are cast.
class Lattice {
public:
    Lattice(const VolumeView& view, const EstimateOptions& o) : view_(view), o_(o) {
        h_ = 2.0 * std::max(view.half_width, view.half_height) / o.rays;
        cos_ = std::cos(o.angle);
        sin_ = std::sin(o.angle);
        // Every lattice point in the rectangle lies within its circumscribed circle.
        double reach = std::hypot(view.half_width, view.half_height) / h_ + 2.0;
        half_rows_ = static_cast<int>(std::ceil(reach));
        rows_ = static_cast<std::size_t>(2 * half_rows_ + 1);
    }

    bool parallel() const { return view_.projection == VolumeProjection::parallel; }
    std::size_t rows() const { return rows_; }

    /// The cells [begin, end) of row r.
    std::pair<int, int> row_range(std::size_t r) const {
        double v = row_v(r) + o_.offset.y;
        // x = h(cos·u − sin·v) in [−hw, hw] and y = h(sin·u + cos·v) in [−hh, hh], u = i + ox.
        double lo = -kInfinity, hi = kInfinity;
        clip(cos_, -sin_ * v, view_.half_width / h_, lo, hi);
        clip(sin_, cos_ * v, view_.half_height / h_, lo, hi);
        int begin = static_cast<int>(std::ceil(lo - o_.offset.x));
        int end = static_cast<int>(std::floor(hi - o_.offset.x)) + 1;
        return {begin, std::max(begin, end)};
    }

    /// A ray of the lattice, and what it stands for: an area (parallel) or a solid angle
    /// (central).
    struct CellRay {
        Ray ray;
        double weight = 0.0;
    };

    /// The ray through sub-cell (a, b) of `split` × `split` in cell (i, row r).
    CellRay cell_ray(std::size_t r, int i, int a, int b, int split) const {
        double sub = 1.0 / split;
        // Each ray uniformly placed in its own (sub-)cell keeps the estimate unbiased whatever
        // cells are refined. (Sub-rays centred on the cell's one ray instead would keep the
        // lattice's cancellation of first-order errors, but blur the refined region's edge:
        // measured, a bias 30 times the error bar on a box.)
        double u = i + (a + o_.offset.x) * sub, v = row_v(r) + (b + o_.offset.y) * sub;
        double x = h_ * (cos_ * u - sin_ * v), y = h_ * (sin_ * u + cos_ * v);
        double area = h_ * h_ * sub * sub;
        if (parallel())
            return {Ray{view_.origin + x * view_.right + y * view_.up, view_.forward}, area};
        // Central: x to the right, y up on the image plane at distance 1. The solid angle per
        // unit of image area at (x, y) is cos³θ = (1 + x² + y²)^(-3/2); taken where the ray
        // crosses, not averaged over the cell, it keeps the estimate unbiased for a uniformly
        // placed ray.
        double q = 1.0 + x * x + y * y;
        double weight = o_.weights == CentralWeights::exact ? area / (q * std::sqrt(q)) : area;
        return {Ray{view_.origin, view_.forward + x * view_.right + y * view_.up}, weight};
    }

    /// Rays along the whole border of the window or image, about one per cell.
    std::vector<Ray> border_rays() const {
        std::vector<Ray> rays;
        double hw = view_.half_width, hh = view_.half_height;
        int n = std::max(8, o_.rays);
        auto add = [&](double x, double y) {
            if (parallel())
                rays.push_back({view_.origin + x * view_.right + y * view_.up, view_.forward});
            else
                rays.push_back({view_.origin, view_.forward + x * view_.right + y * view_.up});
        };
        for (int k = 0; k <= n; ++k) {
            double f = -1.0 + 2.0 * k / n;
            add(f * hw, -hh);
            add(f * hw, hh);
            add(-hw, f * hh);
            add(hw, f * hh);
        }
        return rays;
    }

private:
    double row_v(std::size_t r) const {
        return static_cast<double>(static_cast<int>(r) - half_rows_);
    }

    /// Narrows [lo, hi] to the u with |a·u + b| <= limit.
    static void clip(double a, double b, double limit, double& lo, double& hi) {
        if (a == 0.0) {
            if (std::abs(b) > limit) hi = -kInfinity;
            return;
        }
        double u0 = (-limit - b) / a, u1 = (limit - b) / a;
        if (u0 > u1) std::swap(u0, u1);
        lo = std::max(lo, u0);
        hi = std::min(hi, u1);
    }

    const VolumeView& view_;
    const EstimateOptions& o_;
    std::size_t rows_ = 0;
    double h_ = 0.0, cos_ = 1.0, sin_ = 0.0;
    int half_rows_ = 0;
};

/// What went wrong on a ray, kept per row so the first one (in row order) is reported
/// whatever the thread count.
enum class Problem { none, eye_inside, behind_eye };

struct RowResult {
    std::uint64_t open_rays = 0;
    double volume = 0.0;
    std::array<double, 4> quarters{};
    double signed_volume = 0.0;
    Vec3 moment{0.0};
    std::uint64_t rays = 0;
    std::uint64_t refined = 0;
    SegmentCounts counts;
    Problem problem = Problem::none;
    int problem_prim = -1;
};

/// One worker's reusable space, and its share of the per-primitive counts.
struct Scratch {
    LineSegments line;
    CrossingList packet[kMaxPacket];  ///< the crossings of a packet of neighbouring lines
    std::vector<std::uint64_t> crossed;
    std::vector<std::uint64_t> stamp;  ///< the last cell that counted each primitive, plus one
};

/// A ray waiting in a packet, with the cell it belongs to.
struct Pending {
    Lattice::CellRay cell_ray;
    std::uint64_t cell = 0;  ///< a number unique to the cell in this lattice
    int quarter = 0;         ///< its interleaved sub-lattice: odd column + 2 × odd row
};

/// Adds what the rays of a lattice saw to the rows' sums.
class Summation {
public:
    Summation(const MeasuredSolids& solids, const EstimateOptions& o, bool parallel)
        : solids_(solids), o_(o), parallel_(parallel) {}

    /// Adds what one ray saw (its sorted crossings) to `row`.
    void add(const Pending& p, const CrossingList& crossings, Scratch& s, RowResult& row) const {
        const Ray& ray = p.cell_ray.ray;
        inside_segments(crossings, o_.rule, solids_.surface_prim, s.line);
        ++row.rays;
        count_categories(crossings, s.line, row.counts);
        for (const Crossing& c : crossings)
            if (c.kind != CrossingKind::touch && c.prim >= 0) {
                auto prim = static_cast<std::size_t>(c.prim);
                if (s.stamp[prim] == p.cell + 1) continue;
                s.stamp[prim] = p.cell + 1;
                ++s.crossed[prim];
            }
        if (s.line.origin_inside || (!s.line.inside.empty() && s.line.inside.front().t_in < 0.0)) {
            // The eye inside a solid, or a solid behind it (or behind the window's plane).
            if (row.problem == Problem::none) {
                row.problem = s.line.origin_inside ? Problem::eye_inside : Problem::behind_eye;
                for (const Crossing& c : crossings)
                    if (c.kind != CrossingKind::touch) {
                        row.problem_prim = c.prim;
                        break;
                    }
            }
            return;
        }
        if (s.line.open_end) {
            // A surface that does not close: the ray never leaves. Its infinite last piece is
            // dropped and the ray counted, so the report can say how many.
            ++row.open_rays;
            s.line.inside.pop_back();
        }
        if (!s.line.windings.empty() && s.line.windings.back().t_out == kInfinity)
            s.line.windings.pop_back();
        const double w = p.cell_ray.weight;
        if (parallel_) {
            // Unit direction: lengths are differences of t. ∫ x dV = A ∫ (o + t·d) dt.
            for (const Segment& seg : s.line.inside) {
                double len = seg.t_out - seg.t_in;
                row.volume += w * len;
                row.quarters[static_cast<std::size_t>(p.quarter)] += w * len;
                row.moment += w * (len * ray.origin +
                                   0.5 * (seg.t_out * seg.t_out - seg.t_in * seg.t_in) * ray.dir);
            }
            for (const WindingPiece& piece : s.line.windings)
                row.signed_volume += w * piece.winding * (piece.t_out - piece.t_in);
            return;
        }
        // Distances from the eye: d = t·|dir|. The pyramid of solid angle ω holds ω/3·d³ up
        // to distance d, with its centroid at 3/4 of the way along the ray.
        double len = glm::length(ray.dir);
        Vec3 unit = ray.dir / len;
        for (const Segment& seg : s.line.inside) {
            double d0 = seg.t_in * len, d1 = seg.t_out * len;
            double cubes = d1 * d1 * d1 - d0 * d0 * d0;
            double fourths = d1 * d1 * d1 * d1 - d0 * d0 * d0 * d0;
            row.volume += w * cubes / 3.0;
            row.quarters[static_cast<std::size_t>(p.quarter)] += w * cubes / 3.0;
            row.moment += w * (cubes / 3.0 * ray.origin + fourths / 4.0 * unit);
        }
        for (const WindingPiece& piece : s.line.windings) {
            double d0 = piece.t_in * len, d1 = piece.t_out * len;
            row.signed_volume += w * piece.winding * (d1 * d1 * d1 - d0 * d0 * d0) / 3.0;
        }
    }

private:
    const MeasuredSolids& solids_;
    const EstimateOptions& o_;
    bool parallel_;
};

/// Casts `pending` (at most kMaxPacket neighbouring rays) as one packet and hands each ray's
/// crossings, in order, to `use`.
template <class Use>
void cast_packet(const MeasuredSolids& solids, const std::vector<Pending>& pending, Scratch& s,
                 Use&& use) {
    const int n = static_cast<int>(pending.size());
    Ray rays[kMaxPacket];
    CrossingList* lists[kMaxPacket] = {};
    for (int k = 0; k < n; ++k) {
        rays[k] = pending[static_cast<std::size_t>(k)].cell_ray.ray;
        lists[k] = &s.packet[k];
    }
    all_crossings(solids.scene, &solids.bvh, rays, n, lists);
    for (int k = 0; k < n; ++k) use(pending[static_cast<std::size_t>(k)], s.packet[k]);
}

/// "'lens'", or "the sphere at a.scene:3:1" for an unnamed one.
std::string describe_solid(const MeasuredSolids& solids, int prim) {
    if (prim < 0) return "a solid";
    return describe_primitive(solids.scene.primitives[static_cast<size_t>(prim)]);
}

/// Bad input about a solid, at the statement that made it ("a.scene:3:1: error: ...").
InputError solid_error(const MeasuredSolids& solids, int prim, const std::string& message) {
    if (prim < 0) return InputError(message);
    return InputError(solids.scene.primitives[static_cast<size_t>(prim)].loc, message);
}

[[noreturn]] void throw_problem(const MeasuredSolids& solids, const VolumeView& view, Problem p,
                                int prim) {
    std::string name = describe_solid(solids, prim);
    const bool central = view.projection == VolumeProjection::central;
    const char* fix = view.scene_camera ? "move the camera, or leave out --camera scene to let "
                                          "strahl fit a parallel view"
                                        : "use --projection parallel";
    if (p == Problem::eye_inside)
        throw solid_error(
            solids, prim,
            central ? fmt::format("the camera is inside {}: central projection needs the eye "
                                  "outside every solid ({})",
                                  name, fix)
                    : fmt::format("the camera's plane cuts {}: an orthographic camera sees only "
                                  "what lies wholly in front of it ({})",
                                  name, fix));
    throw solid_error(
        solids, prim,
        fmt::format("{} lies behind the camera{}: it sees only what is in front of "
                    "{} ({})",
                    name, central ? "" : "'s plane", central ? "the eye" : "it", fix));
}

/// The guard rails cast before the lattice: the eye outside every solid, the border clear.
void check_view(const MeasuredSolids& solids, const VolumeView& view, const Lattice& lattice,
                const EstimateOptions& options) {
    if (!lattice.parallel()) {
        CrossingList crossings;
        LineSegments line;
        all_crossings(solids.scene, &solids.bvh, Ray{view.origin, view.forward}, crossings);
        inside_segments(crossings, options.rule, solids.surface_prim, line);
        if (line.origin_inside) {
            int prim = -1;
            for (const Crossing& c : crossings)
                if (c.kind != CrossingKind::touch) {
                    prim = c.prim;
                    break;
                }
            throw_problem(solids, view, Problem::eye_inside, prim);
        }
    }
    CrossingList crossings;
    for (const Ray& ray : lattice.border_rays()) {
        all_crossings(solids.scene, &solids.bvh, ray, crossings);
        if (crossings.empty()) continue;
        const int prim = crossings[0].prim;
        // A fitted window holds the solids' bounds with a margin, so only rounding puts a
        // solid on its border: coordinates far from the origin lie far apart for its size.
        const double far = max_abs_component(view.origin);
        const double spacing = far * std::numeric_limits<double>::epsilon();
        const double size = std::max(view.half_width, view.half_height);
        const std::string hint =
            view.scene_camera
                ? std::string(
                      "widen the camera's view or move it back, or let strahl fit a "
                      "view by leaving out --camera scene")
                : fmt::format(
                      "the window was fitted round it, so only rounding puts it on the "
                      "border: the view lies {:.3g} from the origin, where coordinates "
                      "lie {:.2g} apart, {:.2g} of the window's half size; move the "
                      "solids nearer the origin, or widen the view with --margin",
                      far, spacing, spacing / size);
        throw solid_error(
            solids, prim,
            fmt::format("{} is not wholly inside the view: a ray on the border of the {} meets "
                        "it ({})",
                        describe_solid(solids, prim), lattice.parallel() ? "window" : "image",
                        hint));
    }
}

}  // namespace

bool RefineMask::refined(std::size_t row, int cell) const {
    if (row >= cells.size()) return false;
    const int k = cell - begin[row];
    return k >= 0 && static_cast<std::size_t>(k) < cells[row].size() &&
           cells[row][static_cast<std::size_t>(k)] != 0;
}

Estimate estimate_volume(const MeasuredSolids& solids, const VolumeView& view,
                         const EstimateOptions& options) {
    auto start = std::chrono::steady_clock::now();
    Lattice lattice(view, options);
    check_view(solids, view, lattice, options);

    const std::size_t rows = lattice.rows();
    const std::size_t prims = solids.scene.primitives.size();
    const int workers = worker_count(options.threads);
    std::vector<Scratch> scratch(static_cast<size_t>(workers));
    for (Scratch& s : scratch) {
        s.crossed.assign(prims, 0);
        s.stamp.assign(prims, 0);
    }
    std::vector<RowResult> results(rows);
    const Summation sum(solids, options, lattice.parallel());
    const int split = std::max(2, options.split);
    parallel_for(
        rows, options.threads,
        [&](std::size_t r, int worker) {
            throw_if_cancelled(options.cancel);
            Scratch& s = scratch[static_cast<size_t>(worker)];
            RowResult& row = results[r];
            auto [begin, end] = lattice.row_range(r);
            // A refined cell is cast where any of its sub-cells may lie in the window, not
            // only where this lattice's one ray does: a cell wider than the window's margin
            // can reach into the solid with its ray outside, and its sub-rays inside were
            // lost (a unit box at 16 rays per side measured 5 bars low).
            int first = begin, last = end;
            if (options.refine) {
                first = std::min(first, options.refine->begin[r]);
                last = std::max(last, options.refine->begin[r] +
                                          static_cast<int>(options.refine->cells[r].size()));
            }
            // Neighbours along the row walk the trees together, then add up in order.
            std::vector<Pending> pending;
            auto flush = [&] {
                cast_packet(solids, pending, s, [&](const Pending& p, const CrossingList& c) {
                    sum.add(p, c, s, row);
                });
                pending.clear();
            };
            for (int i = first; i < last; ++i) {
                const std::uint64_t cell = r * (1ull << 32) + static_cast<std::uint32_t>(i);
                const bool refine = options.refine && options.refine->refined(r, i);
                if (!refine && (i < begin || i >= end)) continue;  // its ray is outside
                const int n = refine ? split : 1;
                const int quarter = (i & 1) + 2 * static_cast<int>(r & 1);
                row.refined += refine ? 1 : 0;
                for (int b = 0; b < n; ++b)
                    for (int a = 0; a < n; ++a) {
                        pending.push_back({lattice.cell_ray(r, i, a, b, n), cell, quarter});
                        if (pending.size() == kMaxPacket) flush();
                    }
            }
            if (!pending.empty()) flush();
        },
        options.on_progress);

    Estimate e;
    e.crossed.assign(prims, 0);
    for (const RowResult& row : results) {
        if (row.problem != Problem::none)
            throw_problem(solids, view, row.problem, row.problem_prim);
        e.volume += row.volume;
        for (std::size_t q = 0; q < 4; ++q) e.quarters[q] += 4.0 * row.quarters[q];
        e.open_rays += row.open_rays;
        e.signed_volume += row.signed_volume;
        e.moment += row.moment;
        e.rays += row.rays;
        e.refined_cells += row.refined;
        e.counts += row.counts;
    }
    for (const Scratch& s : scratch)
        for (std::size_t p = 0; p < prims; ++p) e.crossed[p] += s.crossed[p];
    e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return e;
}

namespace {

/// A cell's signature for adaptive refinement: which boundaries its ray crossed, which way.
std::uint32_t signature(const CrossingList& crossings) {
    std::uint32_t h = 0;
    for (const Crossing& c : crossings)
        if (c.kind != CrossingKind::touch)
            h = h * 0x9E3779B1u + static_cast<std::uint32_t>(c.prim + 1) * 2u +
                (c.kind == CrossingKind::enter ? 1u : 0u);
    return h;
}

}  // namespace

RefineMask refine_mask(const MeasuredSolids& solids, const VolumeView& view,
                       const EstimateOptions& pilot) {
    Lattice lattice(view, pilot);
    const std::size_t rows = lattice.rows();
    std::vector<std::vector<std::uint32_t>> signatures(rows);
    RefineMask mask;
    mask.begin.resize(rows);
    mask.cells.resize(rows);
    const int workers = worker_count(pilot.threads);
    std::vector<Scratch> scratch(static_cast<size_t>(workers));
    parallel_for(rows, pilot.threads, [&](std::size_t r, int worker) {
        throw_if_cancelled(pilot.cancel);
        Scratch& s = scratch[static_cast<size_t>(worker)];
        auto [begin, end] = lattice.row_range(r);
        mask.begin[r] = begin;
        signatures[r].resize(static_cast<std::size_t>(end - begin));
        std::vector<Pending> pending;
        for (int i0 = begin; i0 < end; i0 += kMaxPacket) {
            pending.clear();
            for (int i = i0; i < std::min(end, i0 + kMaxPacket); ++i)
                pending.push_back({lattice.cell_ray(r, i, 0, 0, 1), 0});
            int i = i0;
            cast_packet(solids, pending, s, [&](const Pending&, const CrossingList& c) {
                signatures[r][static_cast<std::size_t>(i++ - begin)] = signature(c);
            });
        }
    });
    auto sig_at = [&](std::ptrdiff_t r, int i) -> std::uint32_t {
        if (r < 0 || static_cast<std::size_t>(r) >= rows) return 0;
        auto ur = static_cast<std::size_t>(r);
        const int k = i - mask.begin[ur];
        if (k < 0 || static_cast<std::size_t>(k) >= signatures[ur].size()) return 0;  // a miss
        return signatures[ur][static_cast<std::size_t>(k)];
    };
    for (std::size_t r = 0; r < rows; ++r) {
        auto sr = static_cast<std::ptrdiff_t>(r);
        const int begin = mask.begin[r];
        mask.cells[r].assign(signatures[r].size(), 0);
        for (int i = begin; i < begin + static_cast<int>(signatures[r].size()); ++i) {
            // All eight neighbours: an outline that clips a cell's corner passes between its
            // ray and at least one of them (for four it can slip through).
            std::uint32_t own = sig_at(sr, i);
            bool differs = false;
            for (int dr = -1; dr <= 1 && !differs; ++dr)
                for (int di = -1; di <= 1; ++di)
                    if (sig_at(sr + dr, i + di) != own) differs = true;
            mask.cells[r][static_cast<std::size_t>(i - begin)] = differs ? 1 : 0;
        }
    }
    return mask;
}

Placement replica_placement(int view, int replica, LatticeKind kind, std::size_t group) {
    // 0.309 rad and (√2 − 1, √3 − 1): irrational, so no row of the lattice lines up with a
    // straight edge (docs/volume.md). Other lattices add a pseudo-random shift (a fixed
    // splitmix64 stream per view and replica, so runs repeat): independent, uniform shifts make
    // the lattices independent estimates, whose spread is an honest error bar. Evenly spread
    // shifts would not be: together they form a finer lattice, whose error is far below their
    // spread. Each view has its own stream: a solid that looks the same from two views (a
    // sphere) would otherwise give the same estimates twice, counted as independent.
    const bool rotated = kind == LatticeKind::rotated;
    Placement p;
    p.angle = rotated ? 0.309 : 0.0;
    const bool shifted = view > 0 || replica != 0 || group > 0;
    const std::uint64_t stream =
        replica >= 0 ? static_cast<std::uint64_t>(replica) : 0x9111070000000000ull;
    // The groups' streams start far apart in splitmix64's sequence (an odd multiplier other
    // than its own step), so no two of them share shifts.
    auto next = [state = 0x5eed0000ull + stream + (static_cast<std::uint64_t>(view) << 32) +
                         static_cast<std::uint64_t>(group) * 0xD1B54A32D192ED03ull]() mutable {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
    };
    double u = shifted ? next() : 0.0;
    double v = shifted ? next() : 0.0;
    p.offset.x = std::fmod((rotated ? std::sqrt(2.0) - 1.0 : 0.5) + u, 1.0);
    p.offset.y = std::fmod((rotated ? std::sqrt(3.0) - 1.0 : 0.5) + v, 1.0);
    return p;
}

}  // namespace strahl

// Casting one lattice of volume rays and summing what they saw.
#include "volume/estimate.h"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/cancel.h"
#include "core/diag.h"
#include "core/parallel.h"
#include "render/intersect.h"
#include "volume/solid_angle.h"

namespace strahl {

namespace {

/// The cells of one view's lattice, row by row. Parallel: the points h·R(angle)·(i + ox,
/// j + oy) that lie in the window, each standing for an h × h square (a rotated cell); central:
/// the nx × ny pixels of the image rectangle, the ray at `offset` within each.
class Lattice {
public:
    Lattice(const VolumeView& view, const EstimateOptions& o) : view_(view), o_(o) {
        double longer = 2.0 * std::max(view.half_width, view.half_height);
        if (view.projection == VolumeProjection::parallel) {
            h_ = longer / o.rays;
            cos_ = std::cos(o.angle);
            sin_ = std::sin(o.angle);
            // Every lattice point in the window lies within its circumscribed circle.
            double reach = std::hypot(view.half_width, view.half_height) / h_ + 2.0;
            half_rows_ = static_cast<int>(std::ceil(reach));
            rows_ = static_cast<std::size_t>(2 * half_rows_ + 1);
        } else {
            nx_ =
                std::max(1, static_cast<int>(std::lround(2.0 * view.half_width / longer * o.rays)));
            ny_ = std::max(1,
                           static_cast<int>(std::lround(2.0 * view.half_height / longer * o.rays)));
            px_ = 2.0 * view.half_width / nx_;
            py_ = 2.0 * view.half_height / ny_;
            // The pixel grid is shifted by `offset` pixels: one more column and row keep the
            // image covered (past its border there is nothing, as the guard rail checks).
            ++nx_;
            ++ny_;
            rows_ = static_cast<std::size_t>(ny_);
        }
    }

    bool parallel() const { return view_.projection == VolumeProjection::parallel; }
    std::size_t rows() const { return rows_; }

    /// The cells [begin, end) of row r.
    void row_range(std::size_t r, int& begin, int& end) const {
        if (!parallel()) {
            begin = 0;
            end = nx_;
            return;
        }
        double v = static_cast<double>(static_cast<int>(r) - half_rows_) + o_.offset.y;
        // x = h(cos·u − sin·v) in [−hw, hw] and y = h(sin·u + cos·v) in [−hh, hh], u = i + ox.
        double lo = -kInfinity, hi = kInfinity;
        clip(cos_, -sin_ * v, view_.half_width / h_, lo, hi);
        clip(sin_, cos_ * v, view_.half_height / h_, lo, hi);
        begin = static_cast<int>(std::ceil(lo - o_.offset.x));
        end = static_cast<int>(std::floor(hi - o_.offset.x)) + 1;
        if (end < begin) end = begin;
    }

    /// The ray through sub-cell (a, b) of `split` × `split` in cell (i, row r), and its weight:
    /// the area it stands for (parallel) or its solid angle (central).
    void cell_ray(std::size_t r, int i, int a, int b, int split, Ray& ray, double& weight) const {
        double sub = 1.0 / split;
        double du = (a + 0.5) * sub - 0.5, dv = (b + 0.5) * sub - 0.5;
        if (parallel()) {
            double u = i + o_.offset.x + du;
            double v = static_cast<double>(static_cast<int>(r) - half_rows_) + o_.offset.y + dv;
            double x = h_ * (cos_ * u - sin_ * v), y = h_ * (sin_ * u + cos_ * v);
            ray = Ray{view_.origin + x * view_.right + y * view_.up, view_.forward};
            weight = h_ * h_ * sub * sub;
            return;
        }
        // Central: the sub-pixel's rectangle on the image plane, x to the right, y up, the ray
        // through its middle. (A ray off the middle would cost an order of convergence: the
        // solid angle per unit of image area, cos³θ, varies across the image.)
        double x0 = -view_.half_width - o_.offset.x * px_ + (i + a * sub) * px_;
        double y0 =
            -view_.half_height - o_.offset.y * py_ + (static_cast<double>(r) + b * sub) * py_;
        double sx = px_ * sub, sy = py_ * sub;
        double x = x0 + 0.5 * sx, y = y0 + 0.5 * sy;
        ray = Ray{view_.origin, view_.forward + x * view_.right + y * view_.up};
        weight = o_.weights == CentralWeights::exact
                     ? rectangle_solid_angle(x0, x0 + sx, y0, y0 + sy)
                     : px_ * py_ * sub * sub;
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
    /// Narrows [lo, hi] to the u with |a·u + b| <= limit.
    static void clip(double a, double b, double limit, double& lo, double& hi) {
        if (std::abs(a) < 1e-15) {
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
    int nx_ = 0, ny_ = 0;
    double px_ = 0.0, py_ = 0.0;
};

/// What went wrong on a ray, kept per row so the first one (in row order) is reported
/// whatever the thread count.
enum class Problem { none, eye_inside, behind_eye, open_surface };

struct RowResult {
    std::uint64_t open_rays = 0;
    double volume = 0.0;
    double signed_volume = 0.0;
    Vec3 moment{0.0};
    std::uint64_t rays = 0;
    std::uint64_t refined = 0;
    SegmentCounts counts;
    Problem problem = Problem::none;
    int problem_prim = -1;
};

struct Scratch {
    CrossingList crossings;
    LineSegments line;
    CrossingList packet[kMaxPacket];  ///< the crossings of a packet of neighbouring lines
};

/// A cell's signature for adaptive refinement: which boundaries its ray crossed.
std::uint32_t signature(const CrossingList& crossings) {
    std::uint32_t h = 0;
    for (const Crossing& c : crossings)
        if (c.kind != CrossingKind::touch)
            h = h * 0x9E3779B1u + static_cast<std::uint32_t>(c.prim + 1) * 2u +
                (c.kind == CrossingKind::enter ? 1u : 0u);
    return h;
}

/// Adds what one ray saw (its sorted crossings), times `weight` and `sign`, to `row` (sign -1
/// takes a coarse ray back out when adaptive refinement replaces its cell). Returns its
/// signature.
std::uint32_t add_ray(const MeasuredSolids& solids, const EstimateOptions& o, const Ray& ray,
                      const CrossingList& crossings, double weight, bool parallel, double sign,
                      Scratch& s, RowResult& row) {
    inside_segments(crossings, o.rule, solids.surface_prim, s.line);
    ++row.rays;
    if (sign > 0.0) count_categories(crossings, s.line, row.counts);
    auto flag = [&](Problem p) {
        if (row.problem != Problem::none) return;
        row.problem = p;
        for (const Crossing& c : crossings)
            if (c.kind != CrossingKind::touch) {
                row.problem_prim = c.prim;
                break;
            }
    };
    if (s.line.open_end) {
        // A surface that does not close (an open mesh): the ray never leaves. Its infinite
        // last piece is dropped and the ray counted, so the report can say how many.
        ++row.open_rays;
        s.line.inside.pop_back();
        if (!s.line.windings.empty()) s.line.windings.pop_back();
    }
    double w = sign * weight;
    if (parallel) {
        // Unit direction: lengths are differences of t. ∫ x dV = A ∫ (o + t·d) dt.
        for (const Segment& seg : s.line.inside) {
            double len = seg.t_out - seg.t_in;
            row.volume += w * len;
            row.moment += w * (len * ray.origin +
                               0.5 * (seg.t_out * seg.t_out - seg.t_in * seg.t_in) * ray.dir);
        }
        for (const WindingPiece& p : s.line.windings)
            row.signed_volume += w * p.winding * (p.t_out - p.t_in);
    } else {
        if (s.line.origin_inside) {
            flag(Problem::eye_inside);
            return 0;
        }
        if (!s.line.inside.empty() && s.line.inside.front().t_in < 0.0) {
            flag(Problem::behind_eye);
            return 0;
        }
        // Distances from the eye: d = t·|dir|. The pyramid of solid angle ω holds ω/3·d³
        // up to distance d, with its centroid at 3/4 of the way along the ray.
        double len = glm::length(ray.dir);
        Vec3 unit = ray.dir / len;
        for (const Segment& seg : s.line.inside) {
            double d0 = seg.t_in * len, d1 = seg.t_out * len;
            double cubes = d1 * d1 * d1 - d0 * d0 * d0;
            double fourths = d1 * d1 * d1 * d1 - d0 * d0 * d0 * d0;
            row.volume += w * cubes / 3.0;
            row.moment += w * (cubes / 3.0 * ray.origin + fourths / 4.0 * unit);
        }
        for (const WindingPiece& p : s.line.windings) {
            double d0 = p.t_in * len, d1 = p.t_out * len;
            row.signed_volume += w * p.winding * (d1 * d1 * d1 - d0 * d0 * d0) / 3.0;
        }
    }
    return signature(crossings);
}

/// Casts one ray and adds what it saw (add_ray).
std::uint32_t cast(const MeasuredSolids& solids, const EstimateOptions& o, const Ray& ray,
                   double weight, bool parallel, double sign, Scratch& s, RowResult& row) {
    all_crossings(solids.scene, &solids.bvh, ray, s.crossings);
    return add_ray(solids, o, ray, s.crossings, weight, parallel, sign, s, row);
}

/// "'lens'", or "the sphere" for an unnamed one: the error is placed at its statement.
std::string describe_solid(const MeasuredSolids& solids, int prim) {
    if (prim < 0) return "a solid";
    const Primitive& p = solids.scene.primitives[static_cast<size_t>(prim)];
    if (!p.name.empty()) return fmt::format("'{}'", p.name);
    return fmt::format("the {}", shape_name(p.shape));
}

/// Bad input about a solid, at the statement that made it ("a.scene:3:1: error: ...").
InputError solid_error(const MeasuredSolids& solids, int prim, const std::string& message) {
    if (prim < 0) return InputError(message);
    return InputError(solids.scene.primitives[static_cast<size_t>(prim)].loc, message);
}

[[noreturn]] void throw_problem(const MeasuredSolids& solids, Problem p, int prim) {
    std::string name = describe_solid(solids, prim);
    if (p == Problem::eye_inside)
        throw solid_error(
            solids, prim,
            fmt::format("the camera is inside {}: central projection needs the eye outside every "
                        "solid (move the camera out, or use --projection parallel)",
                        name));
    throw solid_error(
        solids, prim,
        fmt::format("{} lies behind the camera: central projection sees only what is in front "
                    "of the eye (turn the camera, or use --projection parallel)",
                    name));
}

}  // namespace

Estimate estimate_volume(const MeasuredSolids& solids, const VolumeView& view,
                         const EstimateOptions& options) {
    auto start = std::chrono::steady_clock::now();
    Lattice lattice(view, options);
    const bool parallel = lattice.parallel();

    // Guard rails first. The eye must be outside every solid: a line through it tells.
    if (!parallel) {
        Scratch s;
        RowResult probe;
        cast(solids, options, Ray{view.origin, view.forward}, 0.0, false, 1.0, s, probe);
        if (probe.problem == Problem::eye_inside)
            throw_problem(solids, probe.problem, probe.problem_prim);
    }
    // The object must lie wholly inside the view.
    {
        CrossingList crossings;
        for (const Ray& ray : lattice.border_rays()) {
            all_crossings(solids.scene, &solids.bvh, ray, crossings);
            if (crossings.empty()) continue;
            const int prim = crossings[0].prim;
            const char* hint =
                view.scene_camera
                    ? "widen the camera's view or move it back, or let strahl fit a view by "
                      "leaving out --camera scene"
                    : "widen the view with --margin";
            throw solid_error(
                solids, prim,
                fmt::format("{} is not wholly inside the view: a ray on the border "
                            "of the {} meets it ({})",
                            describe_solid(solids, prim), parallel ? "window" : "image", hint));
        }
    }

    const std::size_t rows = lattice.rows();
    const int workers = worker_count(options.threads);
    std::vector<Scratch> scratch(static_cast<size_t>(workers));
    std::vector<RowResult> results(rows);
    // Adaptive refinement needs every cell's signature before it can compare neighbours.
    std::vector<std::vector<std::uint32_t>> signatures(options.adaptive ? rows : 0);
    std::vector<int> row_begin(rows), row_end(rows);
    for (std::size_t r = 0; r < rows; ++r) lattice.row_range(r, row_begin[r], row_end[r]);

    auto progress = [&](double base, double share) {
        return [&options, base, share](double f) {
            if (options.on_progress) options.on_progress(base + share * f);
        };
    };
    const double first_share = options.adaptive ? 0.5 : 1.0;
    parallel_for(
        rows, options.threads,
        [&](std::size_t r, int worker) {
            throw_if_cancelled(options.cancel);
            Scratch& s = scratch[static_cast<size_t>(worker)];
            RowResult& row = results[r];
            if (options.adaptive)
                signatures[r].resize(static_cast<size_t>(row_end[r] - row_begin[r]));
            // Neighbours along the row walk the trees together, then add up in order.
            for (int i0 = row_begin[r]; i0 < row_end[r]; i0 += kMaxPacket) {
                const int n = std::min(kMaxPacket, row_end[r] - i0);
                Ray rays[kMaxPacket];
                double weights[kMaxPacket];
                CrossingList* lists[kMaxPacket];
                for (int k = 0; k < n; ++k) {
                    lattice.cell_ray(r, i0 + k, 0, 0, 1, rays[k], weights[k]);
                    lists[k] = &s.packet[k];
                }
                all_crossings(solids.scene, &solids.bvh, rays, n, lists);
                for (int k = 0; k < n; ++k) {
                    std::uint32_t sig = add_ray(solids, options, rays[k], s.packet[k], weights[k],
                                                parallel, 1.0, s, row);
                    if (options.adaptive)
                        signatures[r][static_cast<size_t>(i0 + k - row_begin[r])] = sig;
                }
            }
        },
        progress(0.0, first_share));

    if (options.adaptive) {
        auto sig_at = [&](std::ptrdiff_t r, int i) -> std::uint32_t {
            if (r < 0 || static_cast<std::size_t>(r) >= rows) return 0;
            auto ur = static_cast<std::size_t>(r);
            if (i < row_begin[ur] || i >= row_end[ur]) return 0;  // outside the window: a miss
            return signatures[ur][static_cast<size_t>(i - row_begin[ur])];
        };
        const int split = std::max(2, options.split);
        parallel_for(
            rows, options.threads,
            [&](std::size_t r, int worker) {
                throw_if_cancelled(options.cancel);
                Scratch& s = scratch[static_cast<size_t>(worker)];
                RowResult& row = results[r];
                auto sr = static_cast<std::ptrdiff_t>(r);
                for (int i = row_begin[r]; i < row_end[r]; ++i) {
                    // All eight neighbours: an outline that clips a cell's corner passes
                    // between its ray and at least one of them (for 4 it can slip through).
                    std::uint32_t own = sig_at(sr, i);
                    bool differs = false;
                    for (int dr = -1; dr <= 1 && !differs; ++dr)
                        for (int di = -1; di <= 1; ++di)
                            if (sig_at(sr + dr, i + di) != own) differs = true;
                    if (!differs) continue;
                    // The cell straddles a silhouette or an edge: its one ray is replaced by
                    // split × split rays over the same cell.
                    ++row.refined;
                    Ray ray;
                    double weight;
                    lattice.cell_ray(r, i, 0, 0, 1, ray, weight);
                    cast(solids, options, ray, weight, parallel, -1.0, s, row);
                    for (int b = 0; b < split; ++b)
                        for (int a = 0; a < split; ++a) {
                            lattice.cell_ray(r, i, a, b, split, ray, weight);
                            cast(solids, options, ray, weight, parallel, 1.0, s, row);
                        }
                }
            },
            progress(first_share, 1.0 - first_share));
    }

    Estimate e;
    for (const RowResult& row : results) {
        if (row.problem != Problem::none) throw_problem(solids, row.problem, row.problem_prim);
        e.volume += row.volume;
        e.open_rays += row.open_rays;
        e.signed_volume += row.signed_volume;
        e.moment += row.moment;
        e.rays += row.rays;
        e.refined_cells += row.refined;
        e.counts += row.counts;
    }
    e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return e;
}

void replica_placement(int view, int replica, LatticeKind kind, double& angle, Vec2& offset) {
    // 0.309 rad and (√2 − 1, √3 − 1): irrational, so no row of the lattice lines up with a
    // straight edge (docs/volume.md). Other lattices add a pseudo-random shift (a fixed
    // splitmix64 stream per view and replica, so runs repeat): independent, uniform shifts make
    // the lattices independent estimates, whose spread is an honest error bar. Evenly spread
    // shifts would not be: together they form a finer lattice, whose error is far below their
    // spread. Each view has its own stream: a solid that looks the same from two views (a
    // sphere) would otherwise give the same estimates twice, counted as independent.
    const bool rotated = kind == LatticeKind::rotated;
    angle = rotated ? 0.309 : 0.0;
    const bool shifted = view > 0 || replica > 0;
    auto next = [state = 0x5eed0000ull + static_cast<std::uint64_t>(replica) +
                         (static_cast<std::uint64_t>(view) << 32)]() mutable {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
    };
    double u = shifted ? next() : 0.0;
    double v = shifted ? next() : 0.0;
    offset.x = std::fmod((rotated ? std::sqrt(2.0) - 1.0 : 0.5) + u, 1.0);
    offset.y = std::fmod((rotated ? std::sqrt(3.0) - 1.0 : 0.5) + v, 1.0);
}

}  // namespace strahl

// Choosing the solids, fitting a window to each group of them, running the estimates, and the
// statistics over views and replicas.
#include "volume/measure.h"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/diag.h"
#include "core/numeric.h"
#include "core/parallel.h"
#include "geometry/support.h"
#include "intersect/scene_bvh.h"
#include "mesh/mesh_analysis.h"
#include "volume/exact_volume.h"
#include "volume/groups.h"

namespace strahl {

namespace {

double mean(const std::vector<double>& v) {
    double sum = 0.0;
    for (double x : v) sum += x;
    return sum / static_cast<double>(v.size());
}

/// The standard error of the mean of independent estimates.
double standard_error(const std::vector<double>& v) {
    if (v.size() < 2) return 0.0;
    double m = mean(v), ss = 0.0;
    for (double x : v) ss += (x - m) * (x - m);
    return std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
}

/// Half the diagonal of the solids' box: the size the groups share the rays by.
double half_diagonal(const Primitives& solids) {
    Bounds box;
    for (const Primitive& p : solids) box.expand(bounds(p.shape));
    return 0.5 * glm::length(box.extent());
}

/// Solids measured together in windows of their own: a scene holding only them, its tree, and
/// one window per view.
struct Group {
    Scene scene;
    Bvh bvh;
    std::vector<std::size_t> members;  ///< indices into the selection's primitives
    std::vector<VolumeView> views;
    double size = 0.0;
};

/// Every view × replica estimate at one lattice size.
struct Level {
    int n = 0;
    std::vector<double> totals;        ///< per view and replica
    std::array<double, 4> quarters{};  ///< the interleaved sub-lattices, summed over everything
    std::vector<std::vector<double>> group_volumes;  ///< per group, per view and replica
    std::vector<int> group_rays;                     ///< per group, along its longer side
    double signed_sum = 0.0;
    Vec3 moment{0.0};
    std::vector<ViewResult> views;
    std::uint64_t rays = 0, refined = 0, open_rays = 0;
    SegmentCounts counts;
    std::vector<std::uint64_t> crossed;  ///< per selected solid, over every lattice
    std::vector<std::uint64_t>
        fewest;  ///< per selected solid, in the lattice that crossed it least
    double seconds = 0.0;
};

class Runner {
public:
    Runner(std::vector<Group>& groups, const VolumeRequest& req, std::vector<Vec3> directions,
           std::size_t solids, std::size_t units)
        : groups_(groups),
          req_(req),
          dirs_(std::move(directions)),
          solids_(solids),
          units_(static_cast<double>(units)) {
        for (const Group& g : groups_) size_sq_ += g.size * g.size;
    }

    /// The rays along group g's longer side when the whole measurement has N.
    int rays_for(const Group& g, int n) const {
        if (groups_.size() == 1) return n;
        double share = size_sq_ > 0.0 ? g.size / std::sqrt(size_sq_) : 1.0;
        return std::max(std::min(n, kMinWindowRays), static_cast<int>(std::lround(n * share)));
    }

    /// Called after each view with the solids' crossings in that view's lattices.
    std::function<void(std::size_t view, const std::vector<std::uint64_t>& crossed)> after_view;

    Level run(int n, int replicas) {
        const auto start = std::chrono::steady_clock::now();
        Level level;
        level.n = n;
        level.crossed.assign(solids_, 0);
        level.fewest.assign(solids_, std::numeric_limits<std::uint64_t>::max());
        level.group_volumes.resize(groups_.size());
        for (const Group& g : groups_) level.group_rays.push_back(rays_for(g, n));
        std::vector<RefineMask> masks(groups_.size());
        std::vector<Estimate> estimates(groups_.size());
        for (std::size_t v = 0; v < dirs_.size(); ++v) {
            std::vector<double> own;
            std::vector<std::uint64_t> view_crossed(solids_, 0);
            ViewResult vr;
            vr.direction = dirs_[v];
            for (int r = 0; r < replicas; ++r) {
                const double unit = done_++;
                auto progress = [this, unit](double f) {
                    if (req_.on_progress) req_.on_progress((unit + f) / units_);
                };
                auto estimate = [&](std::size_t gi, int threads, bool report) {
                    const Group& g = groups_[gi];
                    // No surface_prim: every primitive is a solid or a closed shell's own mesh,
                    // so no crossing of one is another's told again.
                    MeasuredSolids solids{g.scene, g.bvh, {}};
                    EstimateOptions o = options(level.group_rays[gi], threads);
                    if (req_.adaptive && r == 0) {
                        // The pilot lattice chooses the cells to refine, for every replica of
                        // this view: independent of their shifts, so they stay unbiased.
                        EstimateOptions pilot = o;
                        Placement p = replica_placement(static_cast<int>(v), -1, req_.lattice, gi);
                        pilot.angle = p.angle;
                        pilot.offset = p.offset;
                        masks[gi] = refine_mask(solids, g.views[v], pilot);
                    }
                    if (req_.adaptive) o.refine = &masks[gi];
                    Placement p = replica_placement(static_cast<int>(v), r, req_.lattice, gi);
                    o.angle = p.angle;
                    o.offset = p.offset;
                    if (report) o.on_progress = progress;
                    estimates[gi] = estimate_volume(solids, g.views[v], o);
                };
                if (groups_.size() == 1) {
                    estimate(0, req_.threads, true);
                } else {
                    // Many windows, most of them small: each is measured on one core.
                    parallel_for(
                        groups_.size(), req_.threads,
                        [&](std::size_t gi, int) { estimate(gi, 1, false); }, progress);
                }
                double total = 0.0;
                for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
                    const Group& g = groups_[gi];
                    const Estimate& e = estimates[gi];
                    total += e.volume;
                    for (std::size_t q = 0; q < 4; ++q) level.quarters[q] += e.quarters[q];
                    level.group_volumes[gi].push_back(e.volume);
                    level.signed_sum += e.signed_volume;
                    level.moment += e.moment;
                    level.rays += e.rays;
                    level.refined += e.refined_cells;
                    level.open_rays += e.open_rays;
                    level.counts += e.counts;
                    vr.rays += e.rays;
                    for (std::size_t k = 0; k < g.members.size(); ++k) {
                        view_crossed[g.members[k]] += e.crossed[k];
                        level.fewest[g.members[k]] =
                            std::min(level.fewest[g.members[k]], e.crossed[k]);
                    }
                }
                own.push_back(total);
                level.totals.push_back(total);
            }
            for (std::size_t k = 0; k < solids_; ++k) level.crossed[k] += view_crossed[k];
            if (after_view) after_view(v, view_crossed);
            vr.volume = mean(own);
            vr.std_error = standard_error(own);
            level.views.push_back(vr);
        }
        level.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return level;
    }

private:
    EstimateOptions options(int rays, int threads) const {
        EstimateOptions o;
        o.rays = rays;
        o.rule = req_.rule;
        o.weights = req_.weights;
        o.split = req_.split;
        o.threads = threads;
        o.cancel = req_.cancel;
        return o;
    }

    std::vector<Group>& groups_;
    const VolumeRequest& req_;
    std::vector<Vec3> dirs_;
    std::size_t solids_;
    double units_;
    double size_sq_ = 0.0;
    double done_ = 0.0;
};

/// The groups, each a scene of its own with its tree.
std::vector<Group> make_groups(const Scene& selected,
                               const std::vector<std::vector<std::size_t>>& members) {
    std::vector<Group> groups(members.size());
    for (std::size_t gi = 0; gi < members.size(); ++gi) {
        Group& g = groups[gi];
        g.members = members[gi];
        g.scene.source = selected.source;
        for (std::size_t k : g.members) g.scene.primitives.push_back(selected.primitives[k]);
        g.bvh = build_bvh(g.scene.primitives);
        g.size = half_diagonal(g.scene.primitives);
    }
    return groups;
}

/// Refuses a solid the scene camera's view does not wholly hold, where its shape tells; returns
/// the solids only the rays can tell about.
std::vector<std::size_t> check_in_view(const Scene& selected, const VolumeView& view,
                                       std::size_t position, std::size_t positions) {
    std::vector<std::size_t> unknown;
    const std::string where =
        positions > 1 ? fmt::format(" from camera position {} of {}", position + 1, positions)
                      : std::string();
    const bool central = view.projection == VolumeProjection::central;
    for (std::size_t k = 0; k < selected.primitives.size(); ++k) {
        const Primitive& p = selected.primitives[k];
        switch (shape_in_view(view, p.shape)) {
            case InView::inside: break;
            case InView::unknown: unknown.push_back(k); break;
            case InView::beside:
                throw InputError(
                    p.loc, fmt::format("{} is not wholly inside the view of the scene's camera{}: "
                                       "part of it lies outside the {} (widen the camera's view "
                                       "or move it back, or let strahl fit a view by leaving out "
                                       "--camera scene)",
                                       describe_primitive(p), where, central ? "image" : "window"));
            case InView::behind: {
                if (central && contains(p.shape, view.origin))
                    throw InputError(
                        p.loc, fmt::format("the camera{} is inside {}: central projection needs "
                                           "the eye outside every solid (move the camera out, or "
                                           "leave out --camera scene to let strahl fit a parallel "
                                           "view)",
                                           where, describe_primitive(p)));
                bool wholly = true;
                for (const Vec3& c : bounds(p.shape).corners())
                    wholly = wholly && glm::dot(c - view.origin, view.forward) < 0.0;
                throw InputError(
                    p.loc, fmt::format("{} lies {}behind the {}{}: the camera sees only what is in "
                                       "front of {} (turn or move the camera, or leave out "
                                       "--camera scene)",
                                       describe_primitive(p), wholly ? "" : "partly ",
                                       central ? "camera" : "camera's plane", where,
                                       central ? "the eye" : "its plane"));
            }
        }
    }
    return unknown;
}

/// The error bar of a level: the spread of its independent estimates, or for a single lattice
/// that of its four interleaved sub-lattices. Those are evenly spread shifts of a coarser
/// lattice, not independent ones, so their mean (the lattice itself) is more accurate than their
/// spread says: the bar is safe, not tight.
double level_error(const Level& level, bool one_estimate) {
    if (!one_estimate) return standard_error(level.totals);
    return standard_error(std::vector<double>(level.quarters.begin(), level.quarters.end()));
}

/// Solids too few rays crossed: the lattices' spread may not show their error, and a solid no
/// ray met is missing from the volume, or empty.
void warn_sparse(const Scene& selected, const Level& top, VolumeReport& report) {
    std::size_t sparse = 0, fewest = 0;
    for (std::size_t k = 0; k < top.fewest.size(); ++k) {
        if (top.fewest[k] >= kMinSolidRays) continue;
        if (sparse++ == 0 || top.fewest[k] < top.fewest[fewest]) fewest = k;
    }
    if (sparse == 0) return;
    report.warnings.push_back(fmt::format(
        "{} crossed by fewer than {} rays in a lattice ({}{}, by {}): the error bar may not "
        "show {} error{}; raise --rays",
        sparse == 1 ? "1 solid was" : fmt::format("{} solids were", sparse), kMinSolidRays,
        sparse == 1 ? "" : "the fewest, ", describe_primitive(selected.primitives[fewest]),
        top.fewest[fewest], sparse == 1 ? "its" : "their",
        top.fewest[fewest] == 0
            ? ", and a solid no ray crossed is empty or thinner than the rays: then it is "
              "missing from the estimate (a cavity missed leaves it too large)"
            : ""));
}

/// The smallest area of a rectangle holding the shape's outline on the plane spanned by right
/// and up, its sides turned by any angle: a thin strip lying across the window's axes has a
/// small one, though its axis-parallel box is large. Searched on a grid of angles, then in
/// ever finer grids round the best (an outline's area is at most the rectangle's, whichever
/// angle the search ends at).
double smallest_outline_rectangle(const Shape& part, const Vec3& right, const Vec3& up) {
    auto area = [&](double angle) {
        const Vec3 u = std::cos(angle) * right + std::sin(angle) * up;
        const Vec3 v = -std::sin(angle) * right + std::cos(angle) * up;
        double w = support(part, u).reach + support(part, -u).reach;
        double h = support(part, v).reach + support(part, -v).reach;
        return w * h;
    };
    constexpr int kSteps = 90;  // over a quarter turn, which repeats the rectangles
    double best_angle = 0.0, best = area(0.0), step = 0.5 * kPi / kSteps;
    for (int k = 1; k < kSteps; ++k)
        if (double a = area(k * step); a < best) best = a, best_angle = k * step;
    for (int round = 0; round < 5; ++round) {
        const double centre = best_angle;
        step /= 10.0;
        for (int k = -10; k <= 10; ++k)
            if (double a = area(centre + k * step); a < best)
                best = a, best_angle = centre + k * step;
    }
    return best;
}

/// The rays a box of parts of the shape could be crossed by at most in the view: the area of the
/// smallest rectangle round its outline on the window (parallel), or of its box's outline's
/// bounding rectangle on the image plane (central), over a cell's.
double rays_at_most(const Shape& part, const VolumeView& view, int rays) {
    const double cell = 2.0 * std::max(view.half_width, view.half_height) / rays;
    if (view.projection == VolumeProjection::parallel)
        return smallest_outline_rectangle(part, view.right, view.up) / (cell * cell);
    Vec2 lo{kInfinity}, hi{-kInfinity};
    for (const Vec3& c : bounds(part).corners()) {
        Vec3 q = c - view.origin;
        double depth = glm::dot(q, view.forward);
        if (!(depth > 0.0)) return kInfinity;  // reaching round the eye: no bound from this
        Vec2 image{glm::dot(q, view.right) / depth, glm::dot(q, view.up) / depth};
        lo = glm::min(lo, image);
        hi = glm::max(hi, image);
    }
    return (hi.x - lo.x) * (hi.y - lo.y) / (cell * cell);
}

/// Parts of CSG solids so thin along the view that few rays can cross them (a needle seen end
/// on): the solid is crossed by many rays, and the part by none, unseen.
void warn_thin_parts(const std::vector<Group>& groups, const Level& top, VolumeReport& report) {
    std::size_t thin = 0;
    std::string first;
    double fewest = kInfinity;
    for (std::size_t gi = 0; gi < groups.size(); ++gi) {
        const Group& g = groups[gi];
        for (const Primitive& p : g.scene.primitives) {
            const auto* placed = std::get_if<Transformed>(&p.shape);
            const auto* csg = std::get_if<Csg>(placed ? placed->shape.get() : &p.shape);
            if (!csg) continue;
            for (std::size_t k = 0; k < csg->tree->leaves.size(); ++k) {
                const Shape& leaf = csg->tree->leaves[k];
                Shape part = placed ? transformed(leaf, to_world(*placed)) : leaf;
                double rays = kInfinity;
                for (const VolumeView& v : g.views)
                    rays = std::min(rays, rays_at_most(part, v, top.group_rays[gi]));
                if (!(rays < static_cast<double>(kMinSolidRays))) continue;
                if (thin++ == 0 || rays < fewest) {
                    fewest = rays;
                    first = fmt::format("the {} that is part {} of {}", shape_name(leaf), k + 1,
                                        describe_primitive(p));
                }
            }
        }
    }
    if (thin == 0) return;
    report.warnings.push_back(fmt::format(
        "{} of solids {} so thin along the view that fewer than {} rays can cross {} ({}, at "
        "most {:.2g}): such a part can be missed; raise --rays, or view it from another --dir",
        thin == 1 ? "1 part" : fmt::format("{} parts", thin), thin == 1 ? "is" : "are",
        kMinSolidRays, thin == 1 ? "it" : "each", first, fewest));
}

/// Groups so far from the origin for their size that the spacing of coordinates there may err
/// more than the error bar says (a box of size 1 at 1e11, where coordinates lie 1.5e-5 apart).
void warn_far_from_origin(const std::vector<Group>& groups, VolumeReport& report) {
    if (!(report.volume > 0.0)) return;
    const double bar = report.std_error / report.volume;
    for (const Group& g : groups) {
        Bounds box;
        for (const Primitive& p : g.scene.primitives) box.expand(bounds(p.shape));
        double far = std::max(max_abs_component(box.lo), max_abs_component(box.hi));
        double spacing = far * std::numeric_limits<double>::epsilon();
        double relative = spacing / g.size;
        if (!(relative > bar) || !(relative > kCoordinateSpacingRel)) continue;
        report.warnings.push_back(fmt::format(
            "{} lies {:.3g} from the origin, {:.3g} times its size: coordinates there lie "
            "{:.2g} apart, so its volume may be off by {:.2g} of itself, more than the error "
            "bar (move it nearer the origin)",
            describe_primitive(g.scene.primitives.front()), far, far / g.size, spacing, relative));
        return;  // the first such group says it
    }
}

std::string left_out_note(const LeftOut& l) {
    return fmt::format("left out {}: {}", l.what, l.reason);
}

}  // namespace

VolumeReport measure_volume(const Scene& scene, const VolumeRequest& req) {
    VolumeReport report;
    SolidSelection sel = select_solids(scene);
    if (!sel.unbounded.empty()) throw sel.unbounded.front();
    report.left_out = sel.left_out;
    for (const LeftOut& l : sel.left_out) report.notes.push_back(left_out_note(l));
    for (const Mended& m : sel.mended) report.notes.push_back(fmt::format("{}: {}", m.what, m.how));
    for (const std::string& e : sel.empty) report.notes.push_back(e);
    report.solids = static_cast<int>(sel.scene.primitives.size());
    if (sel.scene.primitives.empty()) {
        if (!sel.empty.empty()) {
            // Nothing but empty solids: the volume is 0, and no ray is needed to know it.
            report.error_method = "none needed: every solid is empty";
            if (req.convergence)
                report.notes.push_back(
                    "no convergence table: with every solid empty, no ray "
                    "was cast");
            return report;
        }
        std::string why = "the scene has no bounded solid";
        if (!sel.left_out.empty())
            why = fmt::format("{} left out ({}{})", sel.left_out.size(),
                              left_out_note(sel.left_out.front()),
                              sel.left_out.size() > 1 ? ", ..." : "");
        throw InputError(SourceLoc{scene.source, 0, 0},
                         fmt::format("there is nothing to measure: {}", why));
    }

    // Closed forms, where every measured solid has one.
    bool all_closed = true;
    double sum = 0.0;
    for (const Primitive& p : sel.scene.primitives) {
        if (auto v = exact_volume(p.shape)) {
            report.exact_parts.push_back({describe_primitive(p), *v});
            sum += *v;
        } else {
            all_closed = false;
        }
    }
    if (!report.exact_parts.empty()) report.exact_sum = sum;
    const std::vector<std::vector<std::size_t>> overlaps = overlap_groups(sel.scene.primitives);
    report.exact_sum_is_exact = all_closed && overlaps.size() == sel.scene.primitives.size();

    // The groups and their views: with the scene's camera one group seen from the camera (or
    // from K positions around its look_at), else a window fitted to each group of solids whose
    // boxes overlap.
    std::vector<Vec3> dirs;
    std::vector<Group> groups;
    std::vector<std::vector<std::size_t>> unknown;  // per view: solids only the rays place
    if (req.scene_camera) {
        std::vector<std::size_t> all(sel.scene.primitives.size());
        for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
        groups = make_groups(sel.scene, {all});
        std::vector<Camera> cameras = cameras_around(scene.camera, req.views);
        for (std::size_t k = 0; k < cameras.size(); ++k) {
            VolumeView v = scene_camera_view(cameras[k], scene.image.width, scene.image.height);
            unknown.push_back(check_in_view(sel.scene, v, k, cameras.size()));
            groups[0].views.push_back(v);
            dirs.push_back(v.forward);
        }
    } else {
        groups = make_groups(sel.scene, overlaps);
        dirs = req.views > 1 ? fixed_view_directions(req.views)
                             : std::vector<Vec3>{glm::normalize(req.direction)};
        for (Group& g : groups)
            for (const Vec3& d : dirs)
                g.views.push_back(
                    req.projection == VolumeProjection::parallel
                        ? fit_parallel_view(g.scene.primitives, d, req.margin)
                        : fit_central_view(g.scene.primitives, d, req.distance, req.margin));
    }
    report.projection = groups[0].views[0].projection;
    if (req.adaptive && dirs.size() * static_cast<std::size_t>(req.replicas) == 1)
        throw InputError(
            "--adaptive needs several shifted lattices to measure its error (their shared "
            "shift is what its error depends on): use --replicas 2 or more (default 4)");

    // The lattice sizes: the convergence table's powers of two, then the requested size.
    std::vector<int> sizes;
    if (req.convergence)
        for (int n = 16; n < req.rays; n *= 2) sizes.push_back(n);
    sizes.push_back(req.rays);
    const std::size_t per_level = dirs.size() * static_cast<std::size_t>(req.replicas);
    const bool one_estimate = per_level == 1;
    std::size_t units = per_level * sizes.size();
    Runner runner(groups, req, dirs, sel.scene.primitives.size(), units);
    runner.after_view = [&](std::size_t v, const std::vector<std::uint64_t>& crossed) {
        if (unknown.empty()) return;
        for (std::size_t k : unknown[v])
            if (crossed[k] == 0) {
                const Primitive& p = sel.scene.primitives[k];
                throw InputError(
                    p.loc, fmt::format("{} is not in the view of the scene's camera{}: no ray of "
                                       "it meets the solid (turn or widen the camera, or leave "
                                       "out --camera scene)",
                                       describe_primitive(p),
                                       dirs.size() > 1 ? fmt::format(" from position {} of {}",
                                                                     v + 1, dirs.size())
                                                       : std::string()));
            }
    };

    std::vector<Level> levels;
    for (int n : sizes) levels.push_back(runner.run(n, req.replicas));
    const Level& top = levels.back();

    report.volume = mean(top.totals);
    report.signed_volume = top.signed_sum / static_cast<double>(top.totals.size());
    report.views = top.views;
    report.rays = top.rays;
    report.refined_cells = top.refined;
    report.counts = top.counts;
    for (const Level& l : levels) report.seconds += l.seconds;
    if (report.volume > 0.0)
        report.centroid = top.moment / (static_cast<double>(top.totals.size()) * report.volume);
    for (std::size_t gi = 0; gi < groups.size(); ++gi) {
        const Group& g = groups[gi];
        report.groups.push_back({describe_primitive(g.scene.primitives.front()),
                                 static_cast<int>(g.members.size()), top.group_rays[gi],
                                 mean(top.group_volumes[gi]),
                                 standard_error(top.group_volumes[gi])});
    }

    report.std_error = level_error(top, one_estimate);
    if (!one_estimate)
        report.error_method =
            dirs.size() > 1
                ? fmt::format(
                      "standard error of the mean of {} estimates ({} views x {} "
                      "shifted lattices)",
                      per_level, dirs.size(), req.replicas)
                : fmt::format("standard error of the mean of {} shifted lattices", req.replicas);
    else
        report.error_method =
            "standard error of the lattice's four interleaved halves (one lattice has no spread "
            "of its own: --replicas gives independent ones)";
    if (one_estimate)
        report.warnings.push_back(
            "the error bar of one lattice is a guide, and can miss the error: its four halves "
            "are not independent, and they agree exactly where the solid looks alike from "
            "each (a solid of even thickness seen along an axis, a symmetric solid under "
            "--lattice aligned); use --replicas 4 or more for one that covers it");
    if (per_level == 2)
        report.warnings.push_back(
            "the error bar is the spread of only two estimates, a rough guide: the true error "
            "exceeds three bars in one case of five; use --replicas 4 or more");

    if (req.exact) {
        report.reference = req.exact;
        report.reference_source = "given with --exact";
    } else if (report.exact_sum && report.exact_sum_is_exact) {
        report.reference = report.exact_sum;
        report.reference_source = "the closed-form volumes";
    } else {
        report.reference = report.volume;
        report.reference_source = fmt::format("the estimate at N = {}", req.rays);
    }

    warn_sparse(sel.scene, top, report);
    warn_thin_parts(groups, top, report);
    warn_far_from_origin(groups, report);
    if (req.weights == CentralWeights::pyramid && report.projection == VolumeProjection::central)
        report.warnings.push_back(
            "the pyramid weights over-estimate every ray off the view's centre by about sec³θ "
            "(docs/volume.md, section 3): the error bar does not include that bias");
    report.open_rays = top.open_rays;
    if (top.open_rays > 0)
        report.warnings.push_back(fmt::format(
            "{} rays were still inside after their last crossing: a surface does not close, and "
            "the volume counts only the parts between entries and exits",
            top.open_rays));
    for (const MeshInfo& m : scene.meshes) {
        MeshTopology topo = analyse_topology(m.mesh);
        MeshCheck c;
        c.label = m.name.empty() ? m.file : fmt::format("'{}' ({})", m.name, m.file);
        c.triangles = m.mesh.triangles.size();
        c.open_edges = topo.open_edges;
        c.inconsistent_edges = topo.inconsistent_edges;
        c.non_manifold_edges = topo.non_manifold_edges;
        c.shells = topo.shells;
        // The divergence theorem of what was measured of it, its closed shells wound outwards;
        // and its ray cast, where the groups its shells are in hold nothing else.
        std::vector<bool> in_group(groups.size(), false);
        bool measured = false;
        for (std::size_t k = 0; k < sel.source.size(); ++k) {
            if (sel.source[k] != m.primitive) continue;
            measured = true;
            c.divergence_volume +=
                divergence_volume(surface_triangles(sel.scene.primitives[k].shape));
            for (std::size_t gi = 0; gi < groups.size(); ++gi)
                for (std::size_t member : groups[gi].members)
                    in_group[gi] = in_group[gi] || member == k;
        }
        double ray_cast = 0.0;
        bool alone = measured;
        for (std::size_t gi = 0; gi < groups.size(); ++gi) {
            if (!in_group[gi]) continue;
            ray_cast += report.groups[gi].volume;
            for (std::size_t member : groups[gi].members)
                alone = alone && sel.source[member] == m.primitive;
        }
        if (alone) c.ray_cast = ray_cast;
        report.meshes.push_back(c);
    }
    // Where the union and the winding integral part, solids overlap.
    if (req.rule == InsideRule::winding &&
        std::abs(report.signed_volume - report.volume) >
            std::max(3.0 * report.std_error, kOverlapNoteRel * std::abs(report.volume)))
        report.notes.push_back(fmt::format(
            "the solids overlap: counted once the volume is {:.9g}, the sum of the solids{} is "
            "{:.9g}{}",
            report.volume,
            scene.meshes.empty() ? "" : " (what the divergence theorem gives a mesh)",
            report.signed_volume,
            scene.meshes.empty() ? "" : " (overlapping shells, or a mesh that cuts itself)"));
    if (req.map_size > 0) {
        // The map is a picture of everything measured, in one view: the first.
        Bvh bvh = build_bvh(sel.scene.primitives);
        MeasuredSolids all{sel.scene, bvh, {}};
        VolumeView view =
            req.scene_camera ? groups[0].views[0]
            : req.projection == VolumeProjection::parallel
                ? fit_parallel_view(sel.scene.primitives, dirs[0], req.margin)
                : fit_central_view(sel.scene.primitives, dirs[0], req.distance, req.margin);
        report.map = thickness_map(all, view, req.map_size, req.rule, req.threads, req.cancel);
    }
    if (req.convergence)
        for (std::size_t i = 0; i < levels.size(); ++i)
            report.convergence.push_back({sizes[i], levels[i].rays, mean(levels[i].totals),
                                          level_error(levels[i], one_estimate), levels[i].seconds});
    return report;
}

}  // namespace strahl

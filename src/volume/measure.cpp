// Choosing the solids, running the estimates, and the statistics over views and replicas.
#include "volume/measure.h"

#include <fmt/core.h>

#include <cmath>

#include "accel/bvh.h"
#include "core/diag.h"
#include "mesh/mesh_analysis.h"
#include "volume/exact_volume.h"

namespace strahl {

namespace {

std::string label(const Primitive& p) {
    if (!p.name.empty()) return fmt::format("'{}'", p.name);
    return fmt::format("{} at {}", shape_name(p.shape), to_string(p.loc));
}

/// "cylinder 'pipe'", or "cylinder at a.scene:3:1" for one without a name: a label that always
/// says the kind once, for "the ..." and "left out the open ...".
std::string kind_and_label(const Primitive& p) {
    if (!p.name.empty()) return fmt::format("{} '{}'", shape_name(p.shape), p.name);
    return label(p);
}

/// The measured part of the scene: its bounded solids and its bare surfaces (which may close
/// around a volume, like a mesh); planes and open surfaces are left out with a note.
struct Selection {
    Scene scene;
    std::vector<bool> surface;
    std::vector<std::string> notes;
};

Selection select_solids(const Scene& scene) {
    Selection sel;
    sel.scene.source = scene.source;
    for (const Primitive& p : scene.primitives) {
        const Shape& base = untransformed(p.shape);  // a moved plane is still a plane
        bool is_surface = is_bare_surface(p.shape);
        if (std::holds_alternative<Plane>(base)) {
            sel.notes.push_back(fmt::format("left out the {}: a half-space has no finite volume",
                                            kind_and_label(p)));
            continue;
        }
        if (!bounds(p.shape).finite())
            throw InputError(p.loc, fmt::format("the {} is unbounded, so its volume is "
                                                "infinite (give it two ends, or leave it out)",
                                                kind_and_label(p)));
        if (!is_surface && !is_solid(p.shape)) {
            sel.notes.push_back(fmt::format(
                "left out the open {}: an open surface encloses no volume", kind_and_label(p)));
            continue;
        }
        sel.scene.primitives.push_back(p);
        sel.surface.push_back(is_surface);
    }
    if (sel.scene.primitives.empty())
        throw InputError(SourceLoc{scene.source, 0, 0},
                         "there is nothing to measure: the scene has no bounded solid");
    return sel;
}

bool boxes_disjoint(const Scene& s) {
    // Pairwise; for big scenes the question is moot (meshes have no closed form anyway).
    if (s.primitives.size() > 2000) return false;
    for (size_t i = 0; i < s.primitives.size(); ++i)
        for (size_t j = i + 1; j < s.primitives.size(); ++j)
            if (bounds(s.primitives[i].shape).overlaps(bounds(s.primitives[j].shape))) return false;
    return true;
}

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

/// Every view × replica estimate at one lattice size.
struct Level {
    std::vector<double> volumes;
    double signed_sum = 0.0;
    Vec3 moment{0.0};
    std::vector<ViewResult> views;
    std::uint64_t rays = 0, border_rays = 0, refined = 0, open_rays = 0;
    SegmentCounts counts;
    double seconds = 0.0;
};

class Runner {
public:
    Runner(const MeasuredSolids& solids, const VolumeRequest& req, std::vector<VolumeView> views,
           std::vector<Vec3> directions, int units)
        : solids_(solids),
          req_(req),
          views_(std::move(views)),
          dirs_(std::move(directions)),
          units_(units) {}

    Level run(int n, int replicas) {
        Level level;
        for (size_t v = 0; v < views_.size(); ++v) {
            std::vector<double> own;
            ViewResult vr;
            vr.direction = dirs_[v];
            for (int r = 0; r < replicas; ++r) {
                EstimateOptions o;
                o.rays = n;
                o.rule = req_.rule;
                o.weights = req_.weights;
                o.adaptive = req_.adaptive;
                o.split = req_.split;
                o.threads = req_.threads;
                o.cancel = req_.cancel;
                replica_placement(static_cast<int>(v), r, req_.lattice, o.angle, o.offset);
                int unit = done_++;
                if (req_.on_progress)
                    o.on_progress = [this, unit](double f) {
                        req_.on_progress((unit + f) / units_);
                    };
                Estimate e = estimate_volume(solids_, views_[v], o);
                own.push_back(e.volume);
                level.volumes.push_back(e.volume);
                level.signed_sum += e.signed_volume;
                level.moment += e.moment;
                level.rays += e.rays;
                level.refined += e.refined_cells;
                level.open_rays += e.open_rays;
                level.counts += e.counts;
                level.seconds += e.seconds;
                vr.rays += e.rays;
            }
            vr.volume = mean(own);
            vr.std_error = standard_error(own);
            level.views.push_back(vr);
        }
        return level;
    }

private:
    const MeasuredSolids& solids_;
    const VolumeRequest& req_;
    std::vector<VolumeView> views_;
    std::vector<Vec3> dirs_;
    int units_;
    int done_ = 0;
};

}  // namespace

VolumeReport measure_volume(const Scene& scene, const VolumeRequest& req) {
    VolumeReport report;
    Selection sel = select_solids(scene);
    report.notes = sel.notes;
    report.solids = static_cast<int>(sel.scene.primitives.size());
    Bvh bvh = build_bvh(sel.scene.primitives);
    MeasuredSolids solids{sel.scene, bvh, sel.surface};

    // Closed forms, where every measured solid has one.
    bool all_closed = true;
    double sum = 0.0;
    for (const Primitive& p : sel.scene.primitives) {
        if (auto v = exact_volume(p.shape)) {
            report.exact_parts.push_back({label(p), *v});
            sum += *v;
        } else {
            all_closed = false;
        }
    }
    if (!report.exact_parts.empty()) report.exact_sum = sum;
    report.exact_sum_is_exact = all_closed && boxes_disjoint(sel.scene);

    // The views.
    std::vector<VolumeView> views;
    std::vector<Vec3> dirs;
    if (req.scene_camera) {
        if (req.views > 1)
            throw InputError("--views needs fitted views: it cannot be used with --camera scene");
        // The scene's camera decides the projection.
        VolumeView v = scene_camera_view(scene.camera, scene.image.width, scene.image.height);
        views.push_back(v);
        dirs.push_back(v.forward);
    } else {
        dirs = req.views > 1 ? fixed_view_directions(req.views)
                             : std::vector<Vec3>{glm::normalize(req.direction)};
        for (const Vec3& d : dirs)
            views.push_back(
                req.projection == VolumeProjection::parallel
                    ? fit_parallel_view(sel.scene.primitives, d, req.margin)
                    : fit_central_view(sel.scene.primitives, d, req.distance, req.margin));
    }
    report.projection = views[0].projection;

    // The lattice sizes: the convergence table's powers of two, then the requested size.
    std::vector<int> sizes;
    if (req.convergence)
        for (int n = 16; n < req.rays; n *= 2) sizes.push_back(n);
    sizes.push_back(req.rays);
    const int per_level = static_cast<int>(views.size()) * req.replicas;
    const bool one_estimate = per_level == 1;
    // One estimate gives no spread: a lattice of half the rays per side stands in for it.
    const bool halving = one_estimate && !req.convergence;
    int units = per_level * static_cast<int>(sizes.size()) + (halving ? 1 : 0);
    Runner runner(solids, req, views, dirs, units);

    std::vector<Level> levels;
    Level half;
    if (halving) half = runner.run(std::max(2, req.rays / 2), 1);
    for (int n : sizes) levels.push_back(runner.run(n, req.replicas));
    const Level& top = levels.back();

    report.volume = mean(top.volumes);
    report.signed_volume = top.signed_sum / static_cast<double>(top.volumes.size());
    report.views = top.views;
    report.rays = top.rays;
    report.refined_cells = top.refined;
    report.counts = top.counts;
    for (const Level& l : levels) report.seconds += l.seconds;
    report.seconds += half.seconds;
    if (report.volume > 0.0)
        report.centroid = top.moment / (static_cast<double>(top.volumes.size()) * report.volume);

    if (!one_estimate) {
        report.std_error = standard_error(top.volumes);
        report.error_method =
            views.size() > 1
                ? fmt::format(
                      "standard error of the mean of {} estimates ({} views x {} "
                      "shifted lattices)",
                      per_level, views.size(), req.replicas)
                : fmt::format("standard error of the mean of {} shifted lattices", req.replicas);
    } else {
        const Level& coarse =
            req.convergence && levels.size() > 1 ? levels[levels.size() - 2] : half;
        report.std_error = std::abs(report.volume - mean(coarse.volumes)) / 3.0;
        report.error_method = fmt::format(
            "a third of the difference to a lattice of {} rays per side (the error falls like "
            "N^-2)",
            req.convergence && levels.size() > 1 ? sizes[sizes.size() - 2]
                                                 : std::max(2, req.rays / 2));
    }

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
    if (req.adaptive)
        report.notes.push_back(
            "with --adaptive the error bar is the lattices' spread, and they share the bias "
            "refinement brings to smooth outlines: it can be off by orders of magnitude either "
            "way (docs/volume.md, section 6)");
    report.open_rays = top.open_rays;
    if (top.open_rays > 0)
        report.notes.push_back(fmt::format(
            "{} rays were still inside after their last crossing: a surface does not close, and "
            "the volume counts only the parts between entries and exits",
            top.open_rays));
    for (const MeshInfo& m : scene.meshes) {
        MeshTopology topo = analyse_topology(m.mesh);
        MeshCheck c;
        c.label = m.name.empty() ? m.file : fmt::format("'{}' ({})", m.name, m.file);
        c.triangles = m.mesh.triangles.size();
        c.divergence_volume = divergence_volume(m.mesh);
        c.open_edges = topo.open_edges;
        c.inconsistent_edges = topo.inconsistent_edges;
        c.non_manifold_edges = topo.non_manifold_edges;
        c.shells = topo.shells;
        if (c.open_edges > 0)
            report.notes.push_back(fmt::format(
                "mesh {} is open: {} edges belong to one triangle only (holes), so it encloses "
                "no volume and neither value can be trusted",
                c.label, c.open_edges));
        if (c.inconsistent_edges > 0)
            report.notes.push_back(fmt::format(
                "mesh {} has inconsistent orientation: {} edges are run the same way by both "
                "their triangles (some triangles face inwards)",
                c.label, c.inconsistent_edges));
        report.meshes.push_back(c);
    }
    // Where the union and the winding integral part, solids overlap (or a mesh is inside out).
    if (req.rule == InsideRule::winding &&
        std::abs(report.signed_volume - report.volume) >
            std::max(3.0 * report.std_error, 1e-9 * std::abs(report.volume)))
        report.notes.push_back(fmt::format(
            "the solids overlap: counted once the volume is {:.9g}, the sum of the solids (what "
            "the divergence theorem gives a mesh) is {:.9g}{}",
            report.volume, report.signed_volume,
            scene.meshes.empty() ? "" : " (overlapping shells, or a mesh that cuts itself)"));
    if (req.map_size > 0)
        report.map =
            thickness_map(solids, views[0], req.map_size, req.rule, req.threads, req.cancel);
    if (req.convergence)
        for (size_t i = 0; i < levels.size(); ++i)
            report.convergence.push_back({sizes[i], levels[i].rays, mean(levels[i].volumes),
                                          standard_error(levels[i].volumes), levels[i].seconds});
    return report;
}

}  // namespace strahl

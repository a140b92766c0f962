// `strahl volume SCENE`: measure the solids of a scene by ray casting and print the report, as
// text or as JSON (docs/volume.md describes the method and every option).
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/flag_checks.h"
#include "app/interrupt.h"
#include "app/progress.h"
#include "core/cancel.h"
#include "core/diag.h"
#include "core/limits.h"
#include "core/memory_budget.h"
#include "core/parallel.h"
#include "core/worker_pool.h"
#include "io/image_formats.h"
#include "io/image_module.h"
#include "scene/load.h"
#include "volume/map_image.h"
#include "volume/measure.h"

namespace strahl {

namespace {

struct VolumeArgs {
    std::string scene;
    std::string projection = "parallel";
    std::string weights = "exact";
    std::string count = "winding";
    std::string camera = "fitted";
    std::string lattice = "rotated";
    std::vector<double> dir;
    std::string convergence;
    std::optional<double> exact;
    std::string map;
    VolumeRequest request;
    bool json = false;
    bool quiet = false;
    /// The flags that only some views or modes use, to refuse them where they would be ignored.
    const CLI::Option* projection_flag = nullptr;
    const CLI::Option* split_flag = nullptr;
    const CLI::Option* margin_flag = nullptr;
    const CLI::Option* distance_flag = nullptr;
};

/// Refuses flags the request would silently ignore: each says what it applies to.
void check_flags_apply(const VolumeArgs& a) {
    const VolumeRequest& q = a.request;
    if (q.scene_camera && (a.margin_flag->count() > 0 || a.distance_flag->count() > 0))
        throw InputError(fmt::format(
            "{} sizes a fitted view, and --camera scene takes the scene's camera as it is: "
            "leave out one of them",
            a.margin_flag->count() > 0 ? "--margin" : "--distance"));
    if (!q.scene_camera && q.projection != VolumeProjection::central &&
        a.distance_flag->count() > 0)
        throw InputError(
            "--distance places the camera of a central view: add --projection central, or "
            "leave it out");
    if (!q.adaptive && a.split_flag->count() > 0)
        throw InputError(
            "--split sets how --adaptive refines a cell: add --adaptive, or leave it out");
    if (q.views > 1 && !a.dir.empty())
        throw InputError(fmt::format(
            "--views {} takes {} fixed directions (the default one, then a spiral), and --dir "
            "sets the one direction of a single view: leave out one of them",
            q.views, q.views));
}

SegmentCategory category(int i) {
    return static_cast<SegmentCategory>(i);
}

/// "entry to exit with touches between" → "entry_to_exit_with_touches_between".
std::string json_key(SegmentCategory c) {
    std::string key = to_string(c);
    std::replace(key.begin(), key.end(), ' ', '_');
    return key;
}

/// 1234567 → "1,234,567".
std::string grouped(std::uint64_t n) {
    std::string digits = std::to_string(n), out;
    for (size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return out;
}

std::string vec3(const Vec3& v) {
    return fmt::format("({:.6f}, {:.6f}, {:.6f})", v.x, v.y, v.z);
}

void print_text(const VolumeArgs& a, const VolumeReport& r) {
    const VolumeRequest& q = a.request;
    fmt::print("strahl volume: {}\n", a.scene);
    fmt::print(
        "  solids        {} measured{}\n", r.solids,
        r.left_out.empty() ? "" : fmt::format(", {} left out (see the notes)", r.left_out.size()));
    std::string projection =
        r.projection == VolumeProjection::parallel
            ? "parallel projection"
            : fmt::format("central projection ({} weights)", q.weights == CentralWeights::exact
                                                                 ? "exact solid-angle"
                                                                 : "pyramid, biased");
    fmt::print(
        "  method        {}, {} rays per side, {} view{} x {} lattice{}{}, {} "
        "count\n",
        projection, q.rays, r.views.size(), r.views.size() == 1 ? "" : "s", q.replicas,
        q.replicas == 1 ? "" : "s", q.adaptive ? ", adaptive" : "",
        q.rule == InsideRule::winding ? "winding" : "parity");
    fmt::print("  volume        {:.9g} ± {:.2g}\n", r.volume, r.std_error);
    fmt::print("  error         {}\n", r.error_method);
    if (r.centroid) fmt::print("  centroid      {}\n", vec3(*r.centroid));
    if (r.exact_sum) {
        fmt::print("  closed form   {:.9g} ({})\n", *r.exact_sum,
                   r.exact_sum_is_exact ? "exact: the solids do not overlap"
                   : r.exact_parts.size() < static_cast<size_t>(r.solids)
                       ? "of the solids that have one"
                       : "an upper bound: the solids' boxes overlap");
        constexpr std::size_t kShown = 8;  // all of them are in --json
        for (std::size_t i = 0; i < std::min(kShown, r.exact_parts.size()); ++i)
            fmt::print("                  {:.9g}  {}\n", r.exact_parts[i].volume,
                       r.exact_parts[i].label);
        if (r.exact_parts.size() > kShown)
            fmt::print("                  ... and {} more\n", r.exact_parts.size() - kShown);
        if (r.exact_sum_is_exact && *r.exact_sum > 0.0)
            fmt::print("  difference    {:+.2e} relative to the closed form\n",
                       r.volume / *r.exact_sum - 1.0);
    }
    if (r.groups.size() > 1) {
        // Each group has a window of its own: solids far apart are not left between the rays.
        constexpr std::size_t kShown = 8;
        fmt::print("  groups        {} windows, one for each group of solids whose boxes overlap\n",
                   r.groups.size());
        for (std::size_t i = 0; i < std::min(kShown, r.groups.size()); ++i) {
            const GroupResult& g = r.groups[i];
            fmt::print("    {:.9g} ± {:.2g}  {} solid{} from {}, {} rays per side\n", g.volume,
                       g.std_error, g.solids, g.solids == 1 ? "" : "s", g.first, g.rays);
        }
        if (r.groups.size() > kShown)
            fmt::print("    ... and {} more groups\n", r.groups.size() - kShown);
    }
    if (r.views.size() > 1) {
        fmt::print("  views\n");
        for (const ViewResult& v : r.views)
            fmt::print("    {:>+8.4f} {:>+8.4f} {:>+8.4f}   {:.9g} ± {:.2g}\n", v.direction.x,
                       v.direction.y, v.direction.z, v.volume, v.std_error);
    }
    double rate = r.seconds > 0.0 ? static_cast<double>(r.rays) / r.seconds / 1e6 : 0.0;
    fmt::print("  rays          {} in {:.3f} s ({:.1f} M rays/s){}\n", grouped(r.rays), r.seconds,
               rate, q.adaptive ? fmt::format(", {} cells refined", grouped(r.refined_cells)) : "");
    fmt::print("  segments\n");
    for (int i = 0; i < kSegmentCategories; ++i)
        fmt::print("    {:<36}{:>14}\n", to_string(category(i)), grouped(r.counts[category(i)]));
    if (!r.convergence.empty()) {
        fmt::print("  convergence (relative error against {})\n", r.reference_source);
        fmt::print("    {:>6} {:>12} {:>18} {:>10} {:>10} {:>9}\n", "N", "rays", "volume", "error",
                   "std error", "seconds");
        // Relative to a volume of 0 (every solid empty) nothing is: "-".
        const bool relative = *r.reference > 0.0;
        auto shown = [&](double x) { return relative ? fmt::format("{:.2e}", x) : "-"; };
        for (const ConvergenceRow& c : r.convergence)
            fmt::print("    {:>6} {:>12} {:>18.12g} {:>10} {:>10} {:>9.3f}\n", c.n, grouped(c.rays),
                       c.volume, shown(c.volume / *r.reference - 1.0),
                       shown(c.std_error / *r.reference), c.seconds);
    }
    for (const MeshCheck& m : r.meshes) {
        // The divergence theorem against the ray cast of the mesh alone, where there is one.
        std::string against;
        if (m.ray_cast && *m.ray_cast != 0.0)
            against = fmt::format(" ({:+.2e} from its ray cast)",
                                  m.divergence_volume / *m.ray_cast - 1.0);
        fmt::print(
            "  mesh          {}: {} triangles, divergence theorem {:.9g}{}, {} shell{}, {} open "
            "and {} inconsistent edges\n",
            m.label, m.triangles, m.divergence_volume, against, m.shells, m.shells == 1 ? "" : "s",
            m.open_edges, m.inconsistent_edges);
    }
    if (r.map)
        fmt::print("  map           wrote {} ({}x{}, thickness 0 to {:.6g})\n", a.map, r.map->width,
                   r.map->height, r.map->max);
    for (const std::string& w : r.warnings) fmt::print("  warning: {}\n", w);
    for (const std::string& n : r.notes) fmt::print("  note: {}\n", n);
}

void print_csv(const VolumeReport& r) {
    fmt::print("n,rays,volume,relative_error,relative_std_error,seconds\n");
    // Relative to a volume of 0 (every solid empty) nothing is: empty fields.
    const bool relative = *r.reference > 0.0;
    auto shown = [&](double x) { return relative ? fmt::format("{:.6e}", x) : std::string(); };
    for (const ConvergenceRow& c : r.convergence)
        fmt::print("{},{},{:.17g},{},{},{:.6f}\n", c.n, c.rays, c.volume,
                   shown(c.volume / *r.reference - 1.0), shown(c.std_error / *r.reference),
                   c.seconds);
}

void print_json(const VolumeArgs& a, const VolumeReport& r) {
    using nlohmann::json;
    const VolumeRequest& q = a.request;
    auto vec = [](const Vec3& v) { return json::array({v.x, v.y, v.z}); };
    json j;
    j["scene"] = a.scene;
    j["volume"] = r.volume;
    j["std_error"] = r.std_error;
    j["signed_volume"] = r.signed_volume;
    j["error_method"] = r.error_method;
    j["rays"] = r.rays;
    j["seconds"] = r.seconds;
    j["centroid"] = r.centroid ? vec(*r.centroid) : json();
    j["solids"] = r.solids;
    j["projection"] = r.projection == VolumeProjection::parallel ? "parallel" : "central";
    j["weights"] = q.weights == CentralWeights::exact ? "exact" : "pyramid";
    j["count"] = q.rule == InsideRule::winding ? "winding" : "parity";
    j["lattice"] = q.lattice == LatticeKind::rotated ? "rotated" : "aligned";
    j["rays_per_side"] = q.rays;
    j["replicas"] = q.replicas;
    j["adaptive"] = q.adaptive;
    j["refined_cells"] = r.refined_cells;
    json views = json::array();
    for (const ViewResult& v : r.views)
        views.push_back({{"direction", vec(v.direction)},
                         {"volume", v.volume},
                         {"std_error", v.std_error},
                         {"rays", v.rays}});
    j["views"] = views;
    json segments;
    for (int i = 0; i < kSegmentCategories; ++i)
        segments[json_key(category(i))] = r.counts[category(i)];
    j["segments"] = segments;
    json exact;
    exact["parts"] = json::array();
    for (const ExactPart& p : r.exact_parts)
        exact["parts"].push_back({{"solid", p.label}, {"volume", p.volume}});
    exact["sum"] = r.exact_sum ? json(*r.exact_sum) : json();
    exact["sum_is_exact"] = r.exact_sum_is_exact;
    j["closed_form"] = exact;
    if (!r.convergence.empty()) {
        json conv = json::array();
        for (const ConvergenceRow& c : r.convergence)
            conv.push_back({{"n", c.n},
                            {"rays", c.rays},
                            {"volume", c.volume},
                            {"relative_error",
                             *r.reference > 0.0 ? json(c.volume / *r.reference - 1.0) : json()},
                            {"std_error", c.std_error},
                            {"seconds", c.seconds}});
        j["convergence"] = {
            {"reference", *r.reference}, {"reference_source", r.reference_source}, {"rows", conv}};
    }
    if (r.map)
        j["map"] = {{"file", a.map},
                    {"width", r.map->width},
                    {"height", r.map->height},
                    {"max_thickness", r.map->max}};
    json groups = json::array();
    for (const GroupResult& g : r.groups)
        groups.push_back({{"first", g.first},
                          {"solids", g.solids},
                          {"rays_per_side", g.rays},
                          {"volume", g.volume},
                          {"std_error", g.std_error}});
    j["groups"] = groups;
    json left_out = json::array();
    for (const LeftOut& l : r.left_out)
        left_out.push_back({{"what", l.what},
                            {"reason", l.reason},
                            {"at", to_string(l.loc)},
                            {"surfaces", l.surfaces},
                            {"open_edges", l.open_edges}});
    j["left_out"] = left_out;
    json meshes = json::array();
    for (const MeshCheck& m : r.meshes)
        meshes.push_back({{"mesh", m.label},
                          {"triangles", m.triangles},
                          {"divergence_volume", m.divergence_volume},
                          {"ray_cast", m.ray_cast ? json(*m.ray_cast) : json()},
                          {"shells", m.shells},
                          {"open_edges", m.open_edges},
                          {"inconsistent_edges", m.inconsistent_edges},
                          {"non_manifold_edges", m.non_manifold_edges}});
    j["meshes"] = meshes;
    j["open_rays"] = r.open_rays;
    j["notes"] = r.notes;
    j["warnings"] = r.warnings;
    fmt::print("{}\n", j.dump(2));
}

int run_volume(VolumeArgs& a) {
    VolumeRequest& q = a.request;
    q.projection =
        a.projection == "central" ? VolumeProjection::central : VolumeProjection::parallel;
    q.weights = a.weights == "pyramid" ? CentralWeights::pyramid : CentralWeights::exact;
    q.rule = a.count == "parity" ? InsideRule::parity : InsideRule::winding;
    q.scene_camera = a.camera == "scene";
    q.lattice = a.lattice == "aligned" ? LatticeKind::aligned : LatticeKind::rotated;
    q.exact = a.exact;
    q.convergence = !a.convergence.empty();
    if (!a.dir.empty()) {
        Vec3 d{a.dir[0], a.dir[1], a.dir[2]};
        // Scaled by its largest component first, so 1e300 1e300 0 does not overflow the length.
        double largest = max_abs_component(d);
        if (std::isfinite(largest) && largest > 0.0) d /= largest;
        if (!(glm::length(d) > 0.0) || !std::isfinite(glm::length(d)))
            throw InputError(
                fmt::format("--dir {} {} {} is not a direction: it must be a "
                            "non-zero vector",
                            a.dir[0], a.dir[1], a.dir[2]));
        if (q.scene_camera)
            throw InputError("--dir and --camera scene both set the view: give one of them");
        q.direction = d;
    }
    check_flags_apply(a);
    if (!(q.margin > 1.0))
        throw InputError(
            "--margin must be more than 1: the window's border rays must pass clear of the "
            "solids");
    if (a.weights == "pyramid" && q.projection != VolumeProjection::central && !q.scene_camera)
        throw InputError(
            "--weights pyramid applies to central projection: add "
            "--projection central");
    if (q.adaptive && q.rays > limits::kMaxAdaptiveRays)
        throw InputError(
            fmt::format("--adaptive keeps a signature for every ray: at most "
                        "--rays {} with it",
                        limits::kMaxAdaptiveRays));

    if (a.exact && !(std::isnormal(*a.exact) && *a.exact > 0.0))
        throw InputError(fmt::format(
            "--exact must be a positive volume from {:.3g} up (a number relative errors can be "
            "taken against), got {}",
            std::numeric_limits<double>::min(), *a.exact));
    if (a.exact && a.convergence.empty())
        throw InputError(
            "--exact gives the true volume for the errors of the convergence table: add "
            "--convergence, or leave it out");
    if (!a.map.empty()) {
        check_output_path(a.map);
        // A square map is the largest: its values (8 bytes a pixel) and the image of them.
        auto side = static_cast<std::uint64_t>(q.map_size);
        check_fits_in_memory(image_bytes(q.map_size, q.map_size) + side * side * 8,
                             fmt::format("a {}x{} thickness map", q.map_size, q.map_size),
                             "lower --map-size");
    } else {
        q.map_size = 0;
    }

    std::vector<std::string> warnings;
    Scene scene = load_scene(a.scene, &warnings, q.scene_camera);
    if (q.scene_camera && q.weights == CentralWeights::pyramid &&
        scene.camera.projection == Projection::orthographic)
        throw InputError(
            "--weights pyramid applies to central projection, and the scene's camera is "
            "orthographic (a parallel view): leave out one of them");
    if (q.scene_camera && a.projection_flag->count() > 0) {
        const bool central = scene.camera.projection == Projection::perspective;
        if (central != (q.projection == VolumeProjection::central))
            throw InputError(fmt::format(
                "--projection {} contradicts --camera scene: the scene's camera is {}, so its "
                "projection is {} (leave out one of them)",
                a.projection, central ? "perspective" : "orthographic",
                central ? "central" : "parallel"));
    }
    if (!a.map.empty()) {
        // Threads first: while the loader maps the image library, making one would wait.
        reserve_workers(worker_count(q.threads));
        start_loading_image_module();
    }
    for (const std::string& w : warnings) fmt::print(stderr, "{}\n", w);

    ProgressBar bar("measuring", !a.quiet && !a.json && ProgressBar::stderr_is_terminal());
    q.on_progress = [&](double f) { bar.update(f); };
    InterruptGuard guard;
    q.cancel = &interrupted();
    VolumeReport report;
    try {
        report = measure_volume(scene, q);
    } catch (const Cancelled&) {
        // Nothing is printed or written: half a lattice is no estimate, and an earlier map of
        // the same name stays as it was.
        bar.finish();
        fmt::print(stderr, "strahl: interrupted: nothing written\n");
        return kInterruptedExit;
    }
    bar.finish();
    if (report.map) write_image_via_module(a.map, map_image(*report.map));

    if (a.json)
        print_json(a, report);
    else if (a.convergence == "csv")
        print_csv(report);
    else if (!a.quiet)
        print_text(a, report);
    return 0;
}

}  // namespace

std::function<int()> add_volume_command(CLI::App& app) {
    auto a = std::make_shared<VolumeArgs>();
    VolumeRequest& q = a->request;
    CLI::App* cmd = app.add_subcommand(
        "volume", "Measure the volume of a scene's solids by casting rays through them");
    cmd->add_option("scene", a->scene, kSceneFileHelp)->required();
    a->projection_flag =
        cmd->add_option("--projection", a->projection,
                        "parallel: a window of parallel rays, each standing for an area (default); "
                        "central: rays from a camera, each standing for a pyramid")
            ->check(CLI::IsMember({"parallel", "central"}));
    cmd->add_option("--weights", a->weights,
                    "Central projection: exact (the solid angle each ray stands for, default) or "
                    "pyramid (the coursework's one pyramid for every ray: biased)")
        ->check(CLI::IsMember({"exact", "pyramid"}));
    cmd->add_option("--count", a->count,
                    "What is inside: winding (entries minus exits > 0, overlaps count once; "
                    "default) or parity (even-odd)")
        ->check(CLI::IsMember({"winding", "parity"}));
    cmd->add_option("--lattice", a->lattice,
                    "The lattice of rays, in the window or on the image plane: rotated (by an "
                    "irrational angle and shift, default) or aligned (rows along the window, "
                    "rays at cell centres: stalls on edges parallel to the rows; for comparison)")
        ->check(CLI::IsMember({"rotated", "aligned"}));
    cmd->add_option("--rays", q.rays, "Rays along the longer side of the window (default 1024)")
        ->transform(in_range(2, limits::kMaxVolumeRays));
    cmd->add_flag("--adaptive", q.adaptive,
                  "Cast more rays where neighbouring rays crossed different surfaces");
    a->split_flag =
        cmd->add_option("--split", q.split,
                        "Adaptive: each refined cell gets split x split rays (default 4)")
            ->transform(in_range(2, 16));
    cmd->add_option("--dir", a->dir, "View direction of a fitted view (default: oblique)")
        ->expected(3)
        ->type_name("X Y Z")
        ->transform(decimal<double>());
    cmd->add_option("--camera", a->camera,
                    "fitted: a view fitted around the solids (default); scene: the scene's "
                    "camera (its projection, position and field of view)")
        ->check(CLI::IsMember({"fitted", "scene"}));
    cmd->add_option("--views", q.views,
                    "Estimate from K fixed directions (with --camera scene: K camera positions "
                    "around its look_at) and report each, their mean and standard error "
                    "(default 1)")
        ->transform(in_range(1, limits::kMaxVolumeViews));
    cmd->add_option("--replicas", q.replicas,
                    "Shifted lattices per view, for mean and standard error (default 4)")
        ->transform(in_range(1, limits::kMaxVolumeReplicas));
    a->margin_flag =
        cmd->add_option(
               "--margin", q.margin,
               "Fitted views: the window's size over that of the solids' projected bounding box, "
               "more than 1 (default 1.05)")
            ->transform(in_range(1.0, 100.0));
    a->distance_flag = cmd->add_option("--distance", q.distance,
                                       "Fitted central views: camera distance in half-diagonals of "
                                       "the solids' box (default 3)")
                           ->transform(in_range(1.01, 1000.0));
    cmd->add_option("--convergence", a->convergence,
                    "Also estimate at N = 16, 32, ... up to --rays and print the table, as text "
                    "or csv")
        ->expected(0, 1)
        ->default_str("text")
        ->check(CLI::IsMember({"text", "csv"}));
    cmd->add_option("--exact", a->exact,
                    "The true volume, for the convergence table's errors (default: the closed "
                    "forms, where they are exact)")
        ->transform(decimal<double>());
    cmd->add_option("--map", a->map,
                    "Write the thickness map (inside length per ray, colour-mapped, with a scale "
                    "bar) of the first view to this image; the extension picks the format")
        ->check(file_name());
    q.map_size = 512;
    cmd->add_option("--map-size", q.map_size,
                    "Pixels along the thickness map's longer side (default 512)")
        ->transform(in_range(16, limits::kMaxImageSide));
    cmd->add_option("--threads", q.threads, "Worker threads (default: all cores)")
        ->transform(in_range(1, limits::kMaxThreads));
    cmd->add_flag("--json", a->json, "Print the report as JSON on stdout");
    cmd->add_flag(
        "-q,--quiet", a->quiet,
        "No progress bar and no text report (--json and --convergence csv still print theirs)");
    return [a] { return run_volume(*a); };
}

}  // namespace strahl

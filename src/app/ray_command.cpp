// `strahl ray SCENE (--from X Y Z (--dir X Y Z | --to X Y Z) | --pixel X Y [--sample K])`:
// explains one ray, crossing by crossing, as text or JSON, and draws it with --svg (docs/
// coursework.md works through the cylinder example with it).
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/flag_checks.h"
#include "core/diag.h"
#include "core/file_extension.h"
#include "core/file_output.h"
#include "core/limits.h"
#include "explain/explanation.h"
#include "explain/ray_figure.h"
#include "intersect/scene_bvh.h"
#include "scene/load.h"

namespace strahl {

namespace {

struct RayArgs {
    std::string scene;
    std::vector<double> from, dir, to;
    std::vector<int> pixel;
    int sample = 0;
    bool sample_given = false;
    std::string count = "winding";
    std::string svg;
    std::vector<std::string> only;
    bool json = false;
};

/// The scene with only the primitives labelled one of `labels` (each must name one at least).
void keep_only(Scene& scene, const std::vector<std::string>& labels) {
    for (const std::string& label : labels)
        if (std::none_of(scene.primitives.begin(), scene.primitives.end(),
                         [&](const Primitive& p) { return p.name == label; })) {
            std::string known;
            for (const Primitive& p : scene.primitives)
                if (!p.name.empty() && known.find("'" + p.name + "'") == std::string::npos)
                    known += (known.empty() ? "" : ", ") + ("'" + p.name + "'");
            throw InputError(
                fmt::format("--only '{}': no object of {} has this label ({})", label, scene.source,
                            known.empty() ? "it labels none" : "its labels: " + known));
        }
    Primitives kept;
    std::vector<long> moved_to(scene.primitives.size(), -1);
    for (size_t i = 0; i < scene.primitives.size(); ++i)
        if (std::find(labels.begin(), labels.end(), scene.primitives[i].name) != labels.end()) {
            moved_to[i] = static_cast<long>(kept.size());
            kept.push_back(std::move(scene.primitives[i]));
        }
    scene.primitives = std::move(kept);
    std::vector<MeshInfo> meshes;
    for (MeshInfo& m : scene.meshes)
        if (moved_to[m.primitive] >= 0) {
            m.primitive = static_cast<size_t>(moved_to[m.primitive]);
            meshes.push_back(std::move(m));
        }
    scene.meshes = std::move(meshes);
}

Vec3 vec_of(const std::vector<double>& v) {
    return {v[0], v[1], v[2]};
}

nlohmann::json v3(const Vec3& v) {
    return nlohmann::json::array({v.x, v.y, v.z});
}

nlohmann::json t_json(double x) {
    return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(x > 0 ? "inf" : "-inf");
}

nlohmann::json shading_json(const Scene& scene, const ShadingRecord& r, double factor) {
    using nlohmann::json;
    json j;
    j["kind"] = kind_name(r.kind);
    j["depth"] = r.depth;
    j["factor"] = factor;
    j["origin"] = v3(r.ray.origin);
    j["direction"] = v3(r.ray.dir);
    j["hit"] = r.hit;
    if (r.hit) {
        j["object"] = object_name(scene, r.prim);
        j["t"] = r.t;
        j["point"] = v3(r.point);
        j["normal"] = v3(r.normal);
        j["ambient"] = v3(r.ambient);
        json shadows = json::array();
        for (const ShadowRecord& s : r.shadows)
            shadows.push_back({{"light", s.light + 1},
                               {"light_name", scene.lights[static_cast<size_t>(s.light)].name},
                               {"n_dot_l", s.n_dot_l},
                               {"cast", s.cast},
                               {"transmission", s.transmission},
                               {"contribution", v3(s.contribution)}});
        j["shadow_rays"] = shadows;
        json children = json::array();
        for (const auto& [w, child] : r.children)
            children.push_back(shading_json(scene, *child, w));
        j["secondary"] = children;
        j["total_internal_reflection"] = r.total_internal_reflection;
        j["depth_limit"] = r.depth_limit;
    }
    j["color"] = v3(r.result);
    return j;
}

nlohmann::json pixel_json(const Scene& scene, const PixelReport& p) {
    using nlohmann::json;
    json samples = json::array();
    for (const PixelSample& s : p.samples) {
        json one{
            {"position", {s.position.x, s.position.y}}, {"hit", s.hit}, {"color", v3(s.color)}};
        if (s.hit) one["object"] = object_name(scene, s.prim);
        samples.push_back(one);
    }
    const PixelRay& r = p.explained;
    return {
        {"x", r.x},
        {"y", r.y},
        {"sample", r.sample < 0 ? json(nullptr) : json(r.sample)},
        {"samples", r.samples},
        {"position", {r.position.x, r.position.y}},
        {"image", {p.width, p.height}},
        {"projection", p.projection == Projection::perspective ? "perspective" : "orthographic"},
        {"traced", samples},
        {"color", v3(p.mean)},
        {"srgb8", {p.srgb8[0], p.srgb8[1], p.srgb8[2]}}};
}

nlohmann::json probe_json(const Probe& p) {
    return {{"equation", p.equation},
            {"constants", p.constants},
            {"frame", p.frame},
            {"local_point", v3(p.local)},
            {"value", p.value},
            {"gradient_length", p.gradient},
            {"distance_estimate",
             p.gradient > 0.0 ? nlohmann::json(p.value / p.gradient) : nlohmann::json(nullptr)}};
}

void print_json(const RayArgs& a, const Scene& scene, const Explanation& e) {
    using nlohmann::json;
    const RayPath& p = e.path;
    json j;
    j["scene"] = a.scene;
    if (e.pixel) j["pixel"] = pixel_json(scene, *e.pixel);
    j["origin"] = v3(p.ray.origin);
    j["direction"] = v3(p.ray.dir);
    json cs = json::array();
    for (const ExplainedCrossing& c : p.crossings)
        cs.push_back({{"t", t_json(c.t)},
                      {"point", v3(c.point)},
                      {"normal", v3(c.normal)},
                      {"kind", to_string(c.kind)},
                      {"object", object_name(scene, c.prim)},
                      {"probe", c.probe ? probe_json(*c.probe) : json(nullptr)}});
    j["crossings"] = cs;
    j["crossings_behind_origin"] = p.crossings_behind;
    j["starts_inside"] = p.starts_inside;
    json segs = json::array();
    for (const RayPiece& s : p.pieces) {
        char letter = sheet_letter(s.category);
        segs.push_back({{"category", to_string(s.category)},
                        {"letter", letter ? json(std::string(1, letter)) : json(nullptr)},
                        {"t0", t_json(s.t0)},
                        {"t1", t_json(s.t1)},
                        {"length", t_json(s.length)},
                        {"touches", s.touches}});
    }
    j["segments"] = segs;
    j["volume"] = {{"parallel_inside_length", p.inside_length},
                   {"central_factor", p.central_factor}};
    j["shading"] = shading_json(scene, e.shading, 1.0);
    fmt::print("{}\n", j.dump(2));
}

/// Before any work, as for images: the extension and the folder.
void check_svg_path(const std::string& path) {
    if (lowercase_extension(path) != ".svg")
        throw InputError("--svg " + path +
                         ": the figure is an SVG file: give it the extension .svg");
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    std::error_code ec;
    if (!folder.empty() && !std::filesystem::is_directory(folder, ec))
        throw InputError("cannot write '" + path + "': there is no folder '" + folder.string() +
                         "'");
}

Ray ray_from_flags(const RayArgs& a) {
    if (a.dir.empty() == a.to.empty())
        throw InputError(
            "give the ray's direction with --dir X Y Z or a second point with "
            "--to X Y Z (one of them)");
    // The scene's bound on coordinates holds for the ray too (NaN and inf included).
    for (const auto& [flag, values] :
         {std::pair{"--from", &a.from}, {"--dir", &a.dir}, {"--to", &a.to}})
        for (double v : *values)
            if (!(std::abs(v) <= limits::kMaxCoordinate))
                throw InputError(
                    fmt::format("{} {} {} {}: every number must be finite and between "
                                "-{:g} and {:g}",
                                flag, (*values)[0], (*values)[1], (*values)[2],
                                limits::kMaxCoordinate, limits::kMaxCoordinate));
    Vec3 from = vec_of(a.from);
    Vec3 dir = a.dir.empty() ? vec_of(a.to) - from : vec_of(a.dir);
    if (!(glm::length(dir) > 0.0) || !std::isfinite(glm::length(dir)))
        throw InputError(a.dir.empty() ? "--to is the same point as --from: the ray has no "
                                         "direction"
                                       : "--dir must be a non-zero vector");
    return Ray{from, dir};
}

int run_ray(const RayArgs& a) {
    const bool by_pixel = !a.pixel.empty();
    if (by_pixel == !a.from.empty())
        throw InputError(
            "give the ray with --from X Y Z and --dir or --to, or as a camera ray with --pixel "
            "X Y (one of them)");
    if (by_pixel && (!a.dir.empty() || !a.to.empty()))
        throw InputError("--pixel gives the camera's ray: --dir and --to go with --from");
    if (!by_pixel && a.sample_given)
        throw InputError("--sample picks one of a pixel's samples: it goes with --pixel");
    if (!a.svg.empty()) check_svg_path(a.svg);
    std::optional<Ray> given;
    if (!by_pixel) given = ray_from_flags(a);

    std::vector<std::string> warnings;
    Scene scene = load_scene(a.scene, &warnings, by_pixel);
    for (const std::string& w : warnings) fmt::print(stderr, "{}\n", w);
    if (!a.only.empty()) keep_only(scene, a.only);
    const InsideRule rule = a.count == "parity" ? InsideRule::parity : InsideRule::winding;
    std::string command = a.scene;
    std::optional<PixelRay> pixel;
    if (by_pixel) {
        if (a.sample_given && a.sample < 0)
            throw InputError(fmt::format("--sample {}: samples count from 0", a.sample));
        pixel = pixel_ray(scene.camera, scene.image, a.pixel[0], a.pixel[1],
                          a.sample_given ? a.sample : -1);
        command += fmt::format(" --pixel {} {}", a.pixel[0], a.pixel[1]);
        if (a.sample_given) command += fmt::format(" --sample {}", a.sample);
    }
    for (const std::string& label : a.only) command += fmt::format(" --only '{}'", label);
    Bvh bvh = build_bvh(scene.primitives);
    Explanation e = pixel ? explain_pixel(scene, bvh, scene.camera, *pixel, rule)
                          : explain_ray(scene, bvh, *given, rule);
    e.command = command;
    if (!a.svg.empty()) write_file_atomically(a.svg, ray_figure_svg(scene, bvh, e.path, command));
    if (a.json)
        print_json(a, scene, e);
    else
        fmt::print("{}", explanation_text(scene, e));
    // With --json, stdout stays one JSON document.
    if (!a.svg.empty()) fmt::print(a.json ? stderr : stdout, "wrote {}\n", a.svg);
    return 0;
}

}  // namespace

std::function<int()> add_ray_command(CLI::App& app) {
    auto a = std::make_shared<RayArgs>();
    CLI::App* cmd = app.add_subcommand(
        "ray",
        "Explain one ray: its crossings (each checked against the surface's equation), its "
        "segments by the coursework's categories, what it adds to a volume, and its shading");
    cmd->add_option("scene", a->scene, kSceneFileHelp)->required();
    cmd->add_option("--from", a->from, "The ray's origin")
        ->expected(3)
        ->type_name("X Y Z")
        ->transform(decimal<double>());
    cmd->add_option("--dir", a->dir, "Its direction (t is measured in units of it)")
        ->expected(3)
        ->type_name("X Y Z")
        ->transform(decimal<double>());
    cmd->add_option("--to", a->to,
                    "A second point: the direction is --to minus --from, so the "
                    "point is at t = 1")
        ->expected(3)
        ->type_name("X Y Z")
        ->transform(decimal<double>());
    cmd->add_option("--pixel", a->pixel,
                    "Instead of --from: the scene camera's ray through pixel (X, Y) of the "
                    "scene's image, counted from 0, x to the right and y down from the top-left "
                    "corner (as --region); without --sample the pixel's centre, where the AOVs "
                    "look")
        ->expected(2)
        ->type_name("X Y")
        ->transform(decimal<int>());
    CLI::Option* sample =
        cmd->add_option("--sample", a->sample,
                        "With --pixel: sample K of the pixel's pattern, counted from 0 (0 to the "
                        "scene's samples - 1), exactly the ray strahl render traces")
            ->type_name("K")
            ->transform(decimal<int>());
    cmd->add_option("--count", a->count, "What is inside: winding (default) or parity")
        ->check(CLI::IsMember({"winding", "parity"}));
    cmd->add_option("--svg", a->svg,
                    "Also draw the ray as an SVG figure: its crossings labelled, its segments "
                    "coloured by category with their lengths, and a view across the ray")
        ->type_name("FILE");
    cmd->add_option("--only", a->only,
                    "Keep only the objects with this label (repeat it for more): the ray is "
                    "explained, shaded and drawn as if the others were not in the scene")
        ->type_name("LABEL")
        ->allow_extra_args(false);
    cmd->add_flag("--json", a->json, "Print the explanation as JSON");
    return [a, sample] {
        a->sample_given = sample->count() > 0;
        return run_ray(*a);
    };
}

}  // namespace strahl

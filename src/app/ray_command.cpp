// `strahl ray SCENE --from X Y Z (--dir X Y Z | --to X Y Z)`: explains one ray, crossing by
// crossing, as text or JSON (docs/coursework.md works through the cylinder example with it).
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "accel/bvh.h"
#include "app/commands.h"
#include "app/flag_checks.h"
#include "core/diag.h"
#include "explain/ray_path.h"
#include "render/whitted.h"
#include "scene/limits.h"
#include "scene/load.h"

namespace strahl {

namespace {

struct RayArgs {
    std::string scene;
    std::vector<double> from, dir, to;
    std::string count = "winding";
    bool json = false;
};

std::string num(double v) {
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    // Round-off below 1e-12 of the value's scale shows as the exact number a student expects.
    double r = std::round(v * 1e9) / 1e9;
    if (std::abs(r - v) <= 1e-12 * std::max(1.0, std::abs(v))) v = r;
    return fmt::format("{:.10g}", v == 0.0 ? 0.0 : v);
}

std::string vec(const Vec3& v) {
    return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ")";
}

std::string object_name(const Scene& scene, int prim) {
    const Primitive& p = scene.primitives[static_cast<size_t>(prim)];
    if (!p.name.empty()) return fmt::format("'{}'", p.name);
    return fmt::format("{} at {}", shape_name(p.shape), to_string(p.loc));
}

/// "light 2", or "light 2 'key'" for a light with a label (lights count from 1, as in the file).
std::string light_name(const Scene& scene, int light) {
    const std::string& name = scene.lights[static_cast<size_t>(light)].name;
    return name.empty() ? fmt::format("light {}", light + 1)
                        : fmt::format("light {} '{}'", light + 1, name);
}

Vec3 vec_of(const std::vector<double>& v) {
    return {v[0], v[1], v[2]};
}

std::string rgb(const Color& c) {
    return "(" + num(c.r) + ", " + num(c.g) + ", " + num(c.b) + ")";
}

const char* kind_name(ShadingRecord::Kind k) {
    switch (k) {
        case ShadingRecord::Kind::camera: return "ray";
        case ShadingRecord::Kind::reflection: return "reflection";
        case ShadingRecord::Kind::refraction: return "refraction";
    }
    return "?";
}

void print_shading(const Scene& scene, const ShadingRecord& r, double factor, int indent) {
    std::string pad(static_cast<size_t>(indent), ' ');
    std::string head = r.kind == ShadingRecord::Kind::camera
                           ? "ray"
                           : fmt::format("{} (x {})", kind_name(r.kind), num(factor));
    if (!r.hit) {
        fmt::print("{}{} at depth {}: misses everything: background {}\n", pad, head, r.depth,
                   rgb(r.result));
        return;
    }
    const Material& m = scene.materials[static_cast<size_t>(r.material)];
    fmt::print("{}{} at depth {}: hits {} at t = {}, {} (from {}), normal {}, material {}\n", pad,
               head, r.depth, object_name(scene, r.prim), num(r.t), vec(r.point),
               r.front_face ? "outside" : "inside", vec(r.normal),
               m.name.empty() ? "(inline)" : "'" + m.name + "'");
    fmt::print("{}  ambient {}\n", pad, rgb(r.ambient));
    for (const ShadowRecord& s : r.shadows) {
        if (!s.cast) {
            fmt::print("{}  {}: N.L = {}: the surface faces away, no shadow ray\n", pad,
                       light_name(scene, s.light), num(s.n_dot_l));
            continue;
        }
        std::string fate = s.transmission <= 0.0 ? "blocked"
                           : s.transmission >= 1.0
                               ? "clear"
                               : fmt::format("{} gets through", num(s.transmission));
        fmt::print("{}  {}: N.L = {}, shadow ray along {}: {}; adds {}\n", pad,
                   light_name(scene, s.light), num(s.n_dot_l), vec(s.ray.dir), fate,
                   rgb(s.contribution));
    }
    if (r.total_internal_reflection) fmt::print("{}  total internal reflection\n", pad);
    if (r.depth_limit) fmt::print("{}  depth limit reached: no secondary rays\n", pad);
    for (const auto& [w, child] : r.children) print_shading(scene, *child, w, indent + 2);
    fmt::print("{}  = {}\n", pad, rgb(r.result));
}

void print_text(const RayArgs& a, const Scene& scene, const RayPath& p,
                const ShadingRecord& shade) {
    fmt::print("strahl ray: {}\n", a.scene);
    fmt::print("  ray           from {} along {} (t in units of this direction, |dir| = {})\n",
               vec(p.ray.origin), vec(p.ray.dir), num(glm::length(p.ray.dir)));
    fmt::print("crossings ({} along the ray{})\n", p.crossings.size(),
               p.crossings_behind > 0
                   ? fmt::format(", {} more behind its origin not shown", p.crossings_behind)
                   : "");
    if (p.crossings.empty()) fmt::print("  none\n");
    for (const ExplainedCrossing& c : p.crossings)
        fmt::print("  t = {:<14} {:<9} {:<36} normal {:<30} {}\n", num(c.t), to_string(c.kind),
                   vec(c.point), vec(c.normal), object_name(scene, c.prim));
    if (p.starts_inside) fmt::print("  (the ray starts inside a solid)\n");
    fmt::print("segments\n");
    for (const RayPiece& s : p.pieces) {
        std::string span = std::isinf(s.t1) ? fmt::format("t {} to inf", num(s.t0))
                                            : fmt::format("t {} to {}", num(s.t0), num(s.t1));
        std::string length = std::isinf(s.t1) ? "" : fmt::format("  length {}", num(s.length));
        fmt::print("  {:<36} {}{}\n", to_string(s.category), span, length);
    }
    fmt::print("volume contribution\n");
    fmt::print("  parallel      inside length {}: the ray adds {} x its cell's area\n",
               num(p.inside_length), num(p.inside_length));
    fmt::print(
        "  central       eye at the ray's origin: sum of (d_exit^3 - d_enter^3)/3 = {}: the ray "
        "adds "
        "that x its pixel's solid angle\n",
        num(p.central_factor));
    fmt::print("shading (Whitted, depth limit {})\n", scene.image.max_depth);
    print_shading(scene, shade, 1.0, 2);
}

nlohmann::json shading_json(const Scene& scene, const ShadingRecord& r, double factor) {
    using nlohmann::json;
    auto v3 = [](const Vec3& v) { return json::array({v.x, v.y, v.z}); };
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

void print_json(const RayArgs& a, const Scene& scene, const RayPath& p,
                const ShadingRecord& shade) {
    using nlohmann::json;
    auto v3 = [](const Vec3& v) { return json::array({v.x, v.y, v.z}); };
    auto t = [](double x) { return std::isfinite(x) ? json(x) : json(x > 0 ? "inf" : "-inf"); };
    json j;
    j["scene"] = a.scene;
    j["origin"] = v3(p.ray.origin);
    j["direction"] = v3(p.ray.dir);
    json cs = json::array();
    for (const ExplainedCrossing& c : p.crossings)
        cs.push_back({{"t", t(c.t)},
                      {"point", v3(c.point)},
                      {"normal", v3(c.normal)},
                      {"kind", to_string(c.kind)},
                      {"object", object_name(scene, c.prim)}});
    j["crossings"] = cs;
    j["crossings_behind_origin"] = p.crossings_behind;
    j["starts_inside"] = p.starts_inside;
    json segs = json::array();
    for (const RayPiece& s : p.pieces)
        segs.push_back({{"category", to_string(s.category)},
                        {"t0", t(s.t0)},
                        {"t1", t(s.t1)},
                        {"length", t(s.length)}});
    j["segments"] = segs;
    j["volume"] = {{"parallel_inside_length", p.inside_length},
                   {"central_factor", p.central_factor}};
    j["shading"] = shading_json(scene, shade, 1.0);
    fmt::print("{}\n", j.dump(2));
}

int run_ray(const RayArgs& a) {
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
    std::vector<std::string> warnings;
    Scene scene = load_scene(a.scene, &warnings, false);
    for (const std::string& w : warnings) fmt::print(stderr, "{}\n", w);
    Bvh bvh = build_bvh(scene.primitives);
    RayPath path = trace_ray_path(scene, bvh, Ray{from, dir},
                                  a.count == "parity" ? InsideRule::parity : InsideRule::winding);
    RayCounts counts;
    TraceContext ctx{scene, counts, &bvh};
    ShadingRecord shade;
    trace(ctx, Ray{from, dir}, 1, 1.0, &shade);
    if (a.json)
        print_json(a, scene, path, shade);
    else
        print_text(a, scene, path, shade);
    return 0;
}

}  // namespace

std::function<int()> add_ray_command(CLI::App& app) {
    auto a = std::make_shared<RayArgs>();
    CLI::App* cmd = app.add_subcommand(
        "ray", "Explain one ray: its crossings, segments and what it adds to a volume");
    cmd->add_option("scene", a->scene, kSceneFileHelp)->required();
    cmd->add_option("--from", a->from, "The ray's origin")
        ->expected(3)
        ->type_name("X Y Z")
        ->transform(decimal<double>())
        ->required();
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
    cmd->add_option("--count", a->count, "What is inside: winding (default) or parity")
        ->check(CLI::IsMember({"winding", "parity"}));
    cmd->add_flag("--json", a->json, "Print the explanation as JSON");
    return [a] { return run_ray(*a); };
}

}  // namespace strahl

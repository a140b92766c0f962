// `strahl ray SCENE --from X Y Z (--dir X Y Z | --to X Y Z)`: explains one ray, crossing by
// crossing, as text or JSON (docs/coursework.md works through the cylinder example with it).
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "accel/bvh.h"
#include "app/commands.h"
#include "core/diag.h"
#include "explain/ray_path.h"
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

Vec3 vec_of(const std::vector<double>& v) {
    return {v[0], v[1], v[2]};
}

void print_text(const RayArgs& a, const Scene& scene, const RayPath& p) {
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
        "  central       eye at the origin: sum of (d_exit^3 - d_enter^3)/3 = {}: the ray adds "
        "that x its pixel's solid angle\n",
        num(p.central_factor));
}

void print_json(const RayArgs& a, const Scene& scene, const RayPath& p) {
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
    fmt::print("{}\n", j.dump(2));
}

int run_ray(const RayArgs& a) {
    if (a.dir.empty() == a.to.empty())
        throw InputError(
            "give the ray's direction with --dir X Y Z or a second point with "
            "--to X Y Z (one of them)");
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
    if (a.json)
        print_json(a, scene, path);
    else
        print_text(a, scene, path);
    return 0;
}

}  // namespace

std::function<int()> add_ray_command(CLI::App& app) {
    auto a = std::make_shared<RayArgs>();
    CLI::App* cmd = app.add_subcommand(
        "ray", "Explain one ray: its crossings, segments and what it adds to a volume");
    cmd->add_option("scene", a->scene, "Scene file (.scene or .nff)")->required();
    cmd->add_option("--from", a->from, "The ray's origin")
        ->expected(3)
        ->type_name("X Y Z")
        ->required();
    cmd->add_option("--dir", a->dir, "Its direction (t is measured in units of it)")
        ->expected(3)
        ->type_name("X Y Z");
    cmd->add_option("--to", a->to,
                    "A second point: the direction is --to minus --from, so the "
                    "point is at t = 1")
        ->expected(3)
        ->type_name("X Y Z");
    cmd->add_option("--count", a->count, "What is inside: winding (default) or parity")
        ->check(CLI::IsMember({"winding", "parity"}));
    cmd->add_flag("--json", a->json, "Print the explanation as JSON");
    return [a] { return run_ray(*a); };
}

}  // namespace strahl

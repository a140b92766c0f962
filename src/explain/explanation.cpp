// The full explanation of one ray, and its text.
#include "explain/explanation.h"

#include <fmt/core.h>

#include <cmath>
#include <iterator>

#include "core/srgb.h"
#include "explain/number_text.h"
#include "geometry/shape.h"
#include "intersect/queries.h"
#include "render/sampling.h"
#include "render/whitted.h"

namespace strahl {

namespace {

/// A double rounded to the float the image stores. Through a volatile, because g++ 12 at -O2
/// and -O3 drops the rounding when it pairs two such conversions into one vector instruction
/// (double -> float -> double of a product became the product itself), and the explanation
/// printed a colour no image can hold, other than the same code built at -O1.
float stored_float(double v) {
    volatile float f = static_cast<float>(v);
    return f;
}

std::string num(double v) {
    return number_text(v);
}

/// A value meant to be about 0, shown as it is: its size is the point.
std::string small(double v) {
    return fmt::format("{:.3g}", v == 0.0 ? 0.0 : v);
}

std::string vec(const Vec3& v) {
    return vector_text(v);
}

std::string vec2(const Vec2& v) {
    return fmt::format("({}, {})", num(v.x), num(v.y));
}

std::string rgb(const Color& c) {
    return fmt::format("({}, {}, {})", num(c.r), num(c.g), num(c.b));
}

/// "light 2", or "light 2 'key'" for a light with a label (lights count from 1, as in the file).
std::string light_name(const Scene& scene, int light) {
    const std::string& name = scene.lights[static_cast<size_t>(light)].name;
    return name.empty() ? fmt::format("light {}", light + 1)
                        : fmt::format("light {} '{}'", light + 1, name);
}

using Out = std::back_insert_iterator<std::string>;

void shading_text(Out out, const Scene& scene, const ShadingRecord& r, double factor, int indent) {
    std::string pad(static_cast<size_t>(indent), ' ');
    std::string head = r.kind == ShadingRecord::Kind::camera
                           ? "ray"
                           : fmt::format("{} (x {})", kind_name(r.kind), num(factor));
    if (!r.hit) {
        fmt::format_to(out, "{}{} at depth {}: misses everything: background {}\n", pad, head,
                       r.depth, rgb(r.result));
        return;
    }
    const Material& m = scene.materials[static_cast<size_t>(r.material)];
    fmt::format_to(out,
                   "{}{} at depth {}: hits {} at t = {}, {} (from {}), normal {}, material {}\n",
                   pad, head, r.depth, object_name(scene, r.prim), num(r.t), vec(r.point),
                   r.front_face ? "outside" : "inside", vec(r.normal),
                   m.name.empty() ? "(inline)" : "'" + m.name + "'");
    fmt::format_to(out, "{}  ambient {}\n", pad, rgb(r.ambient));
    for (const ShadowRecord& s : r.shadows) {
        if (!s.cast) {
            fmt::format_to(out, "{}  {}: N.L = {}: the surface faces away, no shadow ray\n", pad,
                           light_name(scene, s.light), num(s.n_dot_l));
            continue;
        }
        std::string fate = s.transmission <= 0.0 ? "blocked"
                           : s.transmission >= 1.0
                               ? "clear"
                               : fmt::format("{} gets through", num(s.transmission));
        fmt::format_to(out, "{}  {}: N.L = {}, shadow ray along {}: {}; adds {}\n", pad,
                       light_name(scene, s.light), num(s.n_dot_l), vec(s.ray.dir), fate,
                       rgb(s.contribution));
    }
    if (r.total_internal_reflection) fmt::format_to(out, "{}  total internal reflection\n", pad);
    if (r.depth_limit) fmt::format_to(out, "{}  depth limit reached: no secondary rays\n", pad);
    for (const auto& [w, child] : r.children) shading_text(out, scene, *child, w, indent + 2);
    fmt::format_to(out, "{}  = {}\n", pad, rgb(r.result));
}

void pixel_head(Out out, const PixelReport& p) {
    const PixelRay& r = p.explained;
    std::string which =
        r.sample < 0
            ? fmt::format("its centre {}, where the AOVs look{}", vec2(r.position),
                          r.samples > 1 ? fmt::format("; --sample 0 to {} picks one of the "
                                                      "render's {} samples",
                                                      r.samples - 1, r.samples)
                                        : ", the render's one sample")
            : fmt::format("sample {} of {} (counted from 0), at {}", r.sample, r.samples,
                          vec2(r.position));
    fmt::format_to(out, "  pixel         ({}, {}) of {}x{} through the {} camera: {}\n", r.x, r.y,
                   p.width, p.height,
                   p.projection == Projection::perspective ? "perspective" : "orthographic", which);
}

void pixel_samples_text(Out out, const Scene& scene, const PixelReport& p) {
    const PixelRay& r = p.explained;
    fmt::format_to(out, "pixel ({}, {}) as rendered: the mean of its {} sample{}\n", r.x, r.y,
                   p.samples.size(), p.samples.size() == 1 ? "" : "s");
    for (size_t k = 0; k < p.samples.size(); ++k) {
        const PixelSample& s = p.samples[k];
        fmt::format_to(out, "  sample {} at {}: {}, {}\n", k, vec2(s.position),
                       s.hit ? "hits " + object_name(scene, s.prim) : std::string("misses"),
                       rgb(s.color));
    }
    bool clipped = p.mean.r > 1.0 || p.mean.g > 1.0 || p.mean.b > 1.0;
    fmt::format_to(out, "  = {}: 8-bit sRGB ({}, {}, {}){}\n", rgb(p.mean), p.srgb8[0], p.srgb8[1],
                   p.srgb8[2],
                   clipped ? " (above 1 clips to 255 in an 8-bit file; an EXR keeps it)" : "");
}

void probe_text(Out out, const Probe& p) {
    fmt::format_to(out, "      probe     F = {} with {} ({})\n", p.equation, p.constants, p.frame);
    std::string distance =
        p.gradient > 0.0
            ? fmt::format(", about {} from the surface (F / |grad F|)", small(p.value / p.gradient))
            : "";
    fmt::format_to(out, "                F{} = {}{}\n", vec(p.local), small(p.value), distance);
}

}  // namespace

std::string object_name(const Scene& scene, int prim) {
    const Primitive& p = scene.primitives[static_cast<size_t>(prim)];
    if (!p.name.empty()) return fmt::format("'{}'", p.name);
    return fmt::format("{} at {}", shape_name(p.shape), to_string(p.loc));
}

const char* kind_name(ShadingRecord::Kind k) {
    switch (k) {
        case ShadingRecord::Kind::camera: return "ray";
        case ShadingRecord::Kind::reflection: return "reflection";
        case ShadingRecord::Kind::refraction: return "refraction";
    }
    return "?";
}

Explanation explain_ray(const Scene& scene, const Bvh& bvh, const Ray& ray, InsideRule rule) {
    Explanation e;
    e.path = trace_ray_path(scene, bvh, ray, rule);
    RayCounts counts;
    TraceContext ctx{scene, counts, &bvh};
    trace(ctx, ray, 1, 1.0, &e.shading);
    e.max_depth = scene.image.max_depth;
    return e;
}

Explanation explain_pixel(const Scene& scene, const Bvh& bvh, const Camera& camera,
                          const PixelRay& pixel, InsideRule rule) {
    Explanation e = explain_ray(scene, bvh, pixel.ray, rule);
    const ImageSettings& image = scene.image;
    PixelReport report;
    report.explained = pixel;
    report.projection = camera.projection;
    report.width = image.width;
    report.height = image.height;
    // As render() does it: the pattern's rays in packets through trace_rays, added up in
    // their order and scaled by 1/n, then stored as floats.
    const std::vector<Vec2> pattern = pixel_samples(image.samples);
    std::vector<Ray> rays;
    for (size_t k = 0; k < pattern.size(); ++k)
        rays.push_back(pixel_ray(camera, image, pixel.x, pixel.y, static_cast<int>(k)).ray);
    std::vector<Color> colors(rays.size());
    std::vector<std::int32_t> occluders(kShadowCacheEntries, -1);
    RayCounts counts;
    TraceContext ctx{scene, counts, &bvh, occluders.data()};
    double weights[kRayPacket];
    std::fill(weights, weights + kRayPacket, 1.0);
    for (size_t k = 0; k < rays.size(); k += kRayPacket) {
        int n = static_cast<int>(std::min<size_t>(kRayPacket, rays.size() - k));
        trace_rays(ctx, rays.data() + k, n, 1, weights, colors.data() + k);
    }
    Color sum{0.0};
    for (size_t k = 0; k < rays.size(); ++k) {
        PixelSample s;
        s.position = Vec2{pixel.x + pattern[k].x, pixel.y + pattern[k].y};
        s.color = colors[k];
        if (auto hit = closest_hit(scene, &bvh, rays[k], Range::forward())) {
            s.hit = true;
            s.prim = hit->prim;
        }
        sum += colors[k];
        report.samples.push_back(s);
    }
    Color mean = sum * (1.0 / static_cast<double>(rays.size()));
    const float stored[3] = {stored_float(mean.r), stored_float(mean.g), stored_float(mean.b)};
    report.mean = Color{stored[0], stored[1], stored[2]};
    for (int c = 0; c < 3; ++c)
        report.srgb8[c] =
            static_cast<unsigned char>(std::lround(255.0f * srgb_from_linear(stored[c])));
    e.pixel = std::move(report);
    return e;
}

std::string explanation_text(const Scene& scene, const Explanation& e) {
    std::string text;
    Out out(text);
    const RayPath& p = e.path;
    fmt::format_to(out, "strahl ray: {}\n", e.command);
    if (e.pixel) pixel_head(out, *e.pixel);
    fmt::format_to(out,
                   "  ray           from {} along {} (t in units of this direction, |dir| = {})\n",
                   vec(p.ray.origin), vec(p.ray.dir), num(glm::length(p.ray.dir)));
    fmt::format_to(out, "crossings ({} along the ray{})\n", p.crossings.size(),
                   p.crossings_behind > 0
                       ? fmt::format(", {} more behind its origin not shown", p.crossings_behind)
                       : "");
    if (p.crossings.empty()) fmt::format_to(out, "  none\n");
    for (const ExplainedCrossing& c : p.crossings) {
        // An unbounded solid that the whole line lies in is left at infinity, at no point.
        if (!std::isfinite(c.t)) {
            fmt::format_to(out, "  t = {:<14} {:<9} {:<36} {}\n", num(c.t), to_string(c.kind),
                           "at infinity", object_name(scene, c.prim));
            continue;
        }
        fmt::format_to(out, "  t = {:<14} {:<9} {:<36} normal {:<30} {}\n", num(c.t),
                       to_string(c.kind), vec(c.point), vec(c.normal), object_name(scene, c.prim));
        if (c.probe) probe_text(out, *c.probe);
    }
    if (p.starts_inside) fmt::format_to(out, "  (the ray starts inside a solid)\n");
    fmt::format_to(out, "segments\n");
    for (const RayPiece& s : p.pieces) {
        std::string span = std::isinf(s.t1) ? fmt::format("t {} to inf", num(s.t0))
                                            : fmt::format("t {} to {}", num(s.t0), num(s.t1));
        std::string length = std::isinf(s.t1) ? "" : fmt::format("  length {}", num(s.length));
        std::string touches =
            s.touches > 0 && s.category != PieceCategory::inside_with_touches
                ? fmt::format("  ({} touch{} between)", s.touches, s.touches == 1 ? "" : "es")
                : "";
        fmt::format_to(out, "  {:<39} {}{}{}\n", labelled(s.category), span, length, touches);
    }
    fmt::format_to(out, "volume contribution\n");
    fmt::format_to(out, "  parallel      inside length {}: the ray adds {} x its cell's area\n",
                   num(p.inside_length), num(p.inside_length));
    fmt::format_to(out,
                   "  central       eye at the ray's origin: sum of (d_exit^3 - d_enter^3)/3 = "
                   "{}: the ray adds that x its pixel's solid angle\n",
                   num(p.central_factor));
    fmt::format_to(out, "shading (Whitted, depth limit {})\n", e.max_depth);
    shading_text(out, scene, e.shading, 1.0, 2);
    if (e.pixel) pixel_samples_text(out, scene, *e.pixel);
    return text;
}

}  // namespace strahl

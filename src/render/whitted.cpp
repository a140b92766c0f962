// The Whitted shader.
#include "render/whitted.h"

#include <algorithm>
#include <cmath>

#include "core/numeric.h"
#include "intersect/queries.h"
#include "intersect/surface.h"
#include "render/optics.h"

namespace strahl {

namespace {

/// What a shading point needs of one light (SPD's rule: no shadow ray when the surface faces
/// away from it, and no direct light whatever lies between).
struct ShadowSetup {
    Vec3 l{0.0};  ///< unit direction to the light
    double n_dot_l = 0.0;
    bool cast = false;
};

/// The setup for `light` at `sp`; when it casts a shadow ray, the ray and its range (for point
/// lights up to just short of the light: ray.dir reaches it at 1) go to `ray` and `range`,
/// written in place: the packet path's arrays are read right after, and a copy of a struct
/// written field by field stalls the loads that read it whole.
ShadowSetup shadow_setup(const Light& light, const SurfacePoint& sp, Ray& ray, Range& range) {
    ShadowSetup s;
    Vec3 to_light;
    double reach;
    if (light.kind == LightKind::point) {
        to_light = light.position - sp.point;
        reach = 1.0 - kShadowEps;
    } else {
        to_light = -light.direction;
        reach = kInfinity;
    }
    s.l = glm::normalize(to_light);
    s.n_dot_l = glm::dot(sp.shading, s.l);
    if (s.n_dot_l <= 0.0) return s;
    Vec3 origin = offset_origin(sp.point, sp.facing, s.l);
    s.cast = true;
    ray = Ray{origin, light.kind == LightKind::point ? light.position - origin : s.l};
    range = Range{0.0, reach};
    return s;
}

/// The Lambert and Phong terms of one light that lets `passed` of its light through.
Color light_share(const Light& light, const Material& m, const Color& base, const SurfacePoint& sp,
                  const ShadowSetup& s, const Vec3& to_eye, double passed) {
    Color local = m.diffuse * s.n_dot_l * base;
    if (m.specular > 0.0) {
        double r_dot_v = glm::dot(reflect(-s.l, sp.shading), to_eye);
        if (r_dot_v > 0.0) local += Color{m.specular * std::pow(r_dot_v, m.shininess)};
    }
    return passed * light.radiance() * local;
}

/// The shadow cache entry for shadow rays from primitive `prim` toward light `li`, if the
/// context keeps a cache.
std::int32_t* occluder_slot(const TraceContext& ctx, std::int32_t prim, size_t li) {
    if (!ctx.occluders) return nullptr;
    const size_t pair = static_cast<size_t>(prim) * ctx.scene.lights.size() + li;
    return ctx.occluders + pair % kShadowCacheEntries;
}

/// Direct light from every light source, with a shadow ray each; they skip `leaving`
/// (left_behind).
Color direct_light(const TraceContext& ctx, const SurfacePoint& sp, const Material& m,
                   const Color& base, const Vec3& to_eye, std::int32_t leaving,
                   ShadingRecord* record) {
    Color sum{0.0};
    const auto& lights = ctx.scene.lights;
    for (size_t li = 0; li < lights.size(); ++li) {
        const Light& light = lights[li];
        Ray ray;
        Range range;
        const ShadowSetup s = shadow_setup(light, sp, ray, range);
        ShadowRecord* shadow_record = nullptr;
        if (record) {
            shadow_record = &record->shadows.emplace_back();
            shadow_record->light = static_cast<int>(li);
            shadow_record->n_dot_l = s.n_dot_l;
        }
        if (!s.cast) continue;
        ++ctx.counts.shadow;
        double passed = shadow_transmission(ctx.scene, ctx.bvh, ray, range,
                                            occluder_slot(ctx, sp.prim, li), leaving);
        if (shadow_record) {
            shadow_record->cast = true;
            shadow_record->ray = ray;
            shadow_record->transmission = passed;
        }
        if (passed <= 0.0) continue;
        Color share = light_share(light, m, base, sp, s, to_eye, passed);
        sum += share;
        if (shadow_record) shadow_record->contribution = share;
    }
    return sum;
}

/// What the shader knows of a hit before it gathers light.
struct Shading {
    SurfacePoint sp;
    const Material* m = nullptr;
    Vec3 d{0.0};  ///< the unit ray direction
    Vec3 to_eye{0.0};
    Color base{0.0};
    std::int32_t leaving = -1;  ///< left_behind(sp): what the shadow and reflected rays skip
};

Shading begin_shading(const Scene& scene, const Ray& ray, const Hit& hit) {
    Shading s;
    s.sp = surface_point(scene, ray, hit);
    s.m = &scene.materials[static_cast<size_t>(s.sp.material)];
    s.d = glm::normalize(ray.dir);
    s.to_eye = -s.d;
    s.base = surface_color(*s.m, s.sp.point, s.sp.normal);
    s.leaving = left_behind(scene, s.sp);
    return s;
}

/// The secondary rays a hit spawns and their weights: the transparent share split between
/// reflection and refraction by Fresnel (unless the material asks for fixed weights); on total
/// internal reflection all of it is reflected. A transparent surface always casts its
/// reflected ray, even at weight 0 (fixed weights with reflect 0): SPD counts it so (its rule 8:
/// rays hitting transmitters spawn reflection rays), and the ray adds nothing to the image. A
/// ray whose weight in the pixel would fall below the cutoff is not cast.
struct Bounces {
    double w_reflect = 0.0;
    double w_refract = 0.0;
    bool total_internal_reflection = false;
    std::optional<Ray> reflected;
    std::optional<Ray> refracted;
};

Bounces bounces(const Scene& scene, const Shading& s, double weight) {
    const SurfacePoint& sp = s.sp;
    const Material& m = *s.m;
    Bounces b;
    b.w_reflect = m.reflect;
    std::optional<Vec3> refracted;
    if (m.transparency > 0.0) {
        double n1 = sp.front_face ? 1.0 : m.ior;
        double n2 = sp.front_face ? m.ior : 1.0;
        refracted = refract(s.d, sp.shading, n1 / n2);
        double fresnel = 0.0;
        if (!refracted)
            fresnel = 1.0;
        else if (m.fresnel)
            fresnel = schlick_reflectance(glm::dot(s.to_eye, sp.shading), n1, n2);
        b.w_reflect += m.transparency * fresnel;
        b.w_refract = m.transparency * (1.0 - fresnel);
        b.total_internal_reflection = !refracted;
    }
    const double cutoff = scene.image.cutoff;
    if ((b.w_reflect > 0.0 || m.transparency > 0.0) && weight * b.w_reflect >= cutoff) {
        Vec3 dir = reflect(s.d, sp.shading);
        b.reflected = Ray{offset_origin(sp.point, sp.facing, dir), dir};
    }
    if (refracted && b.w_refract > 0.0 && weight * b.w_refract >= cutoff)
        b.refracted = Ray{offset_origin(sp.point, sp.facing, *refracted), *refracted};
    return b;
}

/// The rest of trace() once the direct light is known: ambient, then the reflected and
/// refracted rays.
Color finish_shading(const TraceContext& ctx, const Shading& s, const Color& direct, int depth,
                     double weight, ShadingRecord* record);

}  // namespace

Color trace(const TraceContext& ctx, const Ray& ray, int depth, double weight,
            ShadingRecord* record, std::int32_t leaving) {
    const Scene& scene = ctx.scene;
    if (record) {
        record->ray = ray;
        record->depth = depth;
        record->weight = weight;
    }
    auto hit = closest_hit(scene, ctx.bvh, ray, Range::forward(), leaving);
    if (!hit) {
        if (record) record->result = scene.image.background;
        return scene.image.background;
    }
    if (depth == 1) ++ctx.counts.camera_hits;
    const Shading s = begin_shading(scene, ray, *hit);
    if (record) {
        record->hit = true;
        record->prim = s.sp.prim;
        record->t = hit->t;
        record->point = s.sp.point;
        record->normal = s.sp.shading;
        record->front_face = s.sp.front_face;
        record->material = s.sp.material;
        record->ambient = scene.ambient * s.m->ambient * s.base;
    }
    Color direct = direct_light(ctx, s.sp, *s.m, s.base, s.to_eye, s.leaving, record);
    return finish_shading(ctx, s, direct, depth, weight, record);
}

void trace_rays(const TraceContext& ctx, const Ray* rays, int count, int depth,
                const double* weights, Color* out) {
    const Scene& scene = ctx.scene;
    if (!ctx.bvh || count < 2) {
        for (int r = 0; r < count; ++r) out[r] = trace(ctx, rays[r], depth, weights[r]);
        return;
    }
    std::optional<Hit> hits[kRayPacket];
    closest_hits(scene, *ctx.bvh, rays, count, hits);
    Shading shading[kRayPacket];
    Color direct[kRayPacket];
    std::fill(direct, direct + kRayPacket, Color{0.0});
    for (int r = 0; r < count; ++r) {
        if (!hits[r]) continue;
        shading[r] = begin_shading(scene, rays[r], *hits[r]);
        if (depth == 1) ++ctx.counts.camera_hits;
    }
    // Light by light, the shadow rays of the packet's hits walk together. (The arrays are
    // made once, not zeroed again for each light: each light writes the entries it reads.)
    ShadowSetup setup[kRayPacket];
    Ray shadow[kRayPacket];
    Range range[kRayPacket];
    std::int32_t* occluder[kRayPacket];
    std::int32_t leaving[kRayPacket];
    int lane_of[kRayPacket];
    for (size_t li = 0; li < scene.lights.size(); ++li) {
        const Light& light = scene.lights[li];
        int n = 0;
        for (int r = 0; r < count; ++r) {
            if (!hits[r]) continue;
            setup[r] = shadow_setup(light, shading[r].sp, shadow[n], range[n]);
            if (!setup[r].cast) continue;
            ++ctx.counts.shadow;
            occluder[n] = occluder_slot(ctx, shading[r].sp.prim, li);
            leaving[n] = shading[r].leaving;
            lane_of[n++] = r;
        }
        if (n == 0) continue;
        double passed[kRayPacket];
        shadow_transmissions(scene, *ctx.bvh, shadow, range, n, occluder, leaving, passed);
        for (int k = 0; k < n; ++k) {
            const int r = lane_of[k];
            if (passed[k] <= 0.0) continue;
            direct[r] += light_share(light, *shading[r].m, shading[r].base, shading[r].sp, setup[r],
                                     shading[r].to_eye, passed[k]);
        }
    }
    // Reflected and refracted rays go on one by one: they spread, and a packet of them walks
    // more of the tree than its rays do alone.
    for (int r = 0; r < count; ++r)
        out[r] = hits[r] ? finish_shading(ctx, shading[r], direct[r], depth, weights[r], nullptr)
                         : scene.image.background;
}

namespace {

Color finish_shading(const TraceContext& ctx, const Shading& s, const Color& direct, int depth,
                     double weight, ShadingRecord* record) {
    const Scene& scene = ctx.scene;
    const Material& m = *s.m;
    Color result = scene.ambient * m.ambient * s.base + direct;
    // A child's record, when recording: the secondary ray's kind and the weight it gets here.
    auto child = [&](ShadingRecord::Kind kind, double w) -> ShadingRecord* {
        if (!record) return nullptr;
        record->children.emplace_back(w, std::make_unique<ShadingRecord>());
        record->children.back().second->kind = kind;
        return record->children.back().second.get();
    };
    if (depth >= scene.image.max_depth) {
        if (record) {
            record->depth_limit = m.reflect > 0.0 || m.transparency > 0.0;
            record->result = result;
        }
        return result;
    }

    const Bounces b = bounces(scene, s, weight);
    if (record && m.transparency > 0.0)
        record->total_internal_reflection = b.total_internal_reflection;
    if (b.reflected) {
        ++ctx.counts.reflection;
        result +=
            b.w_reflect * trace(ctx, *b.reflected, depth + 1, weight * b.w_reflect,
                                child(ShadingRecord::Kind::reflection, b.w_reflect), s.leaving);
    }
    if (b.refracted) {
        ++ctx.counts.refraction;
        result += b.w_refract * trace(ctx, *b.refracted, depth + 1, weight * b.w_refract,
                                      child(ShadingRecord::Kind::refraction, b.w_refract));
    }
    if (record) record->result = result;
    return result;
}

}  // namespace

}  // namespace strahl

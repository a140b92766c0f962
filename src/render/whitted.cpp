// The Whitted shader.
#include "render/whitted.h"

#include <cmath>

#include "core/numeric.h"
#include "render/intersect.h"
#include "render/optics.h"
#include "render/surface.h"

namespace strahl {

namespace {

/// Direct light from every light source, with a shadow ray each.
Color direct_light(const TraceContext& ctx, const SurfacePoint& sp, const Material& m,
                   const Color& base, const Vec3& to_eye, int depth, ShadingRecord* record) {
    Color sum{0.0};
    const auto& lights = ctx.scene.lights;
    for (size_t li = 0; li < lights.size(); ++li) {
        const Light& light = lights[li];
        Vec3 to_light;
        double reach;  // the shadow ray's t_max, with to_light unnormalised for point lights
        if (light.kind == LightKind::point) {
            to_light = light.position - sp.point;
            reach = 1.0 - kShadowEps;
        } else {
            to_light = -light.direction;
            reach = kInfinity;
        }
        Vec3 l = glm::normalize(to_light);
        double n_dot_l = glm::dot(sp.shading, l);
        // No shadow ray for a surface turned away from the light (SPD's rule): it gets no
        // direct light whatever lies between.
        ShadowRecord* shadow_record = nullptr;
        if (record) {
            shadow_record = &record->shadows.emplace_back();
            shadow_record->light = static_cast<int>(li);
            shadow_record->n_dot_l = n_dot_l;
        }
        if (n_dot_l <= 0.0) continue;
        Vec3 origin = offset_origin(sp.point, sp.facing, l);
        Ray shadow{origin, light.kind == LightKind::point ? light.position - origin : l};
        ++ctx.counts.shadow;
        std::int32_t* occluder =
            ctx.occluders ? ctx.occluders + static_cast<size_t>(depth) * lights.size() + li
                          : nullptr;
        double passed =
            shadow_transmission(ctx.scene, ctx.bvh, shadow, Range{0.0, reach}, occluder);
        if (shadow_record) {
            shadow_record->cast = true;
            shadow_record->ray = shadow;
            shadow_record->transmission = passed;
        }
        if (passed <= 0.0) continue;
        Color local = m.diffuse * n_dot_l * base;
        if (m.specular > 0.0) {
            double r_dot_v = glm::dot(reflect(-l, sp.shading), to_eye);
            if (r_dot_v > 0.0) local += Color{m.specular * std::pow(r_dot_v, m.shininess)};
        }
        sum += passed * light.radiance() * local;
        if (shadow_record) shadow_record->contribution = passed * light.radiance() * local;
    }
    return sum;
}

}  // namespace

Color trace(const TraceContext& ctx, const Ray& ray, int depth, double weight,
            ShadingRecord* record) {
    const Scene& scene = ctx.scene;
    if (record) {
        record->ray = ray;
        record->depth = depth;
        record->weight = weight;
    }
    auto hit = closest_hit(scene, ctx.bvh, ray, Range::forward());
    if (!hit) {
        if (record) record->result = scene.image.background;
        return scene.image.background;
    }

    SurfacePoint sp = surface_point(scene, ray, *hit);
    const Material& m = scene.materials[static_cast<size_t>(sp.material)];
    Vec3 d = glm::normalize(ray.dir);
    Vec3 to_eye = -d;
    Color base = surface_color(m, sp.point, sp.normal);
    if (record) {
        record->hit = true;
        record->prim = sp.prim;
        record->t = hit->t;
        record->point = sp.point;
        record->normal = sp.shading;
        record->front_face = sp.front_face;
        record->material = sp.material;
        record->ambient = scene.ambient * m.ambient * base;
    }

    Color result =
        scene.ambient * m.ambient * base + direct_light(ctx, sp, m, base, to_eye, depth, record);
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

    // Split the transparent share between reflection and refraction by Fresnel (unless the
    // material asks for fixed weights); on total internal reflection all of it is reflected.
    double w_reflect = m.reflect;
    double w_refract = 0.0;
    std::optional<Vec3> refracted;
    if (m.transparency > 0.0) {
        double n1 = sp.front_face ? 1.0 : m.ior;
        double n2 = sp.front_face ? m.ior : 1.0;
        refracted = refract(d, sp.shading, n1 / n2);
        double fresnel = 0.0;
        if (!refracted)
            fresnel = 1.0;
        else if (m.fresnel)
            fresnel = schlick_reflectance(glm::dot(to_eye, sp.shading), n1, n2);
        w_reflect += m.transparency * fresnel;
        w_refract = m.transparency * (1.0 - fresnel);
        if (record) record->total_internal_reflection = !refracted;
    }
    double cutoff = scene.image.cutoff;
    if (w_reflect > 0.0 && weight * w_reflect >= cutoff) {
        Vec3 dir = reflect(d, sp.shading);
        Ray r{offset_origin(sp.point, sp.facing, dir), dir};
        ++ctx.counts.reflection;
        result += w_reflect * trace(ctx, r, depth + 1, weight * w_reflect,
                                    child(ShadingRecord::Kind::reflection, w_reflect));
    }
    if (refracted && w_refract > 0.0 && weight * w_refract >= cutoff) {
        Ray r{offset_origin(sp.point, sp.facing, *refracted), *refracted};
        ++ctx.counts.refraction;
        result += w_refract * trace(ctx, r, depth + 1, weight * w_refract,
                                    child(ShadingRecord::Kind::refraction, w_refract));
    }
    if (record) record->result = result;
    return result;
}

}  // namespace strahl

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
                   const Color& base, const Vec3& to_eye, int depth) {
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
        if (n_dot_l <= 0.0) continue;
        Vec3 origin = offset_origin(sp.point, sp.facing, l);
        Ray shadow{origin, light.kind == LightKind::point ? light.position - origin : l};
        ++ctx.counts.shadow;
        std::int32_t* occluder =
            ctx.occluders ? ctx.occluders + static_cast<size_t>(depth) * lights.size() + li
                          : nullptr;
        double passed =
            shadow_transmission(ctx.scene, ctx.bvh, shadow, Range{0.0, reach}, occluder);
        if (passed <= 0.0) continue;
        Color local = m.diffuse * n_dot_l * base;
        if (m.specular > 0.0) {
            double r_dot_v = glm::dot(reflect(-l, sp.shading), to_eye);
            if (r_dot_v > 0.0) local += Color{m.specular * std::pow(r_dot_v, m.shininess)};
        }
        sum += passed * light.radiance() * local;
    }
    return sum;
}

}  // namespace

Color trace(const TraceContext& ctx, const Ray& ray, int depth, double weight) {
    const Scene& scene = ctx.scene;
    auto hit = closest_hit(scene, ctx.bvh, ray, Range::forward());
    if (!hit) return scene.image.background;

    SurfacePoint sp = surface_point(scene, ray, *hit);
    const Material& m = scene.materials[static_cast<size_t>(sp.material)];
    Vec3 d = glm::normalize(ray.dir);
    Vec3 to_eye = -d;
    Color base = surface_color(m, sp.point, sp.normal);

    Color result = scene.ambient * m.ambient * base + direct_light(ctx, sp, m, base, to_eye, depth);
    if (depth >= scene.image.max_depth) return result;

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
    }
    double cutoff = scene.image.cutoff;
    if (w_reflect > 0.0 && weight * w_reflect >= cutoff) {
        Vec3 dir = reflect(d, sp.shading);
        Ray r{offset_origin(sp.point, sp.facing, dir), dir};
        ++ctx.counts.reflection;
        result += w_reflect * trace(ctx, r, depth + 1, weight * w_reflect);
    }
    if (refracted && w_refract > 0.0 && weight * w_refract >= cutoff) {
        Ray r{offset_origin(sp.point, sp.facing, *refracted), *refracted};
        ++ctx.counts.refraction;
        result += w_refract * trace(ctx, r, depth + 1, weight * w_refract);
    }
    return result;
}

}  // namespace strahl

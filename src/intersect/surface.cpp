// Turning a Hit into a SurfacePoint.
#include "intersect/surface.h"

namespace strahl {

SurfacePoint surface_point(const Scene& scene, const Ray& ray, const Hit& hit) {
    const Primitive& prim = scene.primitives[static_cast<size_t>(hit.prim)];
    SurfacePoint sp;
    sp.prim = hit.prim;
    sp.material = prim.material;
    const OnSurface at = surface_at(prim.shape, ray.at(hit.t), hit.part, hit.element);
    sp.point = at.point;
    sp.normal = at.normal;
    // RTIOW's set_face_normal: settle inside/outside once, here, for shading and refraction.
    sp.front_face = glm::dot(ray.dir, sp.normal) < 0.0;
    sp.facing = sp.front_face ? sp.normal : -sp.normal;
    Vec3 smooth = shading_normal(prim.shape, sp.point, sp.normal, hit.element);
    sp.shading = sp.front_face ? smooth : -smooth;
    // An interpolated normal can turn away from the ray near a smooth mesh's outline, where
    // the eye sees the face but not its shading normal's side: there it would mirror the
    // reflection into the surface, make Fresnel's cosine negative (a reflectance of 4) and
    // refract back out. The face's own normal is used instead.
    if (glm::dot(ray.dir, sp.shading) >= 0.0) sp.shading = sp.facing;
    return sp;
}

std::int32_t left_behind(const Scene& scene, const SurfacePoint& sp) {
    const Shape& shape = scene.primitives[static_cast<size_t>(sp.prim)].shape;
    const bool flat = std::holds_alternative<Polygon>(shape) ||
                      std::holds_alternative<Triangle>(shape) ||
                      std::holds_alternative<Plane>(shape);
    const bool convex = std::holds_alternative<Sphere>(shape) ||
                        std::holds_alternative<Cylinder>(shape) ||
                        std::holds_alternative<Cone>(shape) || std::holds_alternative<Box>(shape);
    return flat || (convex && sp.front_face) ? sp.prim : -1;
}

}  // namespace strahl

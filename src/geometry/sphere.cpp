// Ray–sphere intersection in the closest-approach form (see numeric.h).
#include "geometry/sphere.h"

#include "core/numeric.h"

namespace strahl {

std::optional<Hit> first_hit(const Sphere& s, const Ray& ray, Range range) {
    const Vec3 o = ray.origin - s.center;
    if (passes_clear(o, ray.dir, glm::dot(ray.dir, ray.dir), s.radius)) return std::nullopt;
    QuadricRoots r;
    if (!solve_centered_quadric(o, ray.dir, s.radius, r) || r.touch) return std::nullopt;
    double t_near = r.t_mid - r.half;
    if (range.surrounds(t_near)) return Hit{t_near, -1, Part::surface};
    double t_far = r.t_mid + r.half;
    if (range.surrounds(t_far)) return Hit{t_far, -1, Part::surface};
    return std::nullopt;
}

void crossings(const Sphere& s, const Ray& line, CrossingList& out) {
    const Vec3 o = line.origin - s.center;
    if (passes_clear(o, line.dir, glm::dot(line.dir, line.dir), s.radius)) return;
    QuadricRoots r;
    if (!solve_centered_quadric(o, line.dir, s.radius, r)) return;
    if (r.touch) {
        out.push_back({r.t_mid, CrossingKind::touch, Part::surface});
        return;
    }
    out.push_back({r.t_mid - r.half, CrossingKind::enter, Part::surface});
    out.push_back({r.t_mid + r.half, CrossingKind::exit, Part::surface});
}

OnSurface surface_at(const Sphere& s, const Vec3& p, Part) {
    OnSurface at;
    Vec3 radial = p - s.center;
    double len = glm::length(radial);
    at.normal = len > 0.0 ? radial / len : Vec3{0.0, 0.0, 1.0};
    // Reprojecting onto the sphere makes the at.point's error relative to its own magnitude,
    // which is what the scale-relative ray offset assumes.
    at.point = s.center + s.radius * at.normal;
    return at;
}

Bounds bounds(const Sphere& s) {
    return {s.center - Vec3{s.radius}, s.center + Vec3{s.radius}};
}

}  // namespace strahl

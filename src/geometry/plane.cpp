// Ray–plane intersection.
#include "geometry/plane.h"

#include <cmath>

#include "core/numeric.h"

namespace strahl {

namespace {

bool runs_parallel(const Plane& pl, const Ray& ray, double& dn) {
    dn = glm::dot(ray.dir, pl.normal);
    return std::abs(dn) <= kParallelRel * glm::length(ray.dir);
}

}  // namespace

std::optional<Hit> first_hit(const Plane& pl, const Ray& ray, Range range) {
    double dn;
    if (runs_parallel(pl, ray, dn)) return std::nullopt;
    double t = glm::dot(pl.point - ray.origin, pl.normal) / dn;
    if (!range.surrounds(t)) return std::nullopt;
    return Hit{t, -1, Part::surface};
}

void crossings(const Plane& pl, const Ray& line, CrossingList& out) {
    double dn;
    if (runs_parallel(pl, line, dn)) {
        if (glm::dot(line.origin - pl.point, pl.normal) < 0.0) {
            out.push_back({-kInfinity, CrossingKind::enter, Part::surface});
            out.push_back({kInfinity, CrossingKind::exit, Part::surface});
        }
        return;
    }
    double t = glm::dot(pl.point - line.origin, pl.normal) / dn;
    if (dn < 0.0) {  // heading into the half-space behind the normal
        out.push_back({t, CrossingKind::enter, Part::surface});
        out.push_back({kInfinity, CrossingKind::exit, Part::surface});
    } else {
        out.push_back({-kInfinity, CrossingKind::enter, Part::surface});
        out.push_back({t, CrossingKind::exit, Part::surface});
    }
}

OnSurface surface_at(const Plane& pl, const Vec3& p, Part) {
    OnSurface at;
    at.normal = pl.normal;
    at.point = p - glm::dot(p - pl.point, pl.normal) * pl.normal;
    return at;
}

Bounds bounds(const Plane& pl) {
    // The half-space behind the normal: bounded on one side where the normal is along an axis,
    // so a slab cut from an infinite cylinder by two planes has a finite box.
    Bounds b = Bounds::infinite();
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        if (pl.normal[j] != 0.0 || pl.normal[k] != 0.0) continue;
        if (pl.normal[i] > 0.0) b.hi[i] = pl.point[i];
        if (pl.normal[i] < 0.0) b.lo[i] = pl.point[i];
    }
    return b;
}

}  // namespace strahl

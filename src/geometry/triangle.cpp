// The watertight ray–triangle test and what follows from it.
#include "geometry/triangle.h"

#include <cmath>

namespace strahl {

namespace {

Vec3 geometric_normal(const Triangle& tri) {
    Vec3 n = glm::cross(tri.v1 - tri.v0, tri.v2 - tri.v0);
    double len = glm::length(n);
    return len > 0.0 ? n / len : Vec3{0.0, 0.0, 1.0};
}

}  // namespace

ShearedRay shear(const Ray& ray) {
    const Vec3& d = ray.dir;
    Vec3 ad = glm::abs(d);
    ShearedRay r;
    r.origin = ray.origin;
    r.kz = ad.x > ad.y ? (ad.x > ad.z ? 0 : 2) : (ad.y > ad.z ? 1 : 2);
    r.kx = (r.kz + 1) % 3;
    r.ky = (r.kx + 1) % 3;
    if (d[r.kz] < 0.0) std::swap(r.kx, r.ky);  // keep the winding direction
    r.valid = d[r.kz] != 0.0;
    if (!r.valid) return r;
    r.sx = d[r.kx] / d[r.kz];
    r.sy = d[r.ky] / d[r.kz];
    r.sz = 1.0 / d[r.kz];
    return r;
}

/// Woop et al.: in the sheared space, decide inside/outside with 2D edge functions. The edge
/// functions of two triangles sharing an edge are computed from the same numbers with opposite
/// signs, which is what makes it watertight.
std::optional<TriangleHit> intersect(const ShearedRay& r, const Vec3& v0, const Vec3& v1,
                                     const Vec3& v2) {
    if (!r.valid) return std::nullopt;
    const int kx = r.kx, ky = r.ky, kz = r.kz;
    Vec3 a = v0 - r.origin, b = v1 - r.origin, c = v2 - r.origin;
    double ax = a[kx] - r.sx * a[kz], ay = a[ky] - r.sy * a[kz];
    double bx = b[kx] - r.sx * b[kz], by = b[ky] - r.sy * b[kz];
    double cx = c[kx] - r.sx * c[kz], cy = c[ky] - r.sy * c[kz];
    double u = cx * by - cy * bx;
    double v = ax * cy - ay * cx;
    double w = bx * ay - by * ax;
    if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return std::nullopt;
    double det = u + v + w;
    if (det == 0.0) return std::nullopt;  // edge-on: the line lies in the triangle's plane
    double t_scaled = u * r.sz * a[kz] + v * r.sz * b[kz] + w * r.sz * c[kz];
    return TriangleHit{t_scaled / det, det, u == 0.0 || v == 0.0 || w == 0.0};
}

std::optional<Hit> first_hit(const Triangle& tri, const Ray& ray, Range range) {
    auto h = intersect(shear(ray), tri.v0, tri.v1, tri.v2);
    if (!h || !range.surrounds(h->t)) return std::nullopt;
    return Hit{h->t, -1, Part::surface};
}

void crossings(const Triangle& tri, const Ray& line, CrossingList& out) {
    auto h = intersect(shear(line), tri.v0, tri.v1, tri.v2);
    if (!h) return;
    // Counter-clockwise seen from outside: a line against the normal goes in.
    bool entering = glm::dot(line.dir, glm::cross(tri.v1 - tri.v0, tri.v2 - tri.v0)) < 0.0;
    out.push_back({h->t, entering ? CrossingKind::enter : CrossingKind::exit, Part::surface});
}

OnSurface surface_at(const Triangle& tri, const Vec3& p, Part) {
    OnSurface at;
    at.normal = geometric_normal(tri);
    at.point = p - glm::dot(p - tri.v0, at.normal) * at.normal;
    return at;
}

Vec3 shading_normal(const Triangle& tri, const Vec3& p) {
    if (!tri.has_normals) return geometric_normal(tri);
    // Barycentric coordinates of p from sub-triangle areas.
    Vec3 n = glm::cross(tri.v1 - tri.v0, tri.v2 - tri.v0);
    double area2 = glm::dot(n, n);
    if (!(area2 > 0.0)) return geometric_normal(tri);
    double b1 = glm::dot(glm::cross(p - tri.v0, tri.v2 - tri.v0), n) / area2;
    double b2 = glm::dot(glm::cross(tri.v1 - tri.v0, p - tri.v0), n) / area2;
    double b0 = 1.0 - b1 - b2;
    Vec3 s = b0 * tri.n0 + b1 * tri.n1 + b2 * tri.n2;
    double len = glm::length(s);
    return len > 0.0 ? s / len : geometric_normal(tri);
}

Bounds bounds(const Triangle& tri) {
    Bounds b;
    b.expand(tri.v0);
    b.expand(tri.v1);
    b.expand(tri.v2);
    return b;
}

double double_area(const Triangle& tri) {
    return glm::length(glm::cross(tri.v1 - tri.v0, tri.v2 - tri.v0));
}

}  // namespace strahl

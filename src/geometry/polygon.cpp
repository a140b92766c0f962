// Ray–polygon intersection: the plane, then the even-odd rule in 2D.
#include "geometry/polygon.h"

#include <array>
#include <cmath>
#include <cstddef>

#include "core/numeric.h"

namespace strahl {

namespace {

Vec3 newell_normal(const std::vector<Vec3>& v) {
    Vec3 n{0.0};
    for (size_t i = 0; i < v.size(); ++i) {
        const Vec3& a = v[i];
        const Vec3& b = v[(i + 1) % v.size()];
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    return n;
}

Vec2 drop(const Vec3& p, int axis) {
    return axis == 0 ? Vec2{p.y, p.z} : axis == 1 ? Vec2{p.z, p.x} : Vec2{p.x, p.y};
}

/// Even-odd rule: a point is inside when a half-line from it crosses the outline an odd
/// number of times. Edges are half-open in y, so a vertex on the half-line counts once.
bool inside(const std::vector<Vec2>& poly, const Vec2& q) {
    bool in = false;
    for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        // Endpoints ordered by y, so two polygons sharing this edge compute the very same
        // crossing point and a ray on the edge lands in exactly one of them.
        const Vec2& a = poly[i].y < poly[j].y ? poly[i] : poly[j];
        const Vec2& b = poly[i].y < poly[j].y ? poly[j] : poly[i];
        if ((a.y > q.y) != (b.y > q.y)) {
            double x = a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y);
            if (q.x < x) in = !in;
        }
    }
    return in;
}

/// Where the line meets the polygon's plane, if it is not parallel to it.
std::optional<double> plane_t(const Polygon& poly, const Ray& ray) {
    double dn = glm::dot(ray.dir, poly.normal);
    if (std::abs(dn) <= kParallelRel * glm::length(ray.dir)) return std::nullopt;
    return glm::dot(poly.vertices[0] - ray.origin, poly.normal) / dn;
}

bool inside_at(const Polygon& poly, const Ray& ray, double t) {
    return inside(poly.projected, drop(ray.at(t), poly.drop_axis));
}

}  // namespace

double polygon_area(const std::vector<Vec3>& vertices) {
    return vertices.size() < 3 ? 0.0 : 0.5 * glm::length(newell_normal(vertices));
}

/// The axis along which the outline's normal is largest: dropping it keeps the most of it.
int dominant_axis(const Vec3& normal) {
    Vec3 a = glm::abs(normal);
    return a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
}

Polygon make_polygon(std::vector<Vec3> vertices) {
    Polygon poly;
    poly.vertices = std::move(vertices);
    poly.normal = glm::normalize(newell_normal(poly.vertices));
    poly.drop_axis = dominant_axis(poly.normal);
    for (const Vec3& v : poly.vertices) poly.projected.push_back(drop(v, poly.drop_axis));
    return poly;
}

std::vector<std::array<int, 3>> triangulate(const std::vector<Vec3>& vertices) {
    std::vector<std::array<int, 3>> out;
    const int n = static_cast<int>(vertices.size());
    if (n < 3) return out;
    const Vec3 normal = newell_normal(vertices);
    const int axis = dominant_axis(normal);
    // drop() keeps the other two axes in cyclic order, so the outline turns the way the
    // dropped component of its normal points: counter-clockwise where it is positive.
    const double turn = normal[axis] >= 0.0 ? 1.0 : -1.0;
    std::vector<Vec2> p;
    for (const Vec3& v : vertices) p.push_back(drop(v, axis));
    auto left_of = [&](int a, int b, int q) {
        return turn *
               ((p[b].x - p[a].x) * (p[q].y - p[a].y) - (p[b].y - p[a].y) * (p[q].x - p[a].x));
    };
    std::vector<int> open(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) open[static_cast<size_t>(i)] = i;
    // An ear: a corner that turns the outline's way with no other corner in or on its
    // triangle. Cutting it off leaves a simple outline with one corner fewer. The search starts
    // at the second corner, so a convex outline is cut into the fan from its first.
    while (open.size() > 3) {
        bool cut = false;
        for (size_t j = 0; j < open.size() && !cut; ++j) {
            const size_t k = (j + 1) % open.size();
            const int a = open[(k + open.size() - 1) % open.size()];
            const int b = open[k];
            const int c = open[(k + 1) % open.size()];
            if (left_of(a, b, c) <= 0.0) continue;
            bool empty = true;
            for (int q : open) {
                // A corner at the place of one of the ear's own (an outline that runs round a
                // hole and back along a bridge, a keyhole, visits them twice) is no obstacle.
                if (p[q] == p[a] || p[q] == p[b] || p[q] == p[c]) continue;
                if (left_of(a, b, q) >= 0.0 && left_of(b, c, q) >= 0.0 && left_of(c, a, q) >= 0.0) {
                    empty = false;
                    break;
                }
            }
            if (!empty) continue;
            out.push_back({a, b, c});
            open.erase(open.begin() + static_cast<std::ptrdiff_t>(k));
            cut = true;
        }
        if (!cut) break;  // no ear: the outline is degenerate or crosses itself
    }
    for (size_t k = 1; k + 1 < open.size(); ++k) out.push_back({open[0], open[k], open[k + 1]});
    return out;
}

std::optional<Hit> first_hit(const Polygon& poly, const Ray& ray, Range range) {
    // The range first: a nearest-hit ray has often found something nearer than the plane.
    auto t = plane_t(poly, ray);
    if (!t || !range.surrounds(*t) || !inside_at(poly, ray, *t)) return std::nullopt;
    return Hit{*t, -1, Part::surface};
}

void crossings(const Polygon& poly, const Ray& line, CrossingList& out) {
    auto t = plane_t(poly, line);
    if (!t || !inside_at(poly, line, *t)) return;
    bool entering = glm::dot(line.dir, poly.normal) < 0.0;
    out.push_back({*t, entering ? CrossingKind::enter : CrossingKind::exit, Part::surface});
}

OnSurface surface_at(const Polygon& poly, const Vec3& p, Part) {
    OnSurface at;
    at.normal = poly.normal;
    at.point = p - glm::dot(p - poly.vertices[0], poly.normal) * poly.normal;
    return at;
}

Bounds bounds(const Polygon& poly) {
    Bounds b;
    for (const Vec3& v : poly.vertices) b.expand(v);
    return b;
}

}  // namespace strahl

// Crossings, pieces and volume contributions of one ray.
#include "explain/ray_path.h"

#include <algorithm>
#include <cmath>

#include "render/intersect.h"
#include "render/surface.h"

namespace strahl {

RayPath trace_ray_path(const Scene& scene, const Bvh& bvh, const Ray& ray, InsideRule rule) {
    RayPath path;
    path.ray = ray;
    CrossingList all;
    all_crossings(scene, &bvh, ray, all);
    std::vector<bool> surface(scene.primitives.size());
    for (size_t i = 0; i < scene.primitives.size(); ++i)
        surface[i] = is_bare_surface(scene.primitives[i].shape);
    LineSegments line;
    inside_segments(all, rule, surface, line);
    path.starts_inside = line.origin_inside;

    for (const Crossing& c : all) {
        if (c.t < 0.0) {
            ++path.crossings_behind;
            continue;
        }
        ExplainedCrossing e;
        e.t = c.t;
        e.kind = c.kind;
        e.prim = c.prim;
        if (std::isfinite(c.t)) {
            Hit hit;
            hit.t = c.t;
            hit.prim = c.prim;
            hit.part = c.part;
            hit.element = c.element;
            SurfacePoint sp = surface_point(scene, ray, hit);
            e.point = sp.point;
            e.normal = sp.normal;
        }
        path.crossings.push_back(e);
    }

    // The pieces of the half-line t >= 0.
    const double speed = glm::length(ray.dir);
    auto piece = [&](SegmentCategory cat, double t0, double t1) {
        path.pieces.push_back({cat, t0, t1, (t1 - t0) * speed});
    };
    std::vector<Segment> inside;
    for (const Segment& s : line.inside)
        if (s.t_out > 0.0) inside.push_back({std::max(0.0, s.t_in), s.t_out, s.touches});
    if (inside.empty()) {
        piece(path.crossings.empty() ? SegmentCategory::miss : SegmentCategory::touches_only, 0.0,
              kInfinity);
        return path;
    }
    if (inside.front().t_in > 0.0) piece(SegmentCategory::to_first_entry, 0.0, inside.front().t_in);
    for (size_t i = 0; i < inside.size(); ++i) {
        const Segment& s = inside[i];
        piece(s.touches > 0 ? SegmentCategory::inside_with_touches : SegmentCategory::inside,
              s.t_in, s.t_out);
        path.inside_length += (s.t_out - s.t_in) * speed;
        double d0 = s.t_in * speed, d1 = s.t_out * speed;
        path.central_factor += (d1 * d1 * d1 - d0 * d0 * d0) / 3.0;
    }
    if (!line.open_end) piece(SegmentCategory::after_last_exit, inside.back().t_out, kInfinity);
    return path;
}

}  // namespace strahl

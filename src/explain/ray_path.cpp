// Crossings, pieces and volume contributions of one ray.
#include "explain/ray_path.h"

#include <algorithm>
#include <cmath>

#include "intersect/queries.h"
#include "intersect/surface.h"

namespace strahl {

std::vector<RayPiece> ray_pieces(const LineSegments& line, const CrossingList& ahead,
                                 double speed) {
    std::vector<RayPiece> pieces;
    auto piece = [&](PieceCategory cat, double t0, double t1) {
        int touches =
            static_cast<int>(std::count_if(ahead.begin(), ahead.end(), [&](const auto& c) {
                return c.kind == CrossingKind::touch && c.t > t0 && c.t < t1;
            }));
        pieces.push_back({cat, t0, t1, (t1 - t0) * speed, touches});
    };
    std::vector<const Segment*> inside;
    for (const Segment& s : line.inside)
        if (s.t_out > 0.0) inside.push_back(&s);
    if (inside.empty()) {
        bool crosses = std::any_of(ahead.begin(), ahead.end(),
                                   [](const Crossing& c) { return c.kind != CrossingKind::touch; });
        PieceCategory cat = crosses         ? PieceCategory::surfaces_only
                            : ahead.empty() ? PieceCategory::miss
                                            : PieceCategory::touches_only;
        piece(cat, 0.0, kInfinity);
        return pieces;
    }
    if (inside.front()->t_in > 0.0) piece(PieceCategory::to_first_entry, 0.0, inside.front()->t_in);
    for (size_t i = 0; i < inside.size(); ++i) {
        const Segment& s = *inside[i];
        double t0 = std::max(0.0, s.t_in);
        PieceCategory cat = PieceCategory::inside;
        if (s.t_out == kInfinity)
            cat = PieceCategory::inside_to_infinity;
        else if (s.t_in < 0.0)
            cat = PieceCategory::inside_from_start;
        piece(cat, t0, s.t_out);
        if (cat == PieceCategory::inside && pieces.back().touches > 0)
            pieces.back().category = PieceCategory::inside_with_touches;
        if (i + 1 < inside.size()) piece(PieceCategory::between, s.t_out, inside[i + 1]->t_in);
    }
    // A line that leaves only at infinity (along inside a half-space) has no piece after it.
    if (!line.open_end && inside.back()->t_out < kInfinity)
        piece(PieceCategory::after_last_exit, inside.back()->t_out, kInfinity);
    return pieces;
}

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

    CrossingList ahead;
    for (const Crossing& c : all) {
        if (c.t < 0.0) {
            ++path.crossings_behind;
            continue;
        }
        ahead.push_back(c);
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
            e.probe = probe(scene.primitives[static_cast<size_t>(c.prim)].shape, c.part, c.element,
                            ray.at(c.t));
        }
        path.crossings.push_back(e);
    }

    const double speed = glm::length(ray.dir);
    path.pieces = ray_pieces(line, ahead, speed);
    for (const RayPiece& p : path.pieces) {
        if (!is_inside(p.category)) continue;
        path.inside_length += p.length;
        double d0 = p.t0 * speed, d1 = p.t1 * speed;
        path.central_factor += (d1 * d1 * d1 - d0 * d0 * d0) / 3.0;
    }
    return path;
}

}  // namespace strahl

// What one ray does along its way through a scene, for the ray explainer (`strahl ray`): every
// crossing with every object, checked against the object's equation (the Probe), the pieces
// between them in the coursework's categories, and what the ray would add to a volume estimate
// under either projection.
#pragma once

#include <optional>
#include <vector>

#include "core/ray.h"
#include "explain/piece_category.h"
#include "explain/probe.h"
#include "geometry/crossing.h"
#include "intersect/scene_bvh.h"
#include "intersect/segments.h"
#include "scene/scene.h"

namespace strahl {

/// A crossing with everything a student checks by hand.
struct ExplainedCrossing {
    double t = 0.0;
    Vec3 point{0.0};   ///< on the surface (moved onto it, as the shader sees it)
    Vec3 normal{0.0};  ///< outward unit normal of the object there
    CrossingKind kind = CrossingKind::touch;
    int prim = -1;
    /// The surface's equation at o + t·d, the point the ray itself reaches (no value for a
    /// crossing at infinity).
    std::optional<Probe> probe;
};

/// A piece of the ray between two crossings (or the origin, or infinity).
struct RayPiece {
    PieceCategory category = PieceCategory::miss;
    double t0 = 0.0;
    double t1 = 0.0;      ///< +inf for the piece after the last exit
    double length = 0.0;  ///< in scene units (t times |dir|)
    int touches = 0;      ///< touch points strictly between t0 and t1
};

struct RayPath {
    Ray ray;
    std::vector<ExplainedCrossing> crossings;  ///< t >= 0, in order
    int crossings_behind = 0;  ///< crossings of the line behind the origin (t < 0), not listed
    bool starts_inside = false;
    std::vector<RayPiece> pieces;  ///< the half-line t >= 0, in order, without gaps
    /// Parallel projection: the inside length (scene units); times the ray's cell area it is
    /// the ray's volume.
    double inside_length = 0.0;
    /// Central projection with the eye at the ray's origin: Σ (d₁³ − d₀³)/3 over the inside
    /// segments; times the ray's solid angle ω it is the ray's volume.
    double central_factor = 0.0;
};

/// Follows `ray` from t = 0 through every primitive of the scene (solids and surfaces; planes
/// too), with the inside decided by `rule`.
RayPath trace_ray_path(const Scene& scene, const Bvh& bvh, const Ray& ray, InsideRule rule);

/// The pieces of the half-line t >= 0 from the line's inside segments (intersect/segments.h) and
/// its crossings at t >= 0 (for the touches and whether anything is crossed at all).
std::vector<RayPiece> ray_pieces(const LineSegments& line, const CrossingList& ahead, double speed);

}  // namespace strahl

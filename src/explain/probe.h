// The Probe: a crossing checked against the surface's implicit equation. The point the ray
// reaches at the crossing's t, o + t·d, is put into the equation F = 0 of the surface it
// crosses, in that shape's own coordinates, so a student sees F ≈ 0 where the sheet computes
// it by hand (x² + y² − r² for the exercise's cylinder).
#pragma once

#include <string>

#include "core/math.h"
#include "geometry/hit.h"
#include "geometry/shape_fwd.h"

namespace strahl {

struct Probe {
    std::string equation;   ///< F in the shape's coordinates: "x^2 + y^2 - r^2"
    std::string constants;  ///< its constants: "r = 17"
    std::string frame;      ///< where those coordinates sit: "origin at the base, z along the axis"
    Vec3 local{0.0};        ///< the point in them
    double value = 0.0;     ///< F(local): < 0 inside the solid, > 0 outside
    /// |grad F| at the point: value / gradient is, to first order, the point's distance from
    /// the surface in the shape's units, so "≈ 0" can be judged against the shape's size.
    double gradient = 0.0;
};

/// The equation of the face `part` of `shape` (for a CSG solid or a mesh, of its leaf or
/// triangle `element`, as Crossing::element names it) at the world point `point`.
Probe probe(const Shape& shape, Part part, int element, const Vec3& point);

}  // namespace strahl

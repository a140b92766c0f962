// Closed test meshes made by the project itself (never downloaded), all wound outwards
// (counter-clockwise seen from outside) with shared vertices, and each with a volume that is
// known: exactly, or as a limit that tests can compare divergence_volume with.
#pragma once

#include "mesh/mesh.h"

namespace strahl {

/// The box [lo, hi] as 12 triangles over 8 vertices. Volume: the box's, exactly.
Mesh make_cube_mesh(const Vec3& lo, const Vec3& hi);

/// An icosahedron split `subdivisions` times (0 to 10): 20·4^s triangles, every vertex on the
/// sphere of `radius` about the origin. Inscribed, so its volume stays below 4/3·π·r³ and
/// approaches it as s grows.
Mesh make_icosphere(int subdivisions, double radius);

/// A ring torus about the z axis: tube centre at distance `major` from the axis, tube radius
/// `minor` < `major`, `segments` quads around the axis and `sides` around the tube (each at
/// least 3). The quads are planar trapezoids, so the volume is exactly
/// segments·sin(2π/segments) · (sides/2)·sin(2π/sides) · major·minor², which approaches
/// 2π²·major·minor² from below.
Mesh make_torus_mesh(double major, double minor, int segments, int sides);

/// A non-convex solid: the star polygon with `points` tips (radius `outer`, notches at radius
/// `inner`), extruded from z = 0 to `height` while it turns by `twist` radians, in `layers`
/// slices, closed with flat caps. Every slice has all its vertices in its two planes, so it is
/// a prismatoid: volume = height/6 · (2·A + 4·M), with A the star's area
/// (points·outer·inner·sin(π/points)) and M the area of the slice's middle cross-section; with
/// no twist that is A·height, and it approaches A·height as the layers grow.
Mesh make_twisted_solid(int points, double outer, double inner, double height, double twist,
                        int layers);

}  // namespace strahl

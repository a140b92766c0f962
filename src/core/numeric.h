// The one home of the core's tolerances and the small numerical helpers built on them.
// Every epsilon used by geometry, shading or rendering is named here, once.
#pragma once

#include <limits>

#include "core/math.h"

namespace strahl {

/// A chord shorter than this fraction of the shape's size is a touch (a tangent ray), not an
/// entry plus an exit. Quadrics lose about sqrt(machine epsilon) ~ 1.5e-8 of precision in the
/// chord near tangency, so the threshold sits well above that; it is far below anything a
/// pixel or a volume estimate can see.
inline constexpr double kTouchRel = 1e-6;

/// |d·n| <= kParallelRel·|d|·|n| means the ray runs parallel to a plane or an axis.
inline constexpr double kParallelRel = 1e-12;

/// A quadratic factor of a quartic whose discriminant is below zero by at most this, with the
/// roots scaled to about 1, has a double root rather than a complex pair: Ferrari's factors
/// carry rounding errors near 1e-14 there, and a pair this close to real has imaginary parts
/// under 1e-6 of the roots' size, so a line tangent to a torus stays a touch instead of
/// vanishing.
inline constexpr double kQuarticDoubleRel = 1e-12;

/// passes_clear (the sphere's and the cylinder's first test) rejects lines that pass farther
/// from the centre or axis than the radius by this relative margin of the squared distance,
/// with a test that needs no division. The margin is far above the rounding of either test, so
/// a line it rejects is one the exact test misses too: the answers are the same, only sooner.
inline constexpr double kQuickMissRel = 1e-6;

/// The cylinder's quick miss measures the line's distance from the axis with n = dir × axis,
/// whose rounding (a few ulps of |dir|) is all there is of n for a line along the axis; a far
/// origin then turns that noise into any distance at all. So it rejects only where |o·n| is at
/// least this fraction of |o|·|dir|, which keeps the rounding of o·n under a quarter of
/// kQuickMissRel: the lines it trusts are those more than ~4e-9 rad off the axis's direction.
inline constexpr double kAxisCrossFloor =
    16.0 * std::numeric_limits<double>::epsilon() / kQuickMissRel;

/// Secondary rays start this far off the surface, scaled by the hit point's magnitude
/// (mitsuba's (1 + max|p|)·ε), so the offset is right at every scale of the scene.
inline constexpr double kOffsetRel = 1e-9;

/// Shadow rays stop this fraction short of the light.
inline constexpr double kShadowEps = 1e-9;

/// Two vectors are parallel when |a×b| <= kDegenerateRel·|a|·|b| (e.g. camera up vs. view).
inline constexpr double kDegenerateRel = 1e-9;

/// A shape's transform must stretch it by at least this fraction of its greatest stretch in
/// every direction (1 / the condition number of its linear part); flatter, and rounding
/// decides what the rays see. A ray's rounding, taken into the shape's own space, grows with
/// the squash: a sphere squashed to 1e-12 of its width and seen from 700 widths away lost 1.3 %
/// of its volume and at 1e-11 1e-4, while at 1e-9 it measured as well as a round one. A
/// surface that is meant to be flat is a polygon or a plane.
inline constexpr double kFlatRel = 1e-9;

/// A polygon's vertices may lie this fraction of its size off its plane (rounding in the
/// input); farther, and it is not planar.
inline constexpr double kPlanarRel = 1e-6;

/// The solid checker pattern is evaluated this fraction of a square below the surface, so a
/// plane lying exactly on a checker boundary gets one colour, not noise.
inline constexpr double kCheckerNudge = 1e-6;

/// Two crossings of bare surfaces (mesh triangles, polygons) of the same kind closer than this,
/// relative to (1 + |t|), are one crossing reported twice: a line through an edge or a vertex
/// that several triangles share. Watertight triangle tests agree on such points to a few ulps.
inline constexpr double kSameCrossingRel = 1e-10;

/// Two mesh triangles met at one place whose unit normals' dot product is at most this face
/// opposite ways: a face doubled with both windings, which cancels. Their normals come from the
/// same corners in the other order, so they agree to a few ulps.
inline constexpr double kOppositeFacesDot = -(1.0 - 1e-9);

/// Crossings of two CSG leaves closer than this along the line, relative to the scene-scale
/// magnitude (1 + max|p|) of the point (as kOffsetRel) or to the way the line travelled to it
/// (|t·d|, for a line from far away), whichever is larger, are one place where both surfaces meet:
/// a face shared by two boxes, a sphere's cap cut flush by a plane. Computed by different
/// formulas, such crossings differ by a few ulps of the coordinates; taken together they leave
/// no sliver of zero length and no inner face. Well below kOffsetRel, so a ray leaving a CSG
/// surface never starts between two crossings of one such place.
inline constexpr double kCoincidentRel = 1e-12;

/// Move a point off a surface along its normal, to the side `towards` points to.
inline Vec3 offset_origin(const Vec3& p, const Vec3& normal, const Vec3& towards) {
    double offset = kOffsetRel * (1.0 + max_abs_component(p));
    return glm::dot(normal, towards) >= 0.0 ? p + offset * normal : p - offset * normal;
}

/// Roots of |o + t·d|² = r² for a 2D or 3D offset `o` from the centre (sphere, or cylinder in
/// the plane across its axis), in the closest-approach form: t_mid is the parameter of the point
/// nearest the centre and half² the squared half-chord in units of t. This keeps full precision
/// when the ray starts far away (Haines et al., "Precision Improvements for Ray/Sphere
/// Intersection", Ray Tracing Gems, 2019).
struct QuadricRoots {
    double t_mid = 0.0;
    double half = 0.0;   ///< half the chord in t; the roots are t_mid ± half
    bool touch = false;  ///< the chord is too short to be anything but a tangent
};

/// Whether the line o + t·d (dd = |d|²) surely passes farther than `radius` from the centre:
/// |o × d|² / |d|² is its squared distance, compared without a division (kQuickMissRel). Most
/// lines a BVH hands to a sphere or a cylinder miss it, and leave here.
inline bool passes_clear(const Vec3& o, const Vec3& d, double dd, double radius) {
    Vec3 across = glm::cross(o, d);
    return glm::dot(across, across) > (1.0 + kQuickMissRel) * (radius * radius) * dd;
}

template <class V>
inline bool solve_centered_quadric(const V& o, const V& d, double radius, QuadricRoots& out) {
    double dd = glm::dot(d, d);
    if (!(dd > 0.0)) return false;
    double t_mid = -glm::dot(o, d) / dd;
    V closest = o + t_mid * d;
    double h2 = radius * radius - glm::dot(closest, closest);
    double touch_h = 0.5 * kTouchRel * radius;
    if (h2 < 0.0) return false;
    out.t_mid = t_mid;
    out.touch = h2 <= touch_h * touch_h;
    out.half = out.touch ? 0.0 : std::sqrt(h2 / dd);
    return true;
}

/// A size that is never zero, to divide by: the floor of a degenerate shape's size (a cone
/// with both radii 0) and of the ray figure's window, where a true size of 0 would give a NaN.
/// Any real size is far larger; it only keeps 0 out of the denominator.
inline constexpr double kNonZeroSize = 1e-300;

/// A fitted volume view keeps a window of at least this fraction of the solids' size (a half
/// diagonal, or the angle a central view sees it under) in each direction: a flat solid (a disc
/// seen edge on) still needs a window with some height for its rays to be cast.
inline constexpr double kFlatWindowRel = 1e-3;

/// Volume mode says the solids overlap where the union's volume and the sum of the solids differ
/// by more than three standard errors and by more than this fraction of the volume: the two
/// sums round differently, by far less than this, even where the error bar is 0 (one lattice
/// of a box along the axes).
inline constexpr double kOverlapNoteRel = 1e-9;

/// The radius a mesh is framed with when it has no extent (all its vertices at one point), so
/// the camera stands somewhere other than on the point.
inline constexpr double kPointMeshRadius = 1e-9;

}  // namespace strahl

// Ray–cylinder intersection: the quadric across the axis (closest-approach form) and, for the
// capped solid, the slab between the two cap planes. The coursework's derivation is in
// docs/math.md; its worked example is a test.
#include "geometry/cylinder.h"

#include <algorithm>
#include <cmath>

#include "core/numeric.h"
#include "geometry/axial.h"
#include "geometry/chord.h"

namespace strahl {

namespace {

/// The line in the cylinder's frame: offsets along the axis and across it.
struct AxisFrame {
    double h0, dh;  ///< axial coordinate of the origin and its rate along the ray
    Vec3 o_perp, d_perp;
};

AxisFrame axis_frame(const Cylinder& c, const Ray& ray) {
    Vec3 o = ray.origin - c.base;
    AxisFrame f;
    f.h0 = glm::dot(o, c.axis);
    f.dh = glm::dot(ray.dir, c.axis);
    f.o_perp = o - f.h0 * c.axis;
    f.d_perp = ray.dir - f.dh * c.axis;
    return f;
}

bool runs_parallel(double component, const Vec3& dir) {
    return std::abs(component) <= kParallelRel * glm::length(dir);
}

/// Whether the line surely passes farther than the radius from the axis: the cheap test most
/// lines fail, tried before the frame is built. The line's distance from the axis is
/// |o·n| / |n| with o = origin - base and n = dir × axis, which is passes_clear's
/// |o_perp × d_perp| / |d_perp| in fewer operations, compared with the same margin. A line
/// along the axis, or so nearly along it that n is rounding (kAxisCrossFloor), is never
/// rejected: the frame's test decides (a ray refracted along a rod's axis, where o·n was
/// rounding times the distance to the base and the rod was missed).
bool passes_clear_of_axis(const Cylinder& c, const Ray& ray) {
    Vec3 o = ray.origin - c.base;
    Vec3 n = glm::cross(ray.dir, c.axis);
    double s = glm::dot(o, n);
    return s * s > (1.0 + kQuickMissRel) * (c.radius * c.radius) * glm::dot(n, n) &&
           s * s > kAxisCrossFloor * kAxisCrossFloor * glm::dot(o, o) * glm::dot(ray.dir, ray.dir);
}

/// The chord of the infinite cylinder, and the line's frame `f`; false if the line misses it.
bool side_chord(const Cylinder& c, const Ray& ray, AxisFrame& f, Chord& out) {
    if (passes_clear_of_axis(c, ray)) return false;
    f = axis_frame(c, ray);
    if (runs_parallel(glm::length(f.d_perp), ray.dir)) {
        // Along the axis: inside for ever or never.
        if (glm::dot(f.o_perp, f.o_perp) >= c.radius * c.radius) return false;
        out = Chord{};
        return true;
    }
    QuadricRoots r;
    if (!solve_centered_quadric(f.o_perp, f.d_perp, c.radius, r)) return false;
    out = Chord{r.t_mid - r.half, r.t_mid + r.half, Part::surface, Part::surface, r.touch};
    return true;
}

/// The chord of the closed, capped cylinder: the side chord clipped to the slab between caps.
bool capped_chord(const Cylinder& c, const Ray& ray, Chord& out) {
    AxisFrame f;
    Chord side;
    if (!side_chord(c, ray, f, side)) return false;
    Chord slab;
    if (runs_parallel(f.dh, ray.dir)) {
        if (f.h0 < 0.0 || f.h0 > c.height) return false;
    } else {
        double t_base = -f.h0 / f.dh;
        double t_top = (c.height - f.h0) / f.dh;
        if (t_base < t_top)
            slab = {t_base, t_top, Part::cap_base, Part::cap_top, false};
        else
            slab = {t_top, t_base, Part::cap_top, Part::cap_base, false};
    }
    out = side.t_in >= slab.t_in ? side : slab;
    out.t_out = side.t_out <= slab.t_out ? side.t_out : slab.t_out;
    out.part_out = side.t_out <= slab.t_out ? side.part_out : slab.part_out;
    if (out.t_in > out.t_out) return false;
    // A tangent to the side, or a line through the rim, leaves a chord of (almost) no length:
    // measured against the smaller of the radius and the height, so that a thin disc, whose
    // chords are about its height, keeps its inside.
    double chord = (out.t_out - out.t_in) * glm::length(ray.dir);
    out.touch = side.touch || chord <= kTouchRel * std::min(c.radius, c.height);
    return true;
}

bool within_height(const Cylinder& c, const AxisFrame& f, double t) {
    double h = f.h0 + t * f.dh;
    return h >= 0.0 && h <= c.height;
}

}  // namespace

Cylinder make_cylinder(const Vec3& base, const Vec3& top, double radius, CylinderKind kind) {
    Cylinder c;
    c.base = base;
    c.top = top;
    c.radius = radius;
    c.kind = kind;
    c.height = glm::length(top - base);
    c.axis = (top - base) / c.height;
    return c;
}

std::optional<Hit> first_hit(const Cylinder& c, const Ray& ray, Range range) {
    Chord chord;
    if (c.kind == CylinderKind::capped) {
        if (!capped_chord(c, ray, chord)) return std::nullopt;
        return chord_hit(chord, range);
    }
    AxisFrame f;
    if (!side_chord(c, ray, f, chord) || chord.touch) return std::nullopt;
    bool bounded = c.kind == CylinderKind::open;
    for (double t : {chord.t_in, chord.t_out}) {
        if (range.surrounds(t) && (!bounded || within_height(c, f, t)))
            return Hit{t, -1, Part::surface};
    }
    return std::nullopt;
}

void crossings(const Cylinder& c, const Ray& line, CrossingList& out) {
    Chord chord;
    if (c.kind == CylinderKind::capped) {
        if (capped_chord(c, line, chord)) append_chord(chord, out);
        return;
    }
    AxisFrame f;
    if (!side_chord(c, line, f, chord)) return;
    bool bounded = c.kind == CylinderKind::open;
    if (chord.touch) {
        if (!bounded || within_height(c, f, chord.t_in))
            out.push_back({chord.t_in, CrossingKind::touch, Part::surface});
        return;
    }
    if (!bounded || within_height(c, f, chord.t_in))
        out.push_back({chord.t_in, CrossingKind::enter, Part::surface});
    if (!bounded || within_height(c, f, chord.t_out))
        out.push_back({chord.t_out, CrossingKind::exit, Part::surface});
}

OnSurface surface_at(const Cylinder& c, const Vec3& p, Part part) {
    if (auto cap = cap_surface(c.base, c.axis, c.height, p, part)) return *cap;
    OnSurface at;
    AxialPoint a = axial_point(c.base, c.axis, p);
    at.normal = a.out;
    at.point = c.base + a.h * c.axis + c.radius * a.out;
    return at;
}

Bounds bounds(const Cylinder& c) {
    if (c.kind != CylinderKind::infinite) return bounds_between(c, 0.0, c.height);
    // Endless along its axis, but never farther from it than the radius: along a world axis the
    // cylinder's axis does not move on, its extent is finite. So an intersection of infinite
    // cylinders along different axes (a Steinmetz solid) has a finite box.
    Bounds b = Bounds::infinite();
    for (int i = 0; i < 3; ++i)
        if (c.axis[i] == 0.0) {
            b.lo[i] = c.base[i] - c.radius;
            b.hi[i] = c.base[i] + c.radius;
        }
    return b;
}

Bounds bounds_between(const Cylinder& c, double h_lo, double h_hi) {
    // The cross-sections are discs of the radius across the axis; their extent along each
    // world axis is r·sqrt(1 - axis_i²).
    Vec3 e = c.radius * glm::sqrt(glm::max(Vec3{0.0}, Vec3{1.0} - c.axis * c.axis));
    Vec3 lo = h_lo <= 0.0 ? c.base : c.base + h_lo * c.axis;
    Vec3 hi = h_hi >= c.height ? c.top : c.base + h_hi * c.axis;
    Bounds b;
    b.expand(lo - e);
    b.expand(lo + e);
    b.expand(hi - e);
    b.expand(hi + e);
    return b;
}

const char* to_string(CylinderKind kind) {
    switch (kind) {
        case CylinderKind::capped: return "capped";
        case CylinderKind::open: return "open";
        case CylinderKind::infinite: return "infinite";
    }
    return "?";
}

}  // namespace strahl

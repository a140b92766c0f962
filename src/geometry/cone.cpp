// Ray–cone intersection. Along the line, the squared distance from the axis minus the squared
// radius at that height is a quadratic q(t); the solid is where q(t) <= 0 between the cap planes.
#include "geometry/cone.h"

#include <algorithm>
#include <cmath>

#include "core/numeric.h"
#include "geometry/axial.h"
#include "geometry/chord.h"

namespace strahl {

namespace {

struct Frame {
    double h0, dh;   ///< axial coordinate of the origin, and its rate along the ray
    double a, b, c;  ///< q(t) = a t² + 2 b t + c
};

Frame frame(const Cone& cone, const Ray& ray) {
    Vec3 o = ray.origin - cone.base;
    Frame f;
    f.h0 = glm::dot(o, cone.axis);
    f.dh = glm::dot(ray.dir, cone.axis);
    Vec3 o_perp = o - f.h0 * cone.axis;
    Vec3 d_perp = ray.dir - f.dh * cone.axis;
    double r0 = cone.base_radius + cone.slope * f.h0;  // radius at the origin's height
    double dr = cone.slope * f.dh;
    f.a = glm::dot(d_perp, d_perp) - dr * dr;
    f.b = glm::dot(o_perp, d_perp) - r0 * dr;
    f.c = glm::dot(o_perp, o_perp) - r0 * r0;
    return f;
}

double size_of(const Cone& c) {
    return std::max({c.base_radius, c.top_radius, kNonZeroSize});
}

/// The roots of q, stable form; false if q has none. A root pair closer than kTouchRel of the
/// cone's size, real or (by rounding) complex, is a tangent (touch).
struct Roots {
    double t0, t1;
    bool touch;
};

bool roots(const Cone& cone, const Frame& f, const Ray& ray, Roots& out) {
    double dd = glm::dot(ray.dir, ray.dir);
    if (std::abs(f.a) <= kParallelRel * dd) {
        // Parallel to a generator line: q is linear.
        if (f.b == 0.0) return false;
        double t = -f.c / (2.0 * f.b);
        out = {t, t, false};
        return true;
    }
    // The roots are t = (-b ± √disc) / a, half a chord of √disc / |a| apart. A pair closer than
    // the touch tolerance is a tangent whether rounding left it just real or just complex.
    double disc = f.b * f.b - f.a * f.c;
    const double len = std::sqrt(dd), touch = kTouchRel * size_of(cone);
    const double touch_half = 0.5 * touch / len;
    if (disc < 0.0) {
        if (-disc > (f.a * touch_half) * (f.a * touch_half)) return false;
        disc = 0.0;
    }
    double root = std::sqrt(disc);
    double q = -(f.b + std::copysign(root, f.b));
    double t0 = q / f.a;
    double t1 = q != 0.0 ? f.c / q : t0;
    if (t0 > t1) std::swap(t0, t1);
    out = {t0, t1, (t1 - t0) * len <= touch};
    if (out.touch) out.t0 = out.t1 = 0.5 * (t0 + t1);
    return true;
}

/// The closed frustum's chord: {q <= 0} intersected with the slab between the caps.
bool capped_chord(const Cone& cone, const Ray& ray, Chord& out) {
    Frame f = frame(cone, ray);
    double s0 = -kInfinity, s1 = kInfinity;
    Part p0 = Part::surface, p1 = Part::surface;
    if (std::abs(f.dh) <= kParallelRel * glm::length(ray.dir)) {
        if (f.h0 < 0.0 || f.h0 > cone.height) return false;
    } else {
        double t_base = -f.h0 / f.dh, t_top = (cone.height - f.h0) / f.dh;
        if (t_base < t_top) {
            s0 = t_base, s1 = t_top, p0 = Part::cap_base, p1 = Part::cap_top;
        } else {
            s0 = t_top, s1 = t_base, p0 = Part::cap_top, p1 = Part::cap_base;
        }
    }
    // Where q(t) <= 0: between the roots when a > 0, outside them when a < 0.
    Roots r{};
    bool has_roots = roots(cone, f, ray, r);
    double lo = s0, hi = s1;
    Part plo = p0, phi = p1;
    auto clip = [&](double a_lo, double a_hi) {
        if (a_lo > lo) lo = a_lo, plo = Part::surface;
        if (a_hi < hi) hi = a_hi, phi = Part::surface;
    };
    bool linear = std::abs(f.a) <= kParallelRel * glm::dot(ray.dir, ray.dir);
    if (!has_roots) {
        if (f.a > 0.0 || (linear && f.c > 0.0)) return false;  // q > 0 everywhere
    } else if (linear) {
        // q(t) = 2b t + c: inside on one side of the root.
        if (f.b > 0.0)
            clip(-kInfinity, r.t0);
        else
            clip(r.t0, kInfinity);
    } else if (f.a > 0.0) {
        clip(r.t0, r.t1);
    } else {
        // Two half-lines; within the slab only one can hold the frustum. Keep the longer piece.
        double left = std::min(hi, r.t0) - lo;
        double right = hi - std::max(lo, r.t1);
        if (left >= right)
            clip(-kInfinity, r.t0);
        else
            clip(r.t1, kInfinity);
    }
    if (lo > hi) return false;
    out = {lo, hi, plo, phi, false};
    // A double root is a tangent only when a > 0; with a < 0 it is the apex of a line steeper
    // than the side, which passes into the solid there.
    // The chord's length against the smaller of the size and the height: a thin disc's
    // chords are about its height (as the cylinder's and the box's).
    out.touch =
        (r.touch && has_roots && f.a > 0.0 && plo == Part::surface) ||
        (hi - lo) * glm::length(ray.dir) <= kTouchRel * std::min(size_of(cone), cone.height);
    return true;
}

bool within_height(const Cone& cone, const Frame& f, double t) {
    double h = f.h0 + t * f.dh;
    return h >= 0.0 && h <= cone.height;
}

/// Where along the line to start solving: at its point nearest the cone's middle. From far
/// away the quadratic's terms nearly cancel (b² ≈ ac), and its roots lose about ε·t² (a ray
/// from 1e8 away missed its crossing by 0.06; docs/math.md §1); from near the cone they keep
/// the precision of the sphere's and the cylinder's closest-approach forms. Returns the line
/// from there: its t is the caller's less `shift`.
Ray from_near(const Cone& cone, const Ray& ray, double& shift) {
    const double dd = glm::dot(ray.dir, ray.dir);
    shift = dd > 0.0 ? glm::dot(0.5 * (cone.base + cone.top) - ray.origin, ray.dir) / dd : 0.0;
    return Ray{ray.at(shift), ray.dir};
}

/// The closed frustum's chord along `ray`, solved from near the cone.
bool capped_chord_from_near(const Cone& cone, const Ray& ray, Chord& out) {
    double s;
    if (!capped_chord(cone, from_near(cone, ray, s), out)) return false;
    out.t_in += s;
    out.t_out += s;
    return true;
}

}  // namespace

Cone make_cone(const Vec3& base, double base_radius, const Vec3& top, double top_radius,
               bool capped) {
    Cone c;
    c.base = base;
    c.top = top;
    c.base_radius = base_radius;
    c.top_radius = top_radius;
    c.capped = capped;
    c.height = glm::length(top - base);
    c.axis = (top - base) / c.height;
    c.slope = (top_radius - base_radius) / c.height;
    return c;
}

std::optional<Hit> first_hit(const Cone& c, const Ray& ray, Range range) {
    if (c.capped) {
        Chord chord;
        if (!capped_chord_from_near(c, ray, chord)) return std::nullopt;
        return chord_hit(chord, range);
    }
    double s;
    const Ray near = from_near(c, ray, s);
    Frame f = frame(c, near);
    Roots r;
    if (!roots(c, f, near, r) || r.touch) return std::nullopt;
    for (double t : {r.t0, r.t1})
        if (range.surrounds(t + s) && within_height(c, f, t)) return Hit{t + s, -1, Part::surface};
    return std::nullopt;
}

void crossings(const Cone& c, const Ray& line, CrossingList& out) {
    if (c.capped) {
        Chord chord;
        if (capped_chord_from_near(c, line, chord)) append_chord(chord, out);
        return;
    }
    double s;
    const Ray near = from_near(c, line, s);
    Frame f = frame(c, near);
    Roots r;
    if (!roots(c, f, near, r)) return;
    if (r.touch) {
        if (within_height(c, f, r.t0))
            out.push_back({r.t0 + s, CrossingKind::touch, Part::surface});
        return;
    }
    for (double t_near : {r.t0, r.t1}) {
        if (!within_height(c, f, t_near)) continue;
        const double t = t_near + s;
        bool entering = glm::dot(line.dir, surface_at(c, line.at(t), Part::surface).normal) < 0.0;
        out.push_back({t, entering ? CrossingKind::enter : CrossingKind::exit, Part::surface});
        if (r.t0 == r.t1) break;  // the linear case has one root
    }
}

OnSurface surface_at(const Cone& c, const Vec3& p, Part part) {
    if (auto cap = cap_surface(c.base, c.axis, c.height, p, part)) return *cap;
    OnSurface at;
    AxialPoint a = axial_point(c.base, c.axis, p);
    double r = c.base_radius + c.slope * a.h;
    // The gradient of |p⊥|² - r(h)²: radially out, tilted by the slope.
    at.normal = glm::normalize(a.out - c.slope * c.axis);
    at.point = c.base + a.h * c.axis + std::max(0.0, r) * a.out;
    return at;
}

Bounds bounds(const Cone& c) {
    Vec3 e = glm::sqrt(glm::max(Vec3{0.0}, Vec3{1.0} - c.axis * c.axis));
    Bounds b;
    b.expand(c.base - c.base_radius * e);
    b.expand(c.base + c.base_radius * e);
    b.expand(c.top - c.top_radius * e);
    b.expand(c.top + c.top_radius * e);
    return b;
}

}  // namespace strahl

// Ray–torus intersection. Along the line the implicit function (|p|² + R² - r²)² - 4R²·|p⊥|²
// is a quartic in t; it is written from the line's point nearest the centre, at unit speed, so
// its roots stay about the torus's size however far away the ray starts.
#include "geometry/torus.h"

#include <array>
#include <cmath>

#include "core/numeric.h"
#include "core/quartic.h"
#include "geometry/axial.h"

namespace strahl {

namespace {

/// The crossings of the whole line, in increasing t (in the caller's units).
struct TorusCrossings {
    int count = 0;
    std::array<Crossing, 4> x{};
};

void line_crossings(const Torus& tor, const Ray& line, TorusCrossings& out) {
    const double len = glm::length(line.dir);
    if (!(len > 0.0)) return;
    const Vec3 u = line.dir / len;
    const Vec3 o = line.origin - tor.center;
    const double s0 = -glm::dot(o, u);  // from the origin to the nearest point, in length
    const Vec3 near = o + s0 * u;
    const double m = glm::dot(near, near);
    const double big_r2 = tor.major * tor.major;
    const double outer = tor.major + tor.minor;
    if (m > outer * outer) return;  // beside the bounding sphere
    // With p(s) = near + s·u, |p|² = m + s² (near ⟂ u), and the part across the axis is
    // |near⊥|² + 2s·(near⊥·u⊥) + s²|u⊥|², where near⊥·u⊥ = -h0·hd since near·u = 0.
    const double h0 = glm::dot(near, tor.axis);
    const double hd = glm::dot(u, tor.axis);
    const Vec3 near_perp = near - h0 * tor.axis;
    const Vec3 u_perp = u - hd * tor.axis;
    const double k = m + big_r2 - tor.minor * tor.minor;
    // No cubic term: starting from the nearest point has already depressed the quartic.
    RealRoots s = solve_quartic(1.0, 0.0, 2.0 * k - 4.0 * big_r2 * glm::dot(u_perp, u_perp),
                                8.0 * big_r2 * h0 * hd,
                                k * k - 4.0 * big_r2 * glm::dot(near_perp, near_perp));
    // Roots closer than kTouchRel of the tube are one tangent point, which leaves the side the
    // line is on unchanged; the others alternate, starting outside.
    const double touch = kTouchRel * tor.minor;
    const auto n = static_cast<size_t>(s.count);
    bool inside = false;
    for (size_t i = 0; i < n;) {
        Crossing& c = out.x[static_cast<size_t>(out.count++)];
        if (i + 1 < n && s.x[i + 1] - s.x[i] <= touch) {
            c.t = (s0 + 0.5 * (s.x[i] + s.x[i + 1])) / len;
            c.kind = CrossingKind::touch;
            i += 2;
        } else {
            inside = !inside;
            c.t = (s0 + s.x[i]) / len;
            c.kind = inside ? CrossingKind::enter : CrossingKind::exit;
            ++i;
        }
    }
}

}  // namespace

std::optional<Hit> first_hit(const Torus& t, const Ray& ray, Range range) {
    TorusCrossings x;
    line_crossings(t, ray, x);
    for (int i = 0; i < x.count; ++i) {
        const Crossing& c = x.x[static_cast<size_t>(i)];
        if (c.kind != CrossingKind::touch && range.surrounds(c.t)) return Hit{c.t, -1, c.part};
    }
    return std::nullopt;
}

void crossings(const Torus& t, const Ray& line, CrossingList& out) {
    TorusCrossings x;
    line_crossings(t, line, x);
    out.insert(out.end(), x.x.begin(), x.x.begin() + x.count);
}

OnSurface surface_at(const Torus& t, const Vec3& p, Part) {
    OnSurface at;
    // The gradient points from the nearest at.point of the tube's middle circle to p.
    AxialPoint a = axial_point(t.center, t.axis, p);
    Vec3 ring = t.center + t.major * a.out;
    Vec3 off = p - ring;
    double len = glm::length(off);
    at.normal = len > 0.0 ? off / len : a.out;
    // Reprojected onto the tube, so the at.point's error is relative to its own magnitude.
    at.point = ring + t.minor * at.normal;
    return at;
}

Bounds bounds(const Torus& t) {
    // The middle circle reaches R·sqrt(1 - axis_i²) along each world axis; the tube adds r.
    Vec3 e = t.major * glm::sqrt(glm::max(Vec3{0.0}, Vec3{1.0} - t.axis * t.axis)) + t.minor;
    return {t.center - e, t.center + e};
}

}  // namespace strahl

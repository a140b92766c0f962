// Cubics by Cardano or the trigonometric form, quartics by Ferrari, both on a copy scaled so
// the roots are about 1 (no overflow, one absolute tolerance); every root is then polished by
// Newton on the polynomial as given, which restores the digits scaling and factoring cost.
#include "core/quartic.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <utility>

#include "core/math.h"
#include "core/numeric.h"

namespace strahl {

namespace {

constexpr int kNewtonSteps = 8;  // a simple root converges in two or three; a double one halves

/// Newton on the polynomial with coefficients c (highest power first), from x. A step is kept
/// only if it makes |p(x)| smaller, so an overshoot next to a double root is not taken.
template <size_t N>
double polish(const std::array<double, N>& c, double x) {
    auto eval = [&c](double t, double& slope) {
        double p = c[0];
        slope = 0.0;
        for (size_t i = 1; i < N; ++i) {
            slope = slope * t + p;
            p = p * t + c[i];
        }
        return p;
    };
    double slope;
    double fx = eval(x, slope);
    for (int i = 0; i < kNewtonSteps && fx != 0.0 && slope != 0.0; ++i) {
        double next = x - fx / slope;
        double next_slope;
        double fn = eval(next, next_slope);
        if (!(std::abs(fn) < std::abs(fx))) break;
        x = next;
        fx = fn;
        slope = next_slope;
    }
    return x;
}

/// A power of two near the size of the largest root of a monic polynomial whose lower
/// coefficients are `c` (Fujiwara's bound, within a factor of two); 1 if they are all zero.
double root_scale(std::initializer_list<double> c) {
    double s = 0.0;
    int power = 1;
    for (double k : c) s = std::max(s, std::pow(std::abs(k), 1.0 / power++));
    if (!(s > 0.0) || !std::isfinite(s)) return 1.0;
    return std::ldexp(1.0, std::ilogb(s));
}

/// The real roots of y² + b·y + c, a factor of a quartic scaled so its roots are at most about
/// 1: 0 or 2 of them. A discriminant that rounding alone could have pushed below zero gives a
/// double root.
int quadratic(double b, double c, double out[2]) {
    double half = 0.5 * b;
    double disc = half * half - c;
    if (disc < 0.0) {
        if (disc < -kQuarticDoubleRel) return 0;
        disc = 0.0;
    }
    if (disc == 0.0) {
        out[0] = out[1] = -half;
        return 2;
    }
    // The root of larger magnitude without cancellation, the other from the product c.
    double big = -(half + std::copysign(std::sqrt(disc), half));
    out[0] = big;
    out[1] = c / big;
    return 2;
}

/// Insertion sort: at most four values.
void sort_roots(RealRoots& r) {
    for (size_t i = 1; i < static_cast<size_t>(r.count); ++i)
        for (size_t j = i; j > 0 && r.x[j] < r.x[j - 1]; --j) std::swap(r.x[j], r.x[j - 1]);
}

}  // namespace

RealRoots solve_cubic(double a, double b, double c, double d) {
    const std::array<double, 4> given{a, b, c, d};
    double sb = b / a, sc = c / a, sd = d / a;
    const double scale = root_scale({sb, sc, sd});
    sb /= scale;
    sc /= scale * scale;
    sd /= scale * scale * scale;
    // Depressed: x = scale·(w - sb/3) turns it into w³ + p·w + q.
    const double shift = sb / 3.0;
    const double p = sc - sb * shift;
    const double q = (2.0 * shift * shift - sc) * shift + sd;
    const double disc = 0.25 * q * q + p * p * p / 27.0;
    RealRoots r;
    if (disc > 0.0) {
        // One real root (Cardano), from the cube root of larger magnitude.
        double u = std::cbrt(-0.5 * q - std::copysign(std::sqrt(disc), q));
        r.x[0] = u != 0.0 ? u - p / (3.0 * u) : 0.0;
        r.count = 1;
    } else if (p == 0.0) {
        r.x[0] = r.x[1] = r.x[2] = 0.0;
        r.count = 3;
    } else {
        // Three real roots: the trigonometric form.
        double rho = std::sqrt(-p / 3.0);
        double cos3 = std::clamp(-0.5 * q / (rho * rho * rho), -1.0, 1.0);
        double theta = std::acos(cos3) / 3.0;
        for (int k = 0; k < 3; ++k)
            r.x[static_cast<size_t>(k)] = 2.0 * rho * std::cos(theta - 2.0 * kPi * k / 3.0);
        r.count = 3;
    }
    for (int k = 0; k < r.count; ++k) {
        double& x = r.x[static_cast<size_t>(k)];
        x = polish(given, scale * (x - shift));
    }
    sort_roots(r);
    return r;
}

RealRoots solve_quartic(double a, double b, double c, double d, double e) {
    const std::array<double, 5> given{a, b, c, d, e};
    double sb = b / a, sc = c / a, sd = d / a, se = e / a;
    const double scale = root_scale({sb, sc, sd, se});
    const double s2 = scale * scale;
    sb /= scale;
    sc /= s2;
    sd /= s2 * scale;
    se /= s2 * s2;
    // Depressed: x = scale·(y - sb/4) turns it into y⁴ + p·y² + q·y + r.
    const double shift = 0.25 * sb;
    const double sh2 = shift * shift;
    const double p = sc - 6.0 * sh2;
    const double q = sd - 2.0 * sc * shift + 8.0 * sh2 * shift;
    const double r = se - sd * shift + sc * sh2 - 3.0 * sh2 * sh2;

    RealRoots out;
    double y[2];
    auto add = [&](int n) {
        for (int k = 0; k < n; ++k) out.x[static_cast<size_t>(out.count++)] = y[k];
    };
    // Ferrari: with m a root of the resolvent cubic, the quartic is
    // (y² + p/2 + m)² - 2m·(y - q/(4m))², the product of two real quadratics. The largest root
    // is >= 0 (the cubic is -q²/8 <= 0 at 0), and the largest keeps sqrt(2m) well conditioned.
    RealRoots resolvent = solve_cubic(1.0, p, 0.25 * p * p - r, -0.125 * q * q);
    const double m = resolvent.x[static_cast<size_t>(resolvent.count - 1)];
    if (q == 0.0 || !(m > 0.0)) {
        // Biquadratic: y² = z for each root z of z² + p·z + r.
        double z[2];
        int nz = quadratic(p, r, z);
        for (int k = 0; k < nz; ++k) add(quadratic(0.0, -z[k], y));
    } else {
        double s = std::sqrt(2.0 * m);
        double alpha = 0.5 * p + m - 0.5 * q / s;
        double beta = 0.5 * p + m + 0.5 * q / s;
        // alpha·beta = r: take the smaller from the larger, which has no cancellation.
        if (std::abs(alpha) < std::abs(beta))
            alpha = r / beta;
        else if (alpha != 0.0)
            beta = r / alpha;
        add(quadratic(s, alpha, y));
        add(quadratic(-s, beta, y));
    }
    for (int k = 0; k < out.count; ++k) {
        double& x = out.x[static_cast<size_t>(k)];
        x = polish(given, scale * (x - shift));
    }
    sort_roots(out);
    return out;
}

}  // namespace strahl

// Real roots of cubics and quartics, for the ray–torus intersection: Ferrari's factoring of the
// depressed quartic into two quadratics, each root then polished by Newton on the quartic given.
#pragma once

#include <array>

namespace strahl {

/// Real roots in increasing order; a double root appears twice.
struct RealRoots {
    int count = 0;
    std::array<double, 4> x{};
};

/// The real roots of a·x³ + b·x² + c·x + d (a != 0): one or three, each polished by Newton.
RealRoots solve_cubic(double a, double b, double c, double d);

/// The real roots of a·x⁴ + b·x³ + c·x² + d·x + e (a != 0): 0, 2 or 4 of them, always an even
/// count, since complex roots come in conjugate pairs. Accuracy is relative to the size of the
/// largest root: two roots closer than about 1e-6 of it, or a complex pair that near the real
/// line, come back as one double root (kQuarticDoubleRel). That suits the torus, whose
/// coefficients carry rounding at the scale of its size; roots far smaller than the largest
/// one lose digits the same way.
RealRoots solve_quartic(double a, double b, double c, double d, double e);

}  // namespace strahl

// The exact solid angle of an axis-aligned rectangle on the image plane at distance 1: what one
// pixel of a central projection subtends, so each ray's pyramid is weighed exactly.
#pragma once

#include <cmath>

namespace strahl {

/// Solid angle seen from the origin of the rectangle [x0, x1] × [y0, y1] in the plane z = 1.
/// The corner function F(x, y) = atan(xy / sqrt(1 + x² + y²)) is the solid angle of [0, x] ×
/// [0, y]; the rectangle is F's second difference (Mathar, "Solid angle of a rectangular plate",
/// 2015). Each pair is combined as atan(a) − atan(b) = atan((a − b) / (1 + ab)), which keeps the
/// digits a tiny pixel would otherwise lose to cancellation.
inline double rectangle_solid_angle(double x0, double x1, double y0, double y1) {
    auto g = [](double x, double y) { return x * y / std::sqrt(1.0 + x * x + y * y); };
    auto atan_diff = [](double a, double b) {
        // The identity holds for ab > -1; far from it the plain difference loses nothing.
        return a * b > -0.5 ? std::atan((a - b) / (1.0 + a * b)) : std::atan(a) - std::atan(b);
    };
    return atan_diff(g(x1, y1), g(x0, y1)) - atan_diff(g(x1, y0), g(x0, y0));
}

}  // namespace strahl

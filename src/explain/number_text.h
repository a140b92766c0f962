// How the ray explainer writes numbers: rounding error far below a value's size is cleaned away,
// so the exercise's t = 1/2 shows as 0.5 and I1 as (15, 8, 7), the numbers a student computes.
#pragma once

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/math.h"

namespace strahl {

/// A value within this fraction of its size (at least 1) of a multiple of 1e-9 is shown as
/// that multiple: rounding in the solvers leaves about 1e-15 of the size, so nothing a solver
/// actually computed is hidden.
inline constexpr double kShownRoundOffRel = 1e-12;

/// `digits` significant digits, "inf" and "-inf" for infinities, never "-0".
inline std::string number_text(double v, int digits = 10) {
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    double r = std::round(v * 1e9) / 1e9;
    if (std::abs(r - v) <= kShownRoundOffRel * std::max(1.0, std::abs(v))) v = r;
    return fmt::format("{:.{}g}", v == 0.0 ? 0.0 : v, digits);
}

/// "(x, y, z)" of number_text.
inline std::string vector_text(const Vec3& v, int digits = 10) {
    return fmt::format("({}, {}, {})", number_text(v.x, digits), number_text(v.y, digits),
                       number_text(v.z, digits));
}

}  // namespace strahl

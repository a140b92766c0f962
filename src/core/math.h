// Vector types for the whole core: GLM's double-precision vectors, nothing hand-rolled.
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

namespace strahl {

using Vec2 = glm::dvec2;
using Vec3 = glm::dvec3;
using Color = glm::dvec3;  ///< linear RGB

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

inline double max_abs_component(const Vec3& v) {
    return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

/// v / |v| for a finite non-zero v of any length. glm::normalize squares the components, and
/// below 1.5e-154 the squares underflow to 0 (a camera 'up 0 1e-200 0' would make every ray NaN),
/// so a vector shorter than kUnderflowLength is first divided by its largest component; a
/// longer one keeps glm::normalize's bits.
inline constexpr double kUnderflowLength = 1e-150;
inline Vec3 normalized(const Vec3& v) {
    const double m = max_abs_component(v);
    return m >= kUnderflowLength ? glm::normalize(v) : glm::normalize(v / m);
}

inline bool is_finite(const Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

inline double radians(double degrees) {
    return degrees * (kPi / 180.0);
}

}  // namespace strahl

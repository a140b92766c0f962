// The closed forms, one per solid.
#include "volume/exact_volume.h"

#include <cmath>
#include <numbers>
#include <type_traits>

namespace strahl {

namespace {

/// A frustum of radii r0 (at h = 0) and r1 (at h = height): πh/3·(r0² + r0·r1 + r1²), its
/// centroid at h/4·(r0² + 2r0·r1 + 3r1²)/(r0² + r0·r1 + r1²) along the axis.
double frustum_volume(double r0, double r1, double h) {
    return kPi * h / 3.0 * (r0 * r0 + r0 * r1 + r1 * r1);
}
double frustum_centroid_height(double r0, double r1, double h) {
    return h / 4.0 * (r0 * r0 + 2.0 * r0 * r1 + 3.0 * r1 * r1) / (r0 * r0 + r0 * r1 + r1 * r1);
}

}  // namespace

std::optional<double> exact_volume(const Shape& shape) {
    return std::visit(
        [](const auto& s) -> std::optional<double> {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, Sphere>) {
                return 4.0 / 3.0 * kPi * s.radius * s.radius * s.radius;
            } else if constexpr (std::is_same_v<T, Cylinder>) {
                if (s.kind != CylinderKind::capped) return std::nullopt;
                return kPi * s.radius * s.radius * s.height;
            } else if constexpr (std::is_same_v<T, Cone>) {
                if (!s.capped) return std::nullopt;
                return frustum_volume(s.base_radius, s.top_radius, s.height);
            } else if constexpr (std::is_same_v<T, Box>) {
                Vec3 e = s.hi - s.lo;
                return e.x * e.y * e.z;
            } else if constexpr (std::is_same_v<T, Torus>) {
                // Pappus: the tube's disc (πr²) swept around the circle of length 2πR.
                return 2.0 * kPi * kPi * s.major * s.minor * s.minor;
            } else if constexpr (std::is_same_v<T, Transformed>) {
                // An affine map scales every volume by |det| of its linear part.
                std::optional<double> v = exact_volume(*s.shape);
                if (!v) return std::nullopt;
                return *v * std::abs(glm::determinant(to_world(s).linear));
            } else {
                return std::nullopt;
            }
        },
        shape);
}

std::optional<Vec3> exact_centroid(const Shape& shape) {
    return std::visit(
        [](const auto& s) -> std::optional<Vec3> {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, Sphere>) {
                return s.center;
            } else if constexpr (std::is_same_v<T, Cylinder>) {
                if (s.kind != CylinderKind::capped) return std::nullopt;
                return 0.5 * (s.base + s.top);
            } else if constexpr (std::is_same_v<T, Cone>) {
                if (!s.capped) return std::nullopt;
                return s.base +
                       frustum_centroid_height(s.base_radius, s.top_radius, s.height) * s.axis;
            } else if constexpr (std::is_same_v<T, Box>) {
                return 0.5 * (s.lo + s.hi);
            } else if constexpr (std::is_same_v<T, Torus>) {
                return s.center;
            } else if constexpr (std::is_same_v<T, Transformed>) {
                // Affine maps keep centroids: the mean of the mapped points is the mapped mean.
                std::optional<Vec3> c = exact_centroid(*s.shape);
                if (!c) return std::nullopt;
                return to_world(s).point(*c);
            } else {
                return std::nullopt;
            }
        },
        shape);
}

}  // namespace strahl

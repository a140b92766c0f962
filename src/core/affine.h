// Affine maps of space: a 3×3 linear part and a translation. They place shapes in the scene
// (geometry/transformed.h); names say which way a map goes: to_world, to_local.
#pragma once

#include <cmath>
#include <glm/glm.hpp>

#include "core/math.h"

namespace strahl {

using Mat3 = glm::dmat3;

struct Affine {
    Mat3 linear{1.0};
    Vec3 offset{0.0};

    Vec3 point(const Vec3& p) const { return linear * p + offset; }
    /// Directions and differences of points: the translation does not apply.
    Vec3 vector(const Vec3& v) const { return linear * v; }
};

/// a after b: (a * b).point(p) == a.point(b.point(p)).
inline Affine operator*(const Affine& a, const Affine& b) {
    return {a.linear * b.linear, a.linear * b.offset + a.offset};
}

/// Requires an invertible linear part.
inline Affine inverse(const Affine& a) {
    Mat3 inv = glm::inverse(a.linear);
    return {inv, -(inv * a.offset)};
}

inline Affine translation(const Vec3& by) {
    return {Mat3{1.0}, by};
}

inline Affine scaling(const Vec3& factors) {
    Mat3 m{1.0};
    for (int k = 0; k < 3; ++k) m[k][k] = factors[k];
    return {m, Vec3{0.0}};
}

/// Rotation by `degrees` about the unit `axis`, counter-clockwise when the axis points at the
/// viewer (the right-hand rule). Multiples of 90° are exact, so a box turned a quarter turn
/// still has axis-aligned faces.
inline Affine rotation(const Vec3& axis, double degrees) {
    double turns = degrees / 90.0;
    double c, s;
    if (turns == std::floor(turns)) {
        static constexpr double kCos[] = {1.0, 0.0, -1.0, 0.0};
        static constexpr double kSin[] = {0.0, 1.0, 0.0, -1.0};
        auto quarter = static_cast<long long>(std::fmod(turns, 4.0));
        auto k = static_cast<size_t>((quarter + 4) % 4);
        c = kCos[k];
        s = kSin[k];
    } else {
        c = std::cos(radians(degrees));
        s = std::sin(radians(degrees));
    }
    // Rodrigues: R·v = v·cos + (axis × v)·sin + axis·(axis·v)·(1 − cos), column by column.
    Mat3 m;
    for (int k = 0; k < 3; ++k) {
        Vec3 e{0.0};
        e[k] = 1.0;
        m[k] = e * c + glm::cross(axis, e) * s + axis * (axis[k] * (1.0 - c));
    }
    return {m, Vec3{0.0}};
}

}  // namespace strahl

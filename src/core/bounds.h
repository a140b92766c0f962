// Axis-aligned bounding boxes, for acceleration structures and for fitting volume-mode views.
#pragma once

#include <array>
#include <cstddef>

#include "core/math.h"

namespace strahl {

struct Bounds {
    Vec3 lo{kInfinity};
    Vec3 hi{-kInfinity};

    bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
    bool finite() const { return is_finite(lo) && is_finite(hi); }
    Vec3 center() const { return 0.5 * (lo + hi); }
    Vec3 extent() const { return hi - lo; }
    /// Corner k of 8: bit 0 picks hi.x over lo.x, bit 1 hi.y, bit 2 hi.z.
    Vec3 corner(int k) const {
        return {k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z};
    }
    std::array<Vec3, 8> corners() const {
        std::array<Vec3, 8> c;
        for (int k = 0; k < 8; ++k) c[static_cast<std::size_t>(k)] = corner(k);
        return c;
    }

    void expand(const Vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void expand(const Bounds& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    /// Whether the two boxes share any point (touching counts).
    bool overlaps(const Bounds& b) const {
        return lo.x <= b.hi.x && b.lo.x <= hi.x && lo.y <= b.hi.y && b.lo.y <= hi.y &&
               lo.z <= b.hi.z && b.lo.z <= hi.z;
    }
    static Bounds infinite() { return {Vec3{-kInfinity}, Vec3{kInfinity}}; }
};

/// The box's surface area (0 for an empty box): what the surface area heuristic weighs.
inline double surface_area(const Bounds& b) {
    if (b.empty()) return 0.0;
    Vec3 e = b.extent();
    return 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x);
}

}  // namespace strahl

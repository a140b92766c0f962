// Random numbers and directions for the property tests, from a seeded generator so every run
// draws the same rays.
#pragma once

#include <random>

#include "core/math.h"

namespace strahl::testing {

inline double uniform(std::mt19937_64& rng, double lo = 0.0, double hi = 1.0) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// A uniformly distributed unit vector (rejection sampling in the unit ball).
inline Vec3 random_unit(std::mt19937_64& rng) {
    for (;;) {
        Vec3 v{uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)};
        double l2 = glm::dot(v, v);
        if (l2 <= 1.0 && l2 > 1e-6) return glm::normalize(v);
    }
}

}  // namespace strahl::testing

// The supersampling patterns.
#include "render/sampling.h"

#include <cmath>

namespace strahl {

std::vector<Vec2> pixel_samples(int count) {
    std::vector<Vec2> samples;
    if (count < 1) return samples;
    samples.reserve(static_cast<size_t>(count));
    int k = static_cast<int>(std::lround(std::sqrt(static_cast<double>(count))));
    if (k * k == count) {
        for (int j = 0; j < k; ++j)
            for (int i = 0; i < k; ++i) samples.push_back({(i + 0.5) / k, (j + 0.5) / k});
        return samples;
    }
    // R2: the generalised golden ratio in two dimensions, the root of x³ = x + 1.
    const double g = 1.32471795724474602596;
    const Vec2 alpha{1.0 / g, 1.0 / (g * g)};
    for (int n = 0; n < count; ++n) {
        Vec2 p = Vec2{0.5} + alpha * static_cast<double>(n);
        samples.push_back(p - glm::floor(p));
    }
    return samples;
}

}  // namespace strahl

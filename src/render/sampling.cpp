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
    // A golden-ratio (Fibonacci) lattice: one sample per column of width 1/n, heights spaced by
    // the golden ratio. The start height pairs sample i with sample n-1-i symmetrically about
    // the centre, so the set's mean is exactly the pixel centre.
    const double phi = 0.61803398874989484820;  // (sqrt(5) - 1) / 2
    double start = (1.0 - (count - 1) * phi) / 2.0;
    for (int i = 0; i < count; ++i) {
        double y = start + i * phi;
        samples.push_back({(i + 0.5) / count, y - std::floor(y)});
    }
    return samples;
}

}  // namespace strahl

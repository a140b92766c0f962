// The sRGB transfer curve (IEC 61966-2-1): images are linear inside strahl and encoded on the
// way to an 8-bit file; colours picked on screen (a colour map) are decoded on the way in.
#pragma once

#include <algorithm>
#include <cmath>

namespace strahl {

/// Linear [0, 1] to the sRGB-encoded value.
inline float srgb_from_linear(float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

/// sRGB-encoded [0, 1] to linear.
inline float linear_from_srgb(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

}  // namespace strahl

// A linear floating-point RGB image: the renderer's output, before any file format.
#pragma once

#include <vector>

#include "core/math.h"
#include "core/zeroed_pages.h"

namespace strahl {

struct Image {
    int width = 0;  ///< pixels in this image
    int height = 0;
    /// Where this image sits in the full frame (non-zero for a --region render).
    int x_origin = 0;
    int y_origin = 0;
    int full_width = 0;
    int full_height = 0;
    std::vector<float, ZeroedAllocator<float>> rgb;  ///< width·height·3, rows top to bottom

    Image() = default;
    Image(int w, int h)
        : width(w),
          height(h),
          full_width(w),
          full_height(h),
          rgb(static_cast<size_t>(w) * static_cast<size_t>(h) * 3) {}

    size_t index(int x, int y) const {
        return (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 3;
    }
    void set(int x, int y, const Color& c) {
        size_t i = index(x, y);
        rgb[i] = static_cast<float>(c.r);
        rgb[i + 1] = static_cast<float>(c.g);
        rgb[i + 2] = static_cast<float>(c.b);
    }
    Color get(int x, int y) const {
        size_t i = index(x, y);
        return {rgb[i], rgb[i + 1], rgb[i + 2]};
    }
};

}  // namespace strahl

// The Netpbm files strahl writes by hand: PPM (8-bit sRGB) and PFM (linear float). Neither
// records a region's place in the full frame: the formats have no field for it.
#pragma once

#include <string>

#include "core/image.h"

namespace strahl {

/// Binary PPM (P6): "P6\n<width> <height>\n255\n", then the rows top to bottom, three bytes a
/// pixel through encode_srgb8 (io/image_formats.h).
std::string encode_ppm(const Image& image);

/// PFM, colour ("PF\n<width> <height>\n-1.0\n"): the negative scale says little-endian; then
/// the rows bottom to top, as the format has them, three 32-bit floats a pixel, the linear
/// values as rendered (not clamped).
std::string encode_pfm(const Image& image);

}  // namespace strahl

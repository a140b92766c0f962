// PNG files encoded by strahl itself with libpng, so that a render to PNG loads no image library
// but libpng. The bytes are those OpenImageIO's PNG writer gives for the same settings, so files
// written either way are the same.
#pragma once

#include <string>

#include "core/image.h"

namespace strahl {

/// The PNG file of the image: 8-bit RGB through encode_srgb8 (io/image_formats.h), marked as
/// sRGB (sRGB, gAMA and cHRM chunks), its place in the full frame as oFFs (0 0 for a whole
/// frame), the text chunks "oiio:ColorSpace" = "sRGB" (what OpenImageIO reads as the colour
/// space) and "Software" = "strahl". Throws RuntimeFailure if libpng fails (out of memory).
std::string encode_png(const Image& image);

}  // namespace strahl

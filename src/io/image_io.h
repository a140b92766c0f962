// Image files through OpenImageIO: the only code that includes it. The strahl executable loads
// this code as a module for the formats it does not encode itself (io/save_image.h); tests and
// tools link it directly, and read every image through it.
#pragma once

#include <string>

#include "core/image.h"
#include "io/image_formats.h"

namespace strahl {

/// Writes the image: 8-bit formats (.png .jpg .jpeg .tif .tiff .ppm .bmp .tga) get the sRGB
/// transfer curve, clamped to [0, 1]; .exr (half float), .hdr and .pfm (float) stay linear.
/// PNG, PPM and PFM are strahl's own encoders (io/own_formats.h), the rest OpenImageIO's. A
/// region image records its place in the full frame where the format can (EXR, TIFF: data
/// window; PNG: oFFs). The file is written under a temporary name and renamed into place, so an
/// existing file is untouched until the new one is complete. Throws RuntimeFailure on failure.
void write_image(const std::string& path, const Image& image);

/// Reads an image as linear float RGB (sRGB-decoded where the file is 8-bit). Throws
/// RuntimeFailure if it cannot be read. Used by tests and tools.
Image read_image(const std::string& path);

}  // namespace strahl

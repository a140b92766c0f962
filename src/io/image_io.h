// Image files. The only part of strahl that knows OpenImageIO: everything else sees an Image.
#pragma once

#include <string>

#include "render/image.h"

namespace strahl {

/// Throws InputError unless the path's extension names a format we write (checked before any
/// rendering, so a bad -o costs nothing and creates nothing).
void check_output_path(const std::string& path);

/// Writes the image: 8-bit formats (.png .jpg .jpeg .tif .tiff .ppm .bmp .tga) get the sRGB
/// transfer curve, clamped to [0, 1]; .exr (half float) and .hdr stay linear. A region image
/// records its place in the full frame where the format can (EXR, TIFF: data window; PNG:
/// oFFs). The file is written under a temporary name and renamed into place, so an existing
/// file is untouched until the new one is complete. Throws RuntimeFailure on failure.
void write_image(const std::string& path, const Image& image);

/// Reads an image as linear float RGB (sRGB-decoded where the file is 8-bit). Throws
/// RuntimeFailure if it cannot be read. Used by tests and tools.
Image read_image(const std::string& path);

/// The 8-bit value strahl writes for a linear value: round(255 · sRGB(clamp(v, 0, 1))).
unsigned char encode_srgb8(float linear);

/// The formats write_image supports, for --help: "png jpg jpeg tif tiff ppm bmp tga exr hdr".
std::string supported_output_formats();

}  // namespace strahl

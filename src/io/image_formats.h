// The image formats strahl writes and how their pixels are encoded. Needs no image library, so
// the command line checks an output path, and knows whether it needs OpenImageIO, before any
// work.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "core/srgb.h"

namespace strahl {

/// Who encodes a format's files: strahl itself (io/png_encoder.h, io/pnm_encoder.h) or
/// OpenImageIO, through the image module (io/image_module.h).
enum class Encoder { png, ppm, pfm, image_library };

struct FormatInfo {
    std::string_view extension;  ///< lower case, without the dot
    bool linear;                 ///< float and linear (true) or 8-bit sRGB (false)
    Encoder encoder;
};

/// The format a path's extension names (case-insensitive), or nullptr.
const FormatInfo* find_format(const std::string& path);

/// Throws InputError unless the path's extension names a format we write.
void check_output_format(const std::string& path);

/// Throws InputError unless the path is not empty, its extension names a format we write, it
/// is no folder, and its folder (behind its symbolic links) exists and takes a new file: what
/// the commands check before any rendering, so a bad -o costs nothing and leaves nothing. (A
/// folder gone by the time of the write is the write's failure.)
void check_output_path(const std::string& path);

/// The formats strahl writes, for --help: "png jpg jpeg tif tiff ppm pfm bmp tga exr hdr".
std::string supported_output_formats();

/// The 8-bit value strahl writes for a linear value: round(255 · sRGB(clamp(v, 0, 1))).
unsigned char encode_srgb8(float linear);
/// encode_srgb8 of every value, into out[0 .. linear.size()).
void encode_srgb8(std::span<const float> linear, unsigned char* out);
/// The same from the formula, a pow per call: the reference encode_srgb8 is tested against.
unsigned char encode_srgb8_exact(float linear);

}  // namespace strahl

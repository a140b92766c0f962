// The formats strahl encodes itself (PNG, PPM, PFM): written without OpenImageIO, by the
// executable and by the image library's writer (io/image_io.h) alike, so both give the same bytes.
#pragma once

#include <string>

#include "core/image.h"
#include "io/image_formats.h"

namespace strahl {

/// Whether strahl encodes the format itself (its encoder is not Encoder::image_library).
bool is_own_format(const FormatInfo& format);

/// The file's bytes in one of strahl's own formats (is_own_format).
std::string encode_own_format(const FormatInfo& format, const Image& image);

/// Encodes the image in its own format and writes it through core/file_output.h (temporary
/// file, sync, rename). Throws RuntimeFailure "cannot write '<path>': <reason>".
void write_own_format(const std::string& path, const FormatInfo& format, const Image& image);

}  // namespace strahl

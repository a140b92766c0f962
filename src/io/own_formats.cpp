// Strahl's own encoders behind one switch, and their atomic write.
#include "io/own_formats.h"

#include <fmt/core.h>

#include "core/diag.h"
#include "core/file_output.h"
#include "io/png_encoder.h"
#include "io/pnm_encoder.h"

namespace strahl {

bool is_own_format(const FormatInfo& format) {
    return format.encoder != Encoder::image_library;
}

std::string encode_own_format(const FormatInfo& format, const Image& image) {
    switch (format.encoder) {
        case Encoder::png: return encode_png(image);
        case Encoder::ppm: return encode_ppm(image);
        case Encoder::pfm: return encode_pfm(image);
        case Encoder::image_library: break;
    }
    throw RuntimeFailure(
        fmt::format("strahl does not encode .{} itself (OpenImageIO does)", format.extension));
}

void write_own_format(const std::string& path, const FormatInfo& format, const Image& image) {
    std::string bytes;
    try {
        bytes = encode_own_format(format, image);
    } catch (const RuntimeFailure& e) {
        throw RuntimeFailure(fmt::format("cannot write '{}': {}", path, e.what()));
    }
    write_file_atomically(path, bytes);
}

}  // namespace strahl

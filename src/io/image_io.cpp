// Writing and reading image files through OpenImageIO (strahl's own formats through their own
// encoders).
#include "io/image_io.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string_view>

#include "core/diag.h"
#include "core/file_output.h"
#include "io/image_formats.h"
#include "io/own_formats.h"

namespace strahl {

namespace {

namespace fs = std::filesystem;

/// Whether the format's encoder writes into memory here. The encoders' own file handling
/// misses write errors (libjpeg exits the process), so they encode into memory and
/// write_file_atomically writes the file. TIFF is the exception: OpenImageIO 2.4's TIFF writer
/// leaves out the image directory when it writes to memory, and its file writes do report errors.
bool encodes_in_memory(const FormatInfo& format) {
    return format.extension != "tif" && format.extension != "tiff";
}

}  // namespace

void write_image(const std::string& path, const Image& image) {
    check_output_format(path);
    const FormatInfo* format = find_format(path);
    if (is_own_format(*format)) {
        write_own_format(path, *format, image);
        return;
    }

    OIIO::ImageSpec spec(image.width, image.height, 3,
                         format->linear ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    spec.x = image.x_origin;
    spec.y = image.y_origin;
    spec.full_x = 0;
    spec.full_y = 0;
    spec.full_width = image.full_width;
    spec.full_height = image.full_height;
    spec.attribute("oiio:ColorSpace", format->linear ? "Linear" : "sRGB");
    spec.attribute("Software", "strahl");
    if (format->extension == "exr") spec.set_format(OIIO::TypeDesc::HALF);
    if (format->extension == "jpg" || format->extension == "jpeg")
        spec.attribute("Compression", "jpeg:95");

    std::vector<unsigned char> bytes;
    const void* pixels = image.rgb.data();
    OIIO::TypeDesc pixel_type = OIIO::TypeDesc::FLOAT;
    if (!format->linear) {
        bytes.resize(image.rgb.size());
        encode_srgb8(image.rgb, bytes.data());
        pixels = bytes.data();
        pixel_type = OIIO::TypeDesc::UINT8;
    }

    fs::path target;
    try {
        target = resolve_output(path);
    } catch (const RuntimeFailure& e) {
        throw RuntimeFailure(fmt::format("cannot write '{}': {}", path, e.what()));
    }
    fs::path temp = temporary_path(target);
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throw RuntimeFailure(fmt::format("cannot write '{}': {}", path, OIIO::geterror()));
    auto fail = [&](const std::string& why) {
        out.reset();
        std::error_code ignored;
        fs::remove(temp, ignored);
        throw RuntimeFailure(fmt::format("cannot write '{}': {}", path, why));
    };
    // Encoded (in memory, for most formats), written to the temporary file, synced and
    // renamed: a failure at any point leaves the old file as it was and no temporary file.
    const bool in_memory = encodes_in_memory(*format);
    std::vector<unsigned char> encoded;
    OIIO::Filesystem::IOVecOutput memory(encoded);
    if (in_memory && (!out->supports("ioproxy") || !out->set_ioproxy(&memory)))
        fail("the image library cannot encode this format in memory");
    if (!out->open(temp.string(), spec)) fail(out->geterror());
    if (!out->write_image(pixel_type, pixels)) fail(out->geterror());
    if (!out->close()) fail(out->geterror());
    out.reset();
    if (in_memory) {
        write_file_atomically(
            path, std::string_view(reinterpret_cast<const char*>(encoded.data()), encoded.size()));
        return;
    }
    // TIFF: the image library wrote the temporary file itself.
    if (!sync_file(temp)) fail(std::strerror(errno != 0 ? errno : EIO));
    try {
        replace_with(temp, target);
    } catch (const RuntimeFailure& e) {
        fail(e.what());
    }
}

Image read_image(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw RuntimeFailure(fmt::format("cannot read '{}': {}", path, OIIO::geterror()));
    const OIIO::ImageSpec& spec = in->spec();
    Image image(spec.width, spec.height);
    image.x_origin = spec.x;
    image.y_origin = spec.y;
    image.full_width = spec.full_width;
    image.full_height = spec.full_height;
    std::vector<float> all(static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height) *
                           static_cast<size_t>(spec.nchannels));
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data()))
        throw RuntimeFailure(fmt::format("cannot read '{}': {}", path, in->geterror()));
    bool srgb = spec.format == OIIO::TypeDesc::UINT8;
    auto channels = static_cast<size_t>(spec.nchannels);
    for (size_t p = 0; p < all.size() / channels; ++p) {
        for (size_t c = 0; c < 3; ++c) {
            float v = all[p * channels + std::min(c, channels - 1)];
            image.rgb[p * 3 + c] = srgb ? linear_from_srgb(v) : v;
        }
    }
    return image;
}

}  // namespace strahl

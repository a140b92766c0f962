// Writing and reading image files through OpenImageIO.
#include "io/image_io.h"

#include <OpenImageIO/imageio.h>
#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string_view>

#include "core/diag.h"

namespace strahl {

namespace {

namespace fs = std::filesystem;

struct FormatInfo {
    std::string_view extension;
    bool linear;  ///< float and linear (true) or 8-bit sRGB (false)
};

constexpr std::array kFormats{
    FormatInfo{"png", false}, FormatInfo{"jpg", false},  FormatInfo{"jpeg", false},
    FormatInfo{"tif", false}, FormatInfo{"tiff", false}, FormatInfo{"ppm", false},
    FormatInfo{"bmp", false}, FormatInfo{"tga", false},  FormatInfo{"exr", true},
    FormatInfo{"hdr", true},
};

const FormatInfo* find_format(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    if (!ext.empty()) ext.erase(0, 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (const FormatInfo& f : kFormats)
        if (f.extension == ext) return &f;
    return nullptr;
}

float srgb_from_linear(float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

float linear_from_srgb(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

/// The temporary name sits beside the target (so rename() cannot cross file systems) and
/// keeps its extension (OpenImageIO picks the format by it).
fs::path temporary_path(const fs::path& target) {
    std::string name = fmt::format(".{}.strahl-tmp-{}{}", target.stem().string(),
                                   static_cast<long>(getpid()), target.extension().string());
    return target.parent_path() / name;
}

}  // namespace

unsigned char encode_srgb8(float linear) {
    return static_cast<unsigned char>(std::lround(255.0f * srgb_from_linear(linear)));
}

std::string supported_output_formats() {
    std::string list;
    for (const FormatInfo& f : kFormats) {
        if (!list.empty()) list += ' ';
        list += f.extension;
    }
    return list;
}

void check_output_path(const std::string& path) {
    if (!find_format(path))
        throw InputError(fmt::format("cannot write '{}': unknown image format (use one of: {})",
                                     path, supported_output_formats()));
}

void write_image(const std::string& path, const Image& image) {
    const FormatInfo* format = find_format(path);
    if (!format) check_output_path(path);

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
        std::transform(image.rgb.begin(), image.rgb.end(), bytes.begin(), encode_srgb8);
        pixels = bytes.data();
        pixel_type = OIIO::TypeDesc::UINT8;
    }

    fs::path target(path);
    fs::path temp = temporary_path(target);
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throw RuntimeFailure(fmt::format("cannot write '{}': {}", path, OIIO::geterror()));
    auto fail = [&](const std::string& why) {
        out.reset();
        std::error_code ignored;
        fs::remove(temp, ignored);
        throw RuntimeFailure(fmt::format("cannot write '{}': {}", path, why));
    };
    if (!out->open(temp.string(), spec)) fail(out->geterror());
    if (!out->write_image(pixel_type, pixels)) fail(out->geterror());
    if (!out->close()) fail(out->geterror());
    out.reset();
    std::error_code ec;
    fs::rename(temp, target, ec);
    if (ec) fail(ec.message());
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

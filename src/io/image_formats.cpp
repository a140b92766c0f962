// The table of output formats and the sRGB transfer curve.
#include "io/image_formats.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

#include "core/diag.h"

namespace strahl {

namespace {

constexpr std::array kFormats{
    FormatInfo{"png", false}, FormatInfo{"jpg", false},  FormatInfo{"jpeg", false},
    FormatInfo{"tif", false}, FormatInfo{"tiff", false}, FormatInfo{"ppm", false},
    FormatInfo{"bmp", false}, FormatInfo{"tga", false},  FormatInfo{"exr", true},
    FormatInfo{"hdr", true},
};

}  // namespace

const FormatInfo* find_format(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    if (!ext.empty()) ext.erase(0, 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (const FormatInfo& f : kFormats)
        if (f.extension == ext) return &f;
    return nullptr;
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
        throw InputError("cannot write '" + path + "': unknown image format (use one of: " +
                         supported_output_formats() + ")");
}

unsigned char encode_srgb8(float linear) {
    return static_cast<unsigned char>(std::lround(255.0f * srgb_from_linear(linear)));
}

}  // namespace strahl

// The table of output formats and the sRGB transfer curve.
#include "io/image_formats.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>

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

unsigned char encode_srgb8_exact(float linear) {
    return static_cast<unsigned char>(std::lround(255.0f * srgb_from_linear(linear)));
}

namespace {

/// lower[k] is the least float that encodes to k or more (k = 1..255), found by bisection over
/// the bit patterns of [0, 1], which are ordered as the floats are. The curve rises, so a value
/// encodes to the number of thresholds at or below it: exactly encode_srgb8_exact, without a
/// pow per channel (the test compares the two).
std::array<float, 256> srgb8_thresholds() {
    std::array<float, 256> lower{};
    lower[0] = -std::numeric_limits<float>::infinity();
    for (int k = 1; k < 256; ++k) {
        std::uint32_t lo = 0, hi = std::bit_cast<std::uint32_t>(1.0f);  // encode(hi) = 255 >= k
        while (lo < hi) {
            std::uint32_t mid = lo + (hi - lo) / 2;
            if (encode_srgb8_exact(std::bit_cast<float>(mid)) >= k)
                hi = mid;
            else
                lo = mid + 1;
        }
        lower[static_cast<size_t>(k)] = std::bit_cast<float>(lo);
    }
    return lower;
}

}  // namespace

unsigned char encode_srgb8(float linear) {
    static const std::array<float, 256> lower = srgb8_thresholds();
    // Branch-free binary search; NaN passes no threshold and encodes to 0, as lround's does.
    size_t k = 0;
    for (size_t step = 128; step > 0; step /= 2)
        if (linear >= lower[k + step]) k += step;
    return static_cast<unsigned char>(k);
}

}  // namespace strahl

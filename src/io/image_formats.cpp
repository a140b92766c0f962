// The table of output formats and the sRGB transfer curve.
#include "io/image_formats.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>

#include "core/diag.h"
#include "core/file_extension.h"
#include "core/file_output.h"

namespace strahl {

namespace {

constexpr Encoder kLibrary = Encoder::image_library;
constexpr std::array kFormats{
    FormatInfo{"png", false, Encoder::png}, FormatInfo{"jpg", false, kLibrary},
    FormatInfo{"jpeg", false, kLibrary},    FormatInfo{"tif", false, kLibrary},
    FormatInfo{"tiff", false, kLibrary},    FormatInfo{"ppm", false, Encoder::ppm},
    FormatInfo{"pfm", true, Encoder::pfm},  FormatInfo{"bmp", false, kLibrary},
    FormatInfo{"tga", false, kLibrary},     FormatInfo{"exr", true, kLibrary},
    FormatInfo{"hdr", true, kLibrary},
};

}  // namespace

const FormatInfo* find_format(const std::string& path) {
    std::string ext = lowercase_extension(path);
    if (!ext.empty()) ext.erase(0, 1);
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

void check_output_format(const std::string& path) {
    if (!find_format(path))
        throw InputError("cannot write '" + path + "': unknown image format (use one of: " +
                         supported_output_formats() + ")");
}

void check_output_path(const std::string& path) {
    namespace fs = std::filesystem;
    if (path.empty()) throw InputError("cannot write '': an empty name is not a file name");
    check_output_format(path);
    // The file is created only once the image is done (beside it, then renamed): a folder
    // that is not there, or takes no new files, would otherwise be found after the whole render.
    fs::path target;
    try {
        target = resolve_output(path);
    } catch (const RuntimeFailure& e) {
        throw InputError("cannot write '" + path + "': " + e.what());
    }
    const fs::path folder = target.parent_path();
    std::error_code ec;
    if (!folder.empty() && !fs::is_directory(folder, ec))
        throw InputError("cannot write '" + path + "': there is no folder '" + folder.string() +
                         "'");
    if (fs::is_directory(target, ec))
        throw InputError("cannot write '" + path + "': it is a folder");
    if (std::string why = cannot_create_beside(target); !why.empty())
        throw InputError("cannot write '" + path + "': the folder '" +
                         (folder.empty() ? std::string(".") : folder.string()) +
                         "' takes no new file (" + why + ")");
}

unsigned char encode_srgb8_exact(float linear) {
    return static_cast<unsigned char>(std::lround(255.0f * srgb_from_linear(linear)));
}

namespace {

/// The encoding without a pow per channel. lower[k] is the least float that encodes to k or
/// more (k = 1..255), found by bisection over the bit patterns of [0, 1], which are ordered as
/// the floats are; the curve rises, so a value encodes to the number of thresholds at or below
/// it: exactly encode_srgb8_exact (the test compares the two). start[] (64 KiB) gives that
/// number at the first float of each run of 2^14 bit patterns, which leaves a step to take at
/// most: 2.5 ns a value where a pow took 11 and a binary search over the thresholds, its
/// branches mispredicted, 13.
struct Srgb8Table {
    static constexpr std::uint32_t kBucketShift = 14;
    static constexpr std::size_t kBuckets = std::bit_cast<std::uint32_t>(1.0f) >> kBucketShift;
    std::array<float, 256> lower{};
    std::array<std::uint8_t, kBuckets> start{};

    Srgb8Table() {
        lower[0] = -std::numeric_limits<float>::infinity();
        for (int k = 1; k < 256; ++k) {
            std::uint32_t lo = 0, hi = std::bit_cast<std::uint32_t>(1.0f);  // encodes to 255
            while (lo < hi) {
                std::uint32_t mid = lo + (hi - lo) / 2;
                if (encode_srgb8_exact(std::bit_cast<float>(mid)) >= k)
                    hi = mid;
                else
                    lo = mid + 1;
            }
            lower[static_cast<size_t>(k)] = std::bit_cast<float>(lo);
        }
        unsigned k = 0;
        for (std::size_t b = 0; b < kBuckets; ++b) {
            const float first = std::bit_cast<float>(static_cast<std::uint32_t>(b << kBucketShift));
            while (k < 255 && first >= lower[k + 1]) ++k;
            start[b] = static_cast<std::uint8_t>(k);
        }
    }

    unsigned char encode(float v) const {
        if (!(v > 0.0f)) return 0;  // zero, negative or NaN (lround's NaN casts to 0 as well)
        if (v >= 1.0f) return 255;
        unsigned k = start[std::bit_cast<std::uint32_t>(v) >> kBucketShift];
        while (k < 255 && v >= lower[k + 1]) ++k;
        return static_cast<unsigned char>(k);
    }
};

const Srgb8Table& srgb8_table() {
    static const Srgb8Table table;
    return table;
}

}  // namespace

unsigned char encode_srgb8(float linear) {
    return srgb8_table().encode(linear);
}

void encode_srgb8(std::span<const float> linear, unsigned char* out) {
    const Srgb8Table& table = srgb8_table();
    for (std::size_t i = 0; i < linear.size(); ++i) out[i] = table.encode(linear[i]);
}

}  // namespace strahl

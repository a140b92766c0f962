// PPM and PFM: a header line and the raw samples.
#include "io/pnm_encoder.h"

#include <fmt/core.h>

#include <bit>
#include <cstdint>
#include <cstring>

#include "io/image_formats.h"

namespace strahl {

std::string encode_ppm(const Image& image) {
    std::string out = fmt::format("P6\n{} {}\n255\n", image.width, image.height);
    const std::size_t header = out.size();
    out.resize(header + image.rgb.size());
    encode_srgb8(image.rgb, reinterpret_cast<unsigned char*>(out.data() + header));
    return out;
}

std::string encode_pfm(const Image& image) {
    std::string out = fmt::format("PF\n{} {}\n-1.0\n", image.width, image.height);
    const auto row_values = static_cast<std::size_t>(image.width) * 3;
    const std::size_t header = out.size();
    out.resize(header + image.rgb.size() * sizeof(float));
    char* to = out.data() + header;
    for (int y = image.height - 1; y >= 0; --y) {
        const float* row = image.rgb.data() + static_cast<std::size_t>(y) * row_values;
        for (std::size_t i = 0; i < row_values; ++i, to += sizeof(float)) {
            std::uint32_t bits = std::bit_cast<std::uint32_t>(row[i]);
            if constexpr (std::endian::native == std::endian::big)
                bits = (bits >> 24) | ((bits >> 8) & 0xff00u) | ((bits << 8) & 0xff0000u) |
                       (bits << 24);
            std::memcpy(to, &bits, sizeof bits);
        }
    }
    return out;
}

}  // namespace strahl

// Colour map, scale bar and the few glyphs its labels need.
#include "volume/map_image.h"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "core/srgb.h"

namespace strahl {

namespace {

/// Viridis (van der Walt and Smith, matplotlib's default map: perceptually uniform, readable
/// in grey and by colour-blind eyes), at nine evenly spaced stops, sRGB.
constexpr std::array<std::array<int, 3>, 9> kViridis = {{{0x44, 0x01, 0x54},
                                                         {0x47, 0x2c, 0x7a},
                                                         {0x3b, 0x51, 0x8b},
                                                         {0x2c, 0x71, 0x8e},
                                                         {0x21, 0x90, 0x8d},
                                                         {0x27, 0xad, 0x81},
                                                         {0x5c, 0xc8, 0x63},
                                                         {0xaa, 0xdc, 0x32},
                                                         {0xfd, 0xe7, 0x25}}};

Color linear(float r, float g, float b) {
    return {linear_from_srgb(r), linear_from_srgb(g), linear_from_srgb(b)};
}

/// The colour of f in [0, 1], interpolated in sRGB between the stops.
Color viridis(double f) {
    f = std::clamp(f, 0.0, 1.0) * (kViridis.size() - 1);
    size_t i = std::min(static_cast<size_t>(f), kViridis.size() - 2);
    double w = f - static_cast<double>(i);
    float c[3];
    for (int k = 0; k < 3; ++k)
        c[k] = static_cast<float>(((1.0 - w) * kViridis[i][static_cast<size_t>(k)] +
                                   w * kViridis[i + 1][static_cast<size_t>(k)]) /
                                  255.0);
    return linear(c[0], c[1], c[2]);
}

/// 5×7 glyphs, one row per byte (bit 4 = leftmost column), for the labels' characters.
struct Glyph {
    char c;
    std::array<unsigned char, 7> rows;
};
constexpr Glyph kGlyphs[] = {
    {'0', {0x0e, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0e}},
    {'1', {0x04, 0x0c, 0x04, 0x04, 0x04, 0x04, 0x0e}},
    {'2', {0x0e, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1f}},
    {'3', {0x1f, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0e}},
    {'4', {0x02, 0x06, 0x0a, 0x12, 0x1f, 0x02, 0x02}},
    {'5', {0x1f, 0x10, 0x1e, 0x01, 0x01, 0x11, 0x0e}},
    {'6', {0x06, 0x08, 0x10, 0x1e, 0x11, 0x11, 0x0e}},
    {'7', {0x1f, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0e, 0x11, 0x11, 0x0e, 0x11, 0x11, 0x0e}},
    {'9', {0x0e, 0x11, 0x11, 0x0f, 0x01, 0x02, 0x0c}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0c, 0x0c}},
    {'-', {0x00, 0x00, 0x00, 0x1f, 0x00, 0x00, 0x00}},
    {'+', {0x00, 0x04, 0x04, 0x1f, 0x04, 0x04, 0x00}},
    {'e', {0x00, 0x00, 0x0e, 0x11, 0x1f, 0x10, 0x0e}},
};

void fill(Image& img, int x0, int y0, int x1, int y1, const Color& c) {
    for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y)
        for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x) img.set(x, y, c);
}

/// Draws `text` with its top-left corner at (x, y), each glyph pixel `scale` pixels wide.
void draw_text(Image& img, int x, int y, const std::string& text, int scale, const Color& c) {
    for (char ch : text) {
        for (const Glyph& g : kGlyphs) {
            if (g.c != ch) continue;
            for (int row = 0; row < 7; ++row)
                for (int col = 0; col < 5; ++col)
                    if (g.rows[static_cast<size_t>(row)] & (0x10 >> col))
                        fill(img, x + col * scale, y + row * scale, x + (col + 1) * scale,
                             y + (row + 1) * scale, c);
        }
        x += 6 * scale;
    }
}

}  // namespace

Image map_image(const ThicknessMap& map) {
    const int scale = std::max(1, map.height / 256);  // glyph size follows the map's
    const int bar_w = 16 * scale, gap = 10 * scale, label_w = 54 * scale;
    const int pad = 8 * scale;
    Image img(map.width + gap + bar_w + gap + label_w, map.height);
    const Color background{0.02};
    fill(img, 0, 0, img.width, img.height, background);
    const Color miss{0.0};
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x) {
            double v = map.values[static_cast<size_t>(y) * static_cast<size_t>(map.width) +
                                  static_cast<size_t>(x)];
            img.set(x, y, v > 0.0 && map.max > 0.0 ? viridis(v / map.max) : miss);
        }
    // The bar: 0 at the bottom, the largest length at the top.
    const int bx = map.width + gap, top = pad, bottom = map.height - pad;
    for (int y = top; y < bottom; ++y) {
        double f = 1.0 - (y - top + 0.5) / std::max(1, bottom - top);
        fill(img, bx, y, bx + bar_w, y + 1, viridis(f));
    }
    const Color ink{0.9};
    for (int k = 0; k <= 4; ++k) {
        double f = k / 4.0;
        int y = bottom - static_cast<int>(std::lround(f * (bottom - top)));
        // A tick across the bar's edge, apart from its label (so it cannot read as a minus).
        fill(img, bx + bar_w - 3 * scale, y - scale / 2, bx + bar_w + 3 * scale,
             y - scale / 2 + scale, ink);
        std::string label = fmt::format("{:.3g}", f * map.max);
        draw_text(img, bx + bar_w + 7 * scale, std::clamp(y - 3 * scale, 0, img.height - 7 * scale),
                  label, scale, ink);
    }
    return img;
}

}  // namespace strahl

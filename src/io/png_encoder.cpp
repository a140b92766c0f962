// The PNG encoder over libpng: its error handling (setjmp) kept in one plain function.
#include "io/png_encoder.h"

#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <new>
#include <vector>

#include "core/diag.h"
#include "io/image_formats.h"

namespace strahl {

namespace {

/// zlib level 3 and the "sub" filter (each byte less the one a pixel to its left) on every
/// row: faster to encode than libpng's defaults (level 6, a filter chosen row by row), for a
/// file about 3 % larger (SPD balls at 800x800: 519 against 502 KB).
constexpr int kZlibLevel = 3;
constexpr int kRowFilter = PNG_FILTER_SUB;

struct Encoding {
    std::string* out = nullptr;
    char error[200] = {};
};

/// libpng's messages end the encoding: an error (out of memory, or a bad value, which the
/// fixed settings here never give) and a warning alike, so no warning goes unseen.
[[noreturn]] void on_message(png_structp png, png_const_charp message) {
    auto* e = static_cast<Encoding*>(png_get_error_ptr(png));
    std::snprintf(e->error, sizeof e->error, "%s", message ? message : "unknown error");
    png_longjmp(png, 1);
}

void append(png_structp png, png_bytep data, png_size_t size) {
    auto* e = static_cast<Encoding*>(png_get_io_ptr(png));
    try {
        e->out->append(reinterpret_cast<const char*>(data), size);
    } catch (const std::bad_alloc&) {
        png_error(png, "out of memory");  // no C++ exception runs through libpng's frames
    }
}

void flush(png_structp) {}

/// Everything between setjmp and its longjmp: only plain pointers live here, so the jump skips
/// no destructor. False on failure (the reason in e.error).
bool encode(png_structp png, png_infop info, const Image& image, png_bytepp rows, Encoding& e) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_write_fn(png, &e, append, flush);
    png_set_compression_level(png, kZlibLevel);
    png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
                 static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_ABSOLUTE);
    png_set_oFFs(png, info, image.x_origin, image.y_origin, PNG_OFFSET_PIXEL);
    char colour_space_key[] = "oiio:ColorSpace", colour_space[] = "sRGB";
    char software_key[] = "Software", software[] = "strahl";
    png_text text[2] = {};
    text[0] = {PNG_TEXT_COMPRESSION_NONE, colour_space_key, colour_space, 4, 0, nullptr, nullptr};
    text[1] = {PNG_TEXT_COMPRESSION_NONE, software_key, software, 6, 0, nullptr, nullptr};
    png_set_text(png, info, text, 2);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, kRowFilter);
    png_write_info(png, info);
    png_write_image(png, rows);
    png_write_end(png, nullptr);
    return true;
}

}  // namespace

std::string encode_png(const Image& image) {
    std::vector<unsigned char> pixels(image.rgb.size());
    encode_srgb8(image.rgb, pixels.data());
    const auto row_bytes = static_cast<std::size_t>(image.width) * 3;
    std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
    for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = pixels.data() + y * row_bytes;

    std::string out;
    Encoding e;
    e.out = &out;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &e, on_message, on_message);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) std::snprintf(e.error, sizeof e.error, "out of memory");
    const bool ok = info && encode(png, info, image, rows.data(), e);
    png_destroy_write_struct(&png, info ? &info : nullptr);
    if (!ok) throw RuntimeFailure(std::string("PNG encoder: ") + e.error);
    return out;
}

}  // namespace strahl

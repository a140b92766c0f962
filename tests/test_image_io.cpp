// Image files: every output format round-trips, 8-bit formats carry the sRGB curve, float
// formats stay linear, region images keep their place, and writing never leaves half a file.
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <bit>
#include <catch2/catch.hpp>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "core/diag.h"
#include "io/image_formats.h"
#include "io/image_io.h"
#include "io/own_formats.h"
#include "io/png_encoder.h"
#include "io/pnm_encoder.h"

namespace fs = std::filesystem;
using namespace strahl;

namespace {

constexpr float kLinearTolerance = 1e-3f;  // EXR stores half floats (11-bit mantissa)
constexpr float kRgbeTolerance = 0.01f;    // RGBE: 8-bit mantissa shared by the three channels
// Lossy: mean error in levels of 255; a 17x9 image whose colour changes every pixel is the
// worst case for JPEG's colour subsampling.
constexpr double kJpegMeanLevels = 10.0;

struct TempDir {
    fs::path path;
    TempDir() {
        path = fs::temp_directory_path() / ("strahl-io-test-" + std::to_string(::getpid()));
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
};

Image gradient(int w, int h) {
    Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            img.set(x, y, Color{x / double(w - 1), y / double(h - 1), 0.25});
    return img;
}

/// A frame of pixels that compress badly (a hash per channel), so a PNG of it needs several
/// IDAT chunks, with values beyond [0, 1] at the corners (clamped in 8-bit formats).
Image noise(int w, int h) {
    Image img(w, h);
    std::uint32_t state = 12345;
    for (float& v : img.rgb) {
        state = state * 1664525u + 1013904223u;
        v = static_cast<float>(state >> 8) / static_cast<float>(1u << 24);
    }
    img.set(0, 0, Color{4.0, -0.5, 1e-6});
    img.set(w - 1, h - 1, Color{1.5, 0.0, 0.999});
    return img;
}

/// The same image written by OpenImageIO's own writer, with the settings strahl's PNG encoder
/// mirrors (zlib level 3, the "sub" filter, OpenImageIO's PNG filter code 16).
std::string written_by_openimageio(const fs::path& file, const Image& img) {
    std::vector<unsigned char> bytes(img.rgb.size());
    encode_srgb8(img.rgb, bytes.data());
    OIIO::ImageSpec spec(img.width, img.height, 3, OIIO::TypeDesc::UINT8);
    spec.x = img.x_origin;
    spec.y = img.y_origin;
    spec.attribute("oiio:ColorSpace", "sRGB");
    spec.attribute("Software", "strahl");
    spec.attribute("png:compressionLevel", 3);
    spec.attribute("png:filter", 16);
    auto out = OIIO::ImageOutput::create(file.string());
    REQUIRE(out);
    REQUIRE(out->open(file.string(), spec));
    REQUIRE(out->write_image(OIIO::TypeDesc::UINT8, bytes.data()));
    REQUIRE(out->close());
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

struct PngChunk {
    std::string type, data;
};

std::uint32_t big_endian_u32(const std::string& bytes, size_t at) {
    std::uint32_t v = 0;
    for (size_t i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(bytes[at + i]);
    return v;
}

std::vector<PngChunk> png_chunks(const std::string& file) {
    REQUIRE(file.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
    std::vector<PngChunk> chunks;
    for (size_t at = 8; at + 12 <= file.size();) {
        const std::uint32_t size = big_endian_u32(file, at);
        chunks.push_back({file.substr(at + 4, 4), file.substr(at + 8, size)});
        at += 12 + size;
    }
    return chunks;
}

size_t files_in(const fs::path& dir) {
    return static_cast<size_t>(
        std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

}  // namespace

TEST_CASE("the sRGB encoding of 8-bit output", "[io]") {
    CHECK(encode_srgb8(0.0f) == 0);
    CHECK(encode_srgb8(1.0f) == 255);
    CHECK(encode_srgb8(0.5f) == 188);  // sRGB(0.5) = 0.7354
    CHECK(encode_srgb8(0.0031308f) == 10);
    CHECK(encode_srgb8(-1.0f) == 0);   // clamped
    CHECK(encode_srgb8(7.0f) == 255);  // clamped
}

TEST_CASE("the table encoding of 8-bit output is the formula's, value for value", "[io]") {
    // Every 4099th float of [0, 1], and wherever the encoding steps up, every float between
    // the two samples: each threshold is checked at the exact float where it lies.
    const auto one = std::bit_cast<std::uint32_t>(1.0f);
    constexpr std::uint32_t kStride = 4099;
    int mismatches = 0, steps = 0;
    auto check = [&](std::uint32_t bits) {
        float v = std::bit_cast<float>(bits);
        if (encode_srgb8(v) != encode_srgb8_exact(v) && ++mismatches <= 5)
            FAIL_CHECK("at " << v << ": table " << int(encode_srgb8(v)) << ", formula "
                             << int(encode_srgb8_exact(v)));
    };
    std::uint32_t prev = 0;
    check(0);
    for (std::uint32_t bits = kStride; prev < one; bits = std::min(bits + kStride, one)) {
        check(bits);
        if (encode_srgb8_exact(std::bit_cast<float>(bits)) !=
            encode_srgb8_exact(std::bit_cast<float>(prev))) {
            ++steps;
            for (std::uint32_t b = prev + 1; b < bits; ++b) check(b);
        }
        prev = bits;
    }
    CHECK(steps == 255);
    CHECK(mismatches == 0);
    for (float v :
         {-0.0f, -1e-30f, 1e-45f, 1.0000001f, 1e30f, std::numeric_limits<float>::infinity(),
          -std::numeric_limits<float>::infinity()})
        CHECK(int(encode_srgb8(v)) == int(encode_srgb8_exact(v)));
    CHECK(encode_srgb8(std::numeric_limits<float>::quiet_NaN()) == 0);
    // The whole-buffer form gives the same bytes.
    std::vector<float> values;
    for (std::uint32_t bits = 0; bits <= one; bits += 9973)
        values.push_back(std::bit_cast<float>(bits));
    values.push_back(-2.0f);
    values.push_back(3.0f);
    std::vector<unsigned char> bytes(values.size());
    encode_srgb8(values, bytes.data());
    int differ = 0;
    for (size_t i = 0; i < values.size(); ++i) differ += bytes[i] != encode_srgb8_exact(values[i]);
    CHECK(differ == 0);
}

TEST_CASE("every output format round-trips", "[io]") {
    TempDir dir;
    Image img = gradient(17, 9);
    for (std::string ext : {"png", "tif", "ppm", "pfm", "bmp", "tga", "exr", "hdr", "jpg"}) {
        INFO(ext);
        fs::path file = dir.path / ("image." + ext);
        write_image(file.string(), img);
        Image back = read_image(file.string());
        REQUIRE(back.width == img.width);
        REQUIRE(back.height == img.height);
        // 8-bit formats come back as the written byte, decoded: compare in byte space. JPEG is
        // lossy (and subsamples colour), so it is held to a mean. EXR is half float, HDR (RGBE)
        // has 8 bits of mantissa.
        double jpeg_error = 0.0;
        for (size_t i = 0; i < img.rgb.size(); ++i) {
            float got = encode_srgb8(back.rgb[i]);
            float want = encode_srgb8(img.rgb[i]);
            if (ext == "jpg")
                jpeg_error += std::abs(got - want) / static_cast<double>(img.rgb.size());
            else if (ext == "exr")
                CHECK(std::abs(back.rgb[i] - img.rgb[i]) <= kLinearTolerance);
            else if (ext == "hdr")
                CHECK(std::abs(back.rgb[i] - img.rgb[i]) <= kRgbeTolerance);
            else if (ext == "pfm")
                CHECK(back.rgb[i] == img.rgb[i]);
            else
                CHECK(got == want);
        }
        CHECK(jpeg_error <= kJpegMeanLevels);
    }
}

TEST_CASE("EXR keeps values above one, 8-bit formats clamp them", "[io]") {
    TempDir dir;
    Image img(2, 1);
    img.set(0, 0, Color{4.0, 0.5, 0.0});
    img.set(1, 0, Color{0.1, 0.2, 0.3});
    write_image((dir.path / "hdr.exr").string(), img);
    write_image((dir.path / "ldr.png").string(), img);
    CHECK(read_image((dir.path / "hdr.exr").string()).get(0, 0).r == Approx(4.0).epsilon(1e-3));
    CHECK(read_image((dir.path / "ldr.png").string()).get(0, 0).r == Approx(1.0));
}

/// An 8x4 region at (16, 8) of a 64x48 frame.
static Image frame_region() {
    Image img = gradient(8, 4);
    img.x_origin = 16;
    img.y_origin = 8;
    img.full_width = 64;
    img.full_height = 48;
    return img;
}

TEST_CASE("a region image records its place in the full frame", "[io]") {
    TempDir dir;
    Image img = frame_region();
    for (std::string ext : {"exr", "tif"}) {
        INFO(ext);
        write_image((dir.path / ("region." + ext)).string(), img);
        Image read = read_image((dir.path / ("region." + ext)).string());
        CHECK(read.x_origin == 16);
        CHECK(read.y_origin == 8);
        CHECK(read.full_width == 64);
        CHECK(read.full_height == 48);
    }
}

TEST_CASE("strahl's PNG and PPM are OpenImageIO's, byte for byte", "[io]") {
    // A whole frame, a region of one (its oFFs), and a frame of several IDAT chunks.
    TempDir dir;
    for (const Image& img : {gradient(17, 9), frame_region(), noise(160, 120)}) {
        INFO(img.width << "x" << img.height << " at " << img.x_origin << " " << img.y_origin);
        CHECK(encode_png(img) == written_by_openimageio(dir.path / "oiio.png", img));
        CHECK(encode_ppm(img) == written_by_openimageio(dir.path / "oiio.ppm", img));
    }
}

TEST_CASE("strahl's PNG: sRGB chunks, its place in the frame, its pixels", "[io]") {
    Image img = noise(160, 120);
    img.x_origin = 30;
    img.y_origin = 7;
    img.full_width = 400;
    img.full_height = 300;
    const std::string file = encode_png(img);
    std::vector<std::string> types;
    for (const PngChunk& c : png_chunks(file))
        if (types.empty() || types.back() != c.type || c.type != "IDAT") types.push_back(c.type);
    CHECK(types == std::vector<std::string>{"IHDR", "gAMA", "sRGB", "cHRM", "oFFs", "tEXt", "tEXt",
                                            "IDAT", "IEND"});
    size_t idat = 0;
    for (const PngChunk& c : png_chunks(file)) {
        INFO(c.type);
        if (c.type == "IHDR") {
            CHECK(big_endian_u32(c.data, 0) == 160);
            CHECK(big_endian_u32(c.data, 4) == 120);
            CHECK(c.data.substr(8) == std::string("\x08\x02\0\0\0", 5));  // 8-bit RGB
        }
        if (c.type == "gAMA") CHECK(big_endian_u32(c.data, 0) == 45455);  // 1/2.2, sRGB's
        if (c.type == "sRGB") CHECK(c.data == "\x03");                    // absolute colorimetric
        if (c.type == "cHRM") {
            // sRGB's white point and primaries, in units of 1e-5.
            const std::uint32_t want[8] = {31270, 32900, 64000, 33000, 30000, 60000, 15000, 6000};
            for (size_t i = 0; i < 8; ++i) CHECK(big_endian_u32(c.data, 4 * i) == want[i]);
        }
        if (c.type == "oFFs") {
            CHECK(big_endian_u32(c.data, 0) == 30);
            CHECK(big_endian_u32(c.data, 4) == 7);
            CHECK(c.data.substr(8) == std::string("\0", 1));  // in pixels
        }
        if (c.type == "IDAT") ++idat;
        if (c.type == "IDAT" && idat == 1) CHECK(c.data.size() == 8192);  // libpng's buffer
    }
    CHECK(idat > 1);
    const std::string text = file.substr(0, file.find("IDAT"));
    CHECK_THAT(text, Catch::Contains(std::string("tEXtoiio:ColorSpace\0sRGB", 24)));
    CHECK_THAT(text, Catch::Contains(std::string("tEXtSoftware\0strahl", 19)));

    // Decoded by OpenImageIO: the very bytes encode_srgb8 gives, at the region's place.
    TempDir dir;
    const fs::path path = dir.path / "own.png";
    write_own_format(path.string(), *find_format(path.string()), img);
    Image back = read_image(path.string());
    REQUIRE(back.width == 160);
    REQUIRE(back.height == 120);
    CHECK(back.x_origin == 30);
    CHECK(back.y_origin == 7);
    int differ = 0;
    for (size_t i = 0; i < img.rgb.size(); ++i)
        differ += encode_srgb8(back.rgb[i]) != encode_srgb8(img.rgb[i]);
    CHECK(differ == 0);

    // libpng's complaints reach the message: an image without pixels has no PNG.
    CHECK_THROWS_WITH(encode_png(Image(0, 3)),
                      Catch::StartsWith("PNG encoder: Image width is zero"));
}

TEST_CASE("PPM and PFM: their headers, row order and values", "[io]") {
    Image img = noise(5, 3);
    img.set(1, 2, Color{-2.5, 1e30, 0.1});  // bottom row: PFM keeps any float
    const std::string ppm = encode_ppm(img);
    REQUIRE(ppm.size() == 11 + 5 * 3 * 3);
    CHECK(ppm.substr(0, 11) == "P6\n5 3\n255\n");
    CHECK(static_cast<unsigned char>(ppm[11]) == 255);  // (0, 0) first: 4.0 clamped
    CHECK(static_cast<unsigned char>(ppm[12]) == 0);

    const std::string pfm = encode_pfm(img);
    const std::string header = "PF\n5 3\n-1.0\n";
    REQUIRE(pfm.size() == header.size() + 5 * 3 * 3 * 4);
    CHECK(pfm.substr(0, header.size()) == header);
    // The bottom row first, little-endian.
    auto value = [&](size_t k) {
        std::uint32_t bits = 0;
        for (size_t i = 0; i < 4; ++i)
            bits |= std::uint32_t{static_cast<unsigned char>(pfm[header.size() + 4 * k + i])}
                    << (8 * i);
        return std::bit_cast<float>(bits);
    };
    CHECK(value(3) == -2.5f);
    CHECK(value(4) == 1e30f);
    CHECK(value(5) == 0.1f);
    const size_t top_left = 2 * 5 * 3;
    CHECK(value(top_left) == 4.0f);
    CHECK(value(top_left + 1) == -0.5f);
    CHECK(value(top_left + 2) == 1e-6f);

    // OpenImageIO reads both back: PFM's floats exactly, in the render's row order.
    TempDir dir;
    for (std::string ext : {"ppm", "pfm"}) {
        INFO(ext);
        const fs::path path = dir.path / ("x." + ext);
        write_image(path.string(), img);
        Image back = read_image(path.string());
        REQUIRE(back.rgb.size() == img.rgb.size());
        int differ = 0;
        for (size_t i = 0; i < img.rgb.size(); ++i)
            differ += ext == "pfm" ? back.rgb[i] != img.rgb[i]
                                   : encode_srgb8(back.rgb[i]) != encode_srgb8(img.rgb[i]);
        CHECK(differ == 0);
    }
}

TEST_CASE("an unknown extension is bad input, found before any work", "[io]") {
    CHECK_THROWS_AS(check_output_path("out.xyz"), InputError);
    CHECK_THROWS_AS(check_output_path("out"), InputError);
    CHECK_NOTHROW(check_output_path((fs::temp_directory_path() / "out.PNG").string()));
    CHECK_NOTHROW(check_output_path("out.exr"));
    // The folder must be there too, as a folder.
    CHECK_THROWS_AS(check_output_path("no/such/folder/out.png"), InputError);
    CHECK_THROWS_AS(check_output_path(std::string(STRAHL_SOURCE_DIR) + "/README.md/out.png"),
                    InputError);
    CHECK_NOTHROW(check_output_format("no/such/folder/out.png"));
    // No name, a folder in its place, a folder that takes no new file even from root.
    CHECK_THROWS_AS(check_output_path(""), InputError);
    TempDir dir;
    fs::create_directories(dir.path / "folder.png");
    CHECK_THROWS_AS(check_output_path((dir.path / "folder.png").string()), InputError);
    CHECK_THROWS_AS(check_output_path("/proc/self/out.png"), InputError);
    CHECK_NOTHROW(check_output_path((dir.path / "x.png").string()));
    CHECK(files_in(dir.path) == 1);  // its trial file is gone again
}

TEST_CASE("a failed write leaves no file and keeps the old one", "[io]") {
    TempDir dir;
    Image img = gradient(4, 4);
    // Into a folder that does not exist: nothing may appear anywhere.
    CHECK_THROWS_AS(write_image((dir.path / "missing" / "x.png").string(), img), RuntimeFailure);
    CHECK(files_in(dir.path) == 0);
    // A successful write replaces the old file and leaves no temporary file behind.
    fs::path file = dir.path / "keep.png";
    { std::ofstream(file) << "old"; }
    write_image(file.string(), img);
    CHECK(files_in(dir.path) == 1);
    CHECK(read_image(file.string()).width == 4);
}

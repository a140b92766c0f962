// Image files: every output format round-trips, 8-bit formats carry the sRGB curve, float
// formats stay linear, region images keep their place, and writing never leaves half a file.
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
    for (std::string ext : {"png", "tif", "ppm", "bmp", "tga", "exr", "hdr", "jpg"}) {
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

TEST_CASE("a region image records its place in the full frame", "[io]") {
    TempDir dir;
    Image img = gradient(8, 4);
    img.x_origin = 16;
    img.y_origin = 8;
    img.full_width = 64;
    img.full_height = 48;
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

// End-to-end golden images: every scene in scenes/ rendered small and compared with the
// committed reference in tests/golden/ through OpenImageIO's compare.
// To regenerate the references after an intended change: tools/update-goldens.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "io/image_io.h"
#include "render/render.h"
#include "scene/load.h"

namespace fs = std::filesystem;
using namespace strahl;

namespace {

constexpr int kGoldenWidth = 160;
constexpr int kGoldenMaxSamples = 4;
// Thresholds in 8-bit sRGB units: renders are deterministic, so on the machine that made the
// references they match exactly; the slack allows another compiler's last-bit differences.
constexpr float kFailThreshold = 8.0f / 255.0f;
constexpr float kWarnThreshold = 1.0f / 255.0f;
constexpr double kMaxFailingFraction = 0.002;
constexpr double kMaxMeanError = 0.5 / 255.0;

const fs::path kScenes = fs::path(STRAHL_SOURCE_DIR) / "scenes";
const fs::path kGolden = fs::path(STRAHL_SOURCE_DIR) / "tests" / "golden";

/// The small version of a scene the references are made at: 160 pixels wide, same aspect,
/// at most 4 samples per pixel.
Scene golden_scene(const std::string& name) {
    Scene scene = load_scene((kScenes / (name + ".scene")).string());
    double aspect = static_cast<double>(scene.image.height) / scene.image.width;
    scene.image.width = kGoldenWidth;
    scene.image.height = std::max(1, static_cast<int>(std::lround(kGoldenWidth * aspect)));
    scene.image.samples = std::min(scene.image.samples, kGoldenMaxSamples);
    return scene;
}

OIIO::ImageBuf to_srgb8_buffer(const Image& image) {
    OIIO::ImageBuf buf(OIIO::ImageSpec(image.width, image.height, 3, OIIO::TypeDesc::UINT8));
    std::vector<unsigned char> bytes(image.rgb.size());
    encode_srgb8(image.rgb, bytes.data());
    buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT8, bytes.data());
    return buf;
}

void check_golden(const std::string& name) {
    Scene scene = golden_scene(name);
    RenderOptions options;
    options.threads = 2;
    Image image = render(scene, options).image;
    fs::path reference = kGolden / (name + ".png");
    if (std::getenv("STRAHL_UPDATE_GOLDENS")) {
        write_image(reference.string(), image);
        WARN("updated " << reference.string());
        return;
    }
    REQUIRE(fs::exists(reference));
    OIIO::ImageBuf expected(reference.string());
    REQUIRE(expected.read(0, 0, true, OIIO::TypeDesc::UINT8));
    REQUIRE(expected.spec().width == image.width);
    REQUIRE(expected.spec().height == image.height);
    OIIO::ImageBuf actual = to_srgb8_buffer(image);
    auto result = OIIO::ImageBufAlgo::compare(actual, expected, kFailThreshold, kWarnThreshold);
    double pixels = static_cast<double>(image.width) * image.height;
    INFO(name << ": mean error " << result.meanerror * 255 << "/255, max " << result.maxerror * 255
              << "/255 at (" << result.maxx << ", " << result.maxy << "), " << result.nfail
              << " pixels over " << kFailThreshold * 255 << "/255");
    CHECK(static_cast<double>(result.nfail) <= kMaxFailingFraction * pixels);
    CHECK(result.meanerror <= kMaxMeanError);
}

// The scenes with a golden test; a scene file missing from this list fails the test below.
const std::set<std::string> kGoldenScenes{"csg",          "cylinders",  "exercise16",
                                          "orthographic", "refraction", "shadows",
                                          "showcase",     "showpiece",  "whitted"};

}  // namespace

TEST_CASE("every scene in scenes/ has a golden image test", "[golden]") {
    for (const auto& entry : fs::directory_iterator(kScenes)) {
        if (entry.path().extension() != ".scene") continue;
        INFO(entry.path().filename().string());
        CHECK(kGoldenScenes.count(entry.path().stem().string()) == 1);
    }
}

TEST_CASE("golden image: whitted", "[golden]") {
    check_golden("whitted");
}
TEST_CASE("golden image: cylinders", "[golden]") {
    check_golden("cylinders");
}
TEST_CASE("golden image: orthographic", "[golden]") {
    check_golden("orthographic");
}
TEST_CASE("golden image: exercise16", "[golden]") {
    check_golden("exercise16");
}
TEST_CASE("golden image: showcase", "[golden]") {
    check_golden("showcase");
}
TEST_CASE("golden image: shadows", "[golden]") {
    check_golden("shadows");
}
TEST_CASE("golden image: refraction", "[golden]") {
    check_golden("refraction");
}
TEST_CASE("golden image: csg", "[golden]") {
    check_golden("csg");
}
TEST_CASE("golden image: showpiece", "[golden]") {
    check_golden("showpiece");
}

TEST_CASE("a broken render is caught by the golden comparison", "[golden]") {
    // The comparison itself must be able to fail: darken the whitted render and compare.
    Scene scene = golden_scene("whitted");
    RenderOptions options;
    options.threads = 2;
    Image image = render(scene, options).image;
    for (float& v : image.rgb) v *= 0.9f;
    OIIO::ImageBuf expected((kGolden / "whitted.png").string());
    REQUIRE(expected.read(0, 0, true, OIIO::TypeDesc::UINT8));
    auto result = OIIO::ImageBufAlgo::compare(to_srgb8_buffer(image), expected, kFailThreshold,
                                              kWarnThreshold);
    CHECK(result.meanerror > kMaxMeanError);
}

// SPD's glass is clear: on mount, strahl and POV-Ray 3.7 (tests/data/povray/mount.png, made by
// tools/make-povray-reference) agree on which pixels show the sky, seen directly or through the
// four glass spheres. Were every NFF material to take the full ambient term, the glass would add
// half the sky's light at each surface and clip to white, and the masks would part.
#include <OpenImageIO/imagebuf.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "render/render.h"
#include "scene/load.h"

using namespace strahl;

namespace {

constexpr int kSize = 256;
// The project's requirement: at least 97 % of the pixels agree.
constexpr double kMinAgreement = 0.97;
// A pixel shows the sky when each channel (linear, clipped to [0, 1] as an image file holds it)
// is within this of the background colour. It is the light clear glass adds of its own on a way
// through it to the sky, in strahl's model of mount's glass: ambient (Ka 0.1 times SPD's
// ambient 1/2) and diffuse (Kd 0.1 times the light's 1/2) at each of its two surfaces,
// 2 (0.05 + 0.05). POV-Ray's render (ambient 0) adds less.
constexpr double kSkyTolerance = 0.2;

bool shows_sky(const float rgb[3], const Color& sky) {
    for (int c = 0; c < 3; ++c)
        if (std::abs(std::clamp(static_cast<double>(rgb[c]), 0.0, 1.0) - sky[c]) > kSkyTolerance)
            return false;
    return true;
}

}  // namespace

TEST_CASE("spd glass: mount's sky, seen directly and through its glass, is POV-Ray's", "[spd]") {
    Scene scene = load_scene(std::string(STRAHL_SOURCE_DIR) + "/scenes/spd/mount.nff");
    scene.image.width = kSize;
    scene.image.height = kSize;
    scene.image.samples = 1;  // the pixel centre, as POV-Ray's -A render
    const Image image = render(scene, RenderOptions{}).image;
    const Color sky = scene.image.background;

    // POV-Ray writes SPD's scene without gamma (no #version): its 8-bit values are linear.
    OIIO::ImageBuf pov(std::string(STRAHL_SOURCE_DIR) + "/tests/data/povray/mount.png");
    REQUIRE(pov.read(0, 0, true, OIIO::TypeDesc::FLOAT));
    REQUIRE(pov.spec().width == kSize);
    REQUIRE(pov.spec().height == kSize);

    int agree = 0, pov_sky = 0, strahl_sky = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            float px[3];
            pov.getpixel(x, y, px, 3);
            const bool sky_pov = shows_sky(px, sky);
            const Color c = image.get(x, y);
            const float ours[3] = {static_cast<float>(c.r), static_cast<float>(c.g),
                                   static_cast<float>(c.b)};
            const bool sky_strahl = shows_sky(ours, sky);
            agree += sky_pov == sky_strahl;
            pov_sky += sky_pov;
            strahl_sky += sky_strahl;
        }
    }
    const double agreement = static_cast<double>(agree) / (kSize * kSize);
    INFO("agreement " << agreement << ", sky pixels: POV-Ray " << pov_sky << ", strahl "
                      << strahl_sky);
    CHECK(agreement >= kMinAgreement);
    // Not a vacuous match: both images have plenty of each kind.
    CHECK(pov_sky > kSize * kSize / 4);
    CHECK(pov_sky < kSize * kSize * 3 / 4);
}

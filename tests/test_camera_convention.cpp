// strahl's camera follows the same convention as POV-Ray's render of the same SPD scene: with
// the backdrop removed, the pixels where camera rays miss everything agree with the background
// pixels of POV-Ray's image (tests/data/povray, made by tools/make-povray-reference).
#include <OpenImageIO/imagebuf.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <variant>

#include "intersect/queries.h"
#include "scene/camera_rig.h"
#include "scene/load.h"

namespace fs = std::filesystem;
using namespace strahl;

namespace {
constexpr int kSize = 256;
constexpr double kMinAgreement = 0.99;
// SPD's sky blue, 0.078 0.361 0.753, as POV-Ray writes it in 8 bits (no gamma: no #version).
constexpr int kSkyRgb[3] = {20, 92, 192};
constexpr int kSkyTolerance = 1;
}  // namespace

TEST_CASE("the camera matches POV-Ray's on balls-s3 without its backdrop", "[spd]") {
    Scene scene = load_scene(std::string(STRAHL_SOURCE_DIR) + "/scenes/spd/balls-s3.nff");
    // The backdrop is the scene's only polygon.
    std::erase_if(scene.primitives,
                  [](const Primitive& p) { return !std::holds_alternative<Sphere>(p.shape); });
    REQUIRE(scene.primitives.size() == 820);

    OIIO::ImageBuf pov(std::string(STRAHL_SOURCE_DIR) +
                       "/tests/data/povray/balls-s3-nobackdrop.png");
    REQUIRE(pov.read(0, 0, true, OIIO::TypeDesc::UINT8));
    REQUIRE(pov.spec().width == kSize);
    REQUIRE(pov.spec().height == kSize);

    Bvh bvh = build_bvh(scene.primitives);
    CameraRig rig = make_camera_rig(scene.camera, kSize, kSize);
    int agree = 0, pov_sky = 0, strahl_sky = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            float px[3];
            pov.getpixel(x, y, px, 3);
            bool sky_pov = true;
            for (int c = 0; c < 3; ++c)
                sky_pov &=
                    std::abs(static_cast<int>(px[c] * 255.0f + 0.5f) - kSkyRgb[c]) <= kSkyTolerance;
            Ray ray = camera_ray(rig, x + 0.5, y + 0.5);
            bool sky_strahl = !closest_hit(scene, &bvh, ray, Range::forward());
            agree += sky_pov == sky_strahl;
            pov_sky += sky_pov;
            strahl_sky += sky_strahl;
        }
    }
    double agreement = static_cast<double>(agree) / (kSize * kSize);
    INFO("agreement " << agreement << ", sky pixels: POV-Ray " << pov_sky << ", strahl "
                      << strahl_sky);
    CHECK(agreement >= kMinAgreement);
    // Not a vacuous match: both images have plenty of each kind.
    CHECK(pov_sky > kSize * kSize / 4);
    CHECK(pov_sky < kSize * kSize * 3 / 4);
}

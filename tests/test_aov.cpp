// The debug images: what the camera ray through a pixel's centre hit, as normal, depth, crossing
// count and object id.
#include <catch2/catch.hpp>

#include "core/srgb.h"
#include "render/aov.h"
#include "scene/load.h"

using namespace strahl;

namespace {

Scene two_spheres() {
    return load_scene_from_string(
        "image { width 21 height 11 }\n"
        "perspective { eye 0 0 -10  look_at 0 0 0  fov 30 }\n"
        "sphere { center 0 0 0  radius 1 }\n"
        "sphere { center 2.2 0 4  radius 1 }\n",
        "aov.scene");
}

float shown(const Image& img, int x, int y, int channel) {
    return srgb_from_linear(img.rgb[img.index(x, y) + static_cast<size_t>(channel)]);
}

}  // namespace

TEST_CASE("aov: normals, object ids, crossing counts and depths", "[aov]") {
    Scene s = two_spheres();
    RenderOptions o;
    o.threads = 2;
    // The centre pixel looks straight at the first sphere: its normal points back at the eye.
    RenderResult normals = render_aov(s, o, Aov::normal);
    CHECK(normals.counts.camera == 21 * 11);  // one ray a pixel, and nothing else
    CHECK(normals.counts.total() == 21 * 11);
    const Image& n = normals.image;
    CHECK(shown(n, 10, 5, 0) == Approx(0.5).margin(0.02));
    CHECK(shown(n, 10, 5, 1) == Approx(0.5).margin(0.02));
    CHECK(shown(n, 10, 5, 2) == Approx(0.0).margin(0.02));
    CHECK(shown(n, 0, 0, 0) == 0.0f);  // background

    Image id = render_aov(s, o, Aov::object).image;
    CHECK(id.get(10, 5) != id.get(0, 0));
    CHECK(id.get(10, 5) == id.get(10, 4));  // the same sphere, the same colour

    // Through the middle of a sphere the line crosses it twice; the most crossed pixels are
    // white.
    Image hits = render_aov(s, o, Aov::hits).image;
    CHECK(shown(hits, 10, 5, 0) == Approx(1.0).margin(1e-3));
    CHECK(shown(hits, 0, 0, 0) == 0.0f);

    // Depth: nearer is brighter. The second sphere, 4 units farther and to +x, is seen left of
    // the centre (right = forward × up = −x here).
    Image depth = render_aov(s, o, Aov::depth).image;
    CHECK(shown(depth, 10, 5, 0) > shown(depth, 7, 5, 0));
    CHECK(shown(depth, 7, 5, 0) > 0.0f);
}

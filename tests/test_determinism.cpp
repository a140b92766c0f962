// render() gives the same bytes and the same ray counts for any thread count, and a region
// render is exactly the matching pixels of the full render.
#include <catch2/catch.hpp>
#include <set>
#include <tuple>

#include "render/render.h"
#include "scene_building.h"

using namespace strahl;

namespace {

constexpr int kWidth = 64;  // 4 × 3 tiles of 16 pixels, so 7 threads all get work
constexpr int kHeight = 48;
constexpr int kSamples = 4;

using testing::add_material;
using testing::add_shape;

/// A checker floor, a mirror ball, a glass ball and a capped cylinder under two lights: every
/// kind of ray the renderer casts.
Scene test_scene() {
    Scene s;
    s.image.width = kWidth;
    s.image.height = kHeight;
    s.image.samples = kSamples;
    s.image.max_depth = 5;
    s.image.background = Color{0.2, 0.3, 0.5};
    s.ambient = Color{0.1};
    s.camera.eye = Vec3{0.0, 2.0, -6.0};
    s.camera.look_at = Vec3{0.0, 0.5, 0.0};
    s.camera.fov = 50.0;

    Material plain;
    plain.name = "default";
    s.materials.push_back(plain);

    Material floor;
    floor.checker = Checker{Color{0.9}, Color{0.1, 0.1, 0.4}, 1.0};
    add_shape(s, Plane{Vec3{0.0}, Vec3{0.0, 1.0, 0.0}}, add_material(s, floor));

    Material mirror;
    mirror.color = Color{0.9};
    mirror.diffuse = 0.1;
    mirror.reflect = 0.9;
    mirror.specular = 0.5;
    add_shape(s, Sphere{Vec3{-1.2, 1.0, 0.5}, 1.0}, add_material(s, mirror));

    Material glass;
    glass.diffuse = 0.0;
    glass.ambient = 0.0;
    glass.transparency = 1.0;
    glass.ior = 1.5;
    add_shape(s, Sphere{Vec3{1.1, 0.8, -0.8}, 0.8}, add_material(s, glass));

    add_shape(s, make_cylinder(Vec3{2.5, 0.0, 2.0}, Vec3{2.0, 2.0, 2.5}, 0.5, CylinderKind::capped),
              0);

    Light key;
    key.position = Vec3{-4.0, 6.0, -3.0};
    key.intensity = 0.8;
    s.lights.push_back(key);
    Light sun;
    sun.kind = LightKind::directional;
    sun.direction = glm::normalize(Vec3{1.0, -2.0, 1.0});
    sun.intensity = 0.4;
    s.lights.push_back(sun);
    return s;
}

RenderResult render_with(const Scene& s, int threads, Region region = {}) {
    RenderOptions options;
    options.threads = threads;
    options.region = region;
    return render(s, options);
}

auto as_tuple(const RayCounts& c) {
    return std::make_tuple(c.camera, c.shadow, c.reflection, c.refraction);
}

}  // namespace

TEST_CASE("determinism: any thread count gives the same image and counts", "[determinism]") {
    const Scene scene = test_scene();
    const RenderResult one = render_with(scene, 1);

    // Guard the test itself: the image must be a real picture that used every kind of ray.
    REQUIRE(one.image.rgb.size() == static_cast<size_t>(kWidth * kHeight * 3));
    CHECK(one.counts.camera == static_cast<std::uint64_t>(kWidth * kHeight * kSamples));
    CHECK(one.counts.shadow > 0);
    CHECK(one.counts.reflection > 0);
    CHECK(one.counts.refraction > 0);
    std::set<float> distinct(one.image.rgb.begin(), one.image.rgb.end());
    CHECK(distinct.size() > 100);

    for (int threads : {2, 3, 7}) {
        CAPTURE(threads);
        RenderResult many = render_with(scene, threads);
        CHECK(many.threads == threads);
        CHECK(many.image.rgb == one.image.rgb);  // bit for bit
        CHECK(as_tuple(many.counts) == as_tuple(one.counts));
        CHECK_FALSE(many.cancelled);
    }
}

TEST_CASE("determinism: a region render is exactly those pixels of the full render",
          "[determinism]") {
    const Scene scene = test_scene();
    const RenderResult full = render_with(scene, 2);
    // Across tile boundaries (tiles are 16 pixels), and odd-sized.
    const Region region{10, 5, 37, 29};
    const RenderResult part = render_with(scene, 3, region);

    REQUIRE(part.image.width == region.width());
    REQUIRE(part.image.height == region.height());
    CHECK(part.image.x_origin == region.x0);
    CHECK(part.image.y_origin == region.y0);
    CHECK(part.image.full_width == kWidth);
    CHECK(part.image.full_height == kHeight);
    CHECK(part.counts.camera == static_cast<std::uint64_t>(region.pixels() * kSamples));

    int differing = 0;
    for (int y = 0; y < region.height(); ++y)
        for (int x = 0; x < region.width(); ++x) {
            size_t i = part.image.index(x, y);
            size_t j = full.image.index(region.x0 + x, region.y0 + y);
            for (size_t k = 0; k < 3; ++k)
                if (part.image.rgb[i + k] != full.image.rgb[j + k]) ++differing;
        }
    CHECK(differing == 0);
}

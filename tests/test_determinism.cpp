// render() gives the same bytes and the same ray counts for any thread count and on every run,
// a region render is exactly the matching pixels of the full render, and a volume estimate
// gives the same numbers, bit for bit, for 1, 2 and 7 threads and on every run.
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <set>
#include <tuple>
#include <vector>

#include "render/render.h"
#include "scene/load.h"
#include "scene_building.h"
#include "volume/measure.h"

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

TEST_CASE("determinism: the same image on repeated runs", "[determinism]") {
    const Scene scene = test_scene();
    for (int threads : {1, 2, 7}) {
        CAPTURE(threads);
        RenderResult first = render_with(scene, threads);
        RenderResult again = render_with(scene, threads);
        REQUIRE(first.image.rgb.size() == again.image.rgb.size());
        CHECK(std::memcmp(first.image.rgb.data(), again.image.rgb.data(),
                          first.image.rgb.size() * sizeof(float)) == 0);
        CHECK(as_tuple(first.counts) == as_tuple(again.counts));
    }
}

namespace {

/// Every number of a volume report that does not depend on the clock, for exact comparison.
std::vector<double> report_numbers(const VolumeReport& r) {
    std::vector<double> v{r.volume,
                          r.signed_volume,
                          r.std_error,
                          static_cast<double>(r.rays),
                          static_cast<double>(r.refined_cells),
                          static_cast<double>(r.open_rays)};
    if (r.centroid) v.insert(v.end(), {r.centroid->x, r.centroid->y, r.centroid->z});
    for (int i = 0; i < kSegmentCategories; ++i)
        v.push_back(static_cast<double>(r.counts[static_cast<SegmentCategory>(i)]));
    for (const ViewResult& view : r.views) v.insert(v.end(), {view.volume, view.std_error});
    if (r.map)
        for (double t : r.map->values) v.push_back(t);
    return v;
}

}  // namespace

TEST_CASE("determinism: volume estimates are the same for 1, 2 and 7 threads, every run",
          "[determinism][volume]") {
    // A sphere, a CSG difference and a torus: every crossing kind and overlapping boxes.
    const Scene scene = load_scene_from_string(
        "sphere { center 0 0 0 radius 1 }\n"
        "difference { box { min 1.5 -1 -1 max 3.5 1 1 } sphere { center 2.5 0 0 radius 1.2 } }\n"
        "torus { center 0 2.5 0 axis 1 1 0 major 1 minor 0.4 }\n",
        "determinism.scene", nullptr, false);
    for (bool adaptive : {false, true}) {
        CAPTURE(adaptive);
        VolumeRequest req;
        req.rays = 96;
        req.replicas = 3;
        req.views = 2;
        req.adaptive = adaptive;
        req.map_size = 32;
        req.threads = 1;
        const std::vector<double> one = report_numbers(measure_volume(scene, req));
        REQUIRE(one.size() > 20);
        CHECK(one[0] > 0.0);
        for (int threads : {1, 2, 7}) {
            CAPTURE(threads);
            req.threads = threads;
            for (int run = 0; run < 2; ++run) {
                std::vector<double> many = report_numbers(measure_volume(scene, req));
                REQUIRE(many.size() == one.size());
                CHECK(std::memcmp(many.data(), one.data(), one.size() * sizeof(double)) == 0);
            }
        }
    }
}

// Whitted shading through trace() on tiny scenes built in code: ambient, Lambert, shadows
// (opaque and transparent, ending at the light), mirrors, glass with Fresnel and Snell's law,
// glass with fixed weights, the depth limit and Phong highlights; and trace_rays() with the
// shadow cache against trace() alone.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <vector>

#include "intersect/queries.h"
#include "intersect/scene_bvh.h"
#include "intersect/surface.h"
#include "render/whitted.h"
#include "scene_building.h"

using namespace strahl;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double kExact = 1e-12;  // colours that are exact up to a few roundings
// A secondary ray starts off the surface (kOffsetRel), which moves where it lands by about as
// much relative to the scene: angles there are this close.
constexpr double kAfterOffset = 1e-8;

/// An empty scene: black background, no ambient light, no lights, no materials yet.
Scene empty_scene() {
    Scene s;
    s.image.background = Color{0.0};
    s.ambient = Color{0.0};
    return s;
}

/// A material that only does what the test switches on.
Material matte(Color color, double diffuse) {
    Material m;
    m.color = color;
    m.ambient = 0.0;
    m.diffuse = diffuse;
    m.specular = 0.0;
    m.reflect = 0.0;
    m.transparency = 0.0;
    return m;
}

using testing::add_material;
using testing::add_shape;

void add_point_light(Scene& s, Vec3 position, double intensity, Color color = Color{1.0}) {
    Light l;
    l.kind = LightKind::point;
    l.position = position;
    l.intensity = intensity;
    l.color = color;
    s.lights.push_back(l);
}

Color shade(const Scene& s, const Ray& ray, RayCounts& counts) {
    TraceContext ctx{s, counts};
    return trace(ctx, ray, 1, 1.0);
}

bool near(const Color& a, const Color& b) {
    return glm::length(a - b) <= kExact;
}

const Plane kFloor{Vec3{0.0}, Vec3{0.0, 1.0, 0.0}};  // y = 0, facing up

}  // namespace

TEST_CASE("shading: a ray that hits nothing returns the background", "[shading]") {
    Scene s = empty_scene();
    s.image.background = Color{0.1, 0.2, 0.3};
    RayCounts counts;
    CHECK(shade(s, Ray{Vec3{0.0}, Vec3{0.0, 0.0, 1.0}}, counts) == s.image.background);
    CHECK(counts.total() == 0);
}

TEST_CASE("shading: with ambient light only, colour = ambient * ka * colour", "[shading]") {
    Scene s = empty_scene();
    s.ambient = Color{0.2, 0.4, 0.5};
    Material m = matte(Color{0.8, 0.6, 0.4}, 0.9);
    m.ambient = 0.5;
    add_shape(s, Sphere{Vec3{0.0}, 1.0}, add_material(s, m));
    RayCounts counts;
    Color c = shade(s, Ray{Vec3{0.0, 0.0, -5.0}, Vec3{0.0, 0.0, 1.0}}, counts);
    CHECK(near(c, Color{0.2 * 0.5 * 0.8, 0.4 * 0.5 * 0.6, 0.5 * 0.5 * 0.4}));
    CHECK(counts.total() == 0);  // no lights: no shadow rays
}

TEST_CASE("shading: a point light above a diffuse plane", "[shading]") {
    Scene s = empty_scene();
    const Color colour{0.5, 0.25, 1.0};
    const Color light_colour{1.0, 0.5, 0.25};
    add_shape(s, kFloor, add_material(s, matte(colour, 0.8)));
    add_point_light(s, Vec3{0.0, 4.0, 0.0}, 2.0, light_colour);
    const Color full = 0.8 * 2.0 * light_colour * colour;  // diffuse · intensity · colours

    SECTION("straight below the light: cos = 1") {
        RayCounts counts;
        Color c = shade(s, Ray{Vec3{0.0, 1.0, 0.0}, Vec3{0.0, -1.0, 0.0}}, counts);
        CHECK(near(c, full));
        CHECK(counts.shadow == 1);
    }
    SECTION("three units aside: a 3-4-5 triangle, cos = 4/5, no distance falloff") {
        RayCounts counts;
        Color c = shade(s, Ray{Vec3{3.0, 5.0, 0.0}, Vec3{0.0, -1.0, 0.0}}, counts);
        CHECK(near(c, 0.8 * full));
        CHECK(counts.shadow == 1);
    }
}

TEST_CASE("shading: shadows", "[shading]") {
    Scene s = empty_scene();
    s.ambient = Color{0.1};
    const Color colour{0.5, 0.25, 1.0};
    Material floor = matte(colour, 0.8);
    floor.ambient = 1.0;
    add_shape(s, kFloor, add_material(s, floor));
    add_point_light(s, Vec3{0.0, 4.0, 0.0}, 2.0);
    // The camera ray looks straight down at (3, 0, 0), 5 units from the light.
    const Ray down{Vec3{3.0, 5.0, 0.0}, Vec3{0.0, -1.0, 0.0}};
    const Color ambient_part = 0.1 * colour;
    const Color direct_part = 0.8 * 2.0 * colour * 0.8;
    // A ball halfway along the segment from (3, 0, 0) to the light, off the camera ray.
    const Sphere blocker{Vec3{1.5, 2.0, 0.0}, 0.5};

    SECTION("unblocked, for reference") {
        RayCounts counts;
        CHECK(near(shade(s, down, counts), ambient_part + direct_part));
    }
    SECTION("an opaque ball takes all the direct light, and the shadow ray is counted") {
        add_shape(s, blocker, add_material(s, matte(Color{1.0}, 1.0)));
        RayCounts counts;
        CHECK(near(shade(s, down, counts), ambient_part));
        CHECK(counts.shadow == 1);
    }
    SECTION("a ball of transparency 0.5 is crossed twice: 0.5^2 of the light passes") {
        Material glassy = matte(Color{1.0}, 1.0);
        glassy.transparency = 0.5;
        add_shape(s, blocker, add_material(s, glassy));
        RayCounts counts;
        CHECK(near(shade(s, down, counts), ambient_part + 0.25 * direct_part));
    }
    SECTION("a transparent plane in the way is crossed once: 0.5 passes") {
        Material glassy = matte(Color{1.0}, 1.0);
        glassy.transparency = 0.5;
        add_shape(s, Plane{Vec3{0.0, 2.0, 0.0}, Vec3{0.0, 1.0, 0.0}}, add_material(s, glassy));
        // Look from below that plane, so the camera ray itself never meets it.
        Ray low{Vec3{3.0, 1.0, -1.0}, Vec3{0.0, -1.0, 1.0}};
        RayCounts counts;
        CHECK(near(shade(s, low, counts), ambient_part + 0.5 * direct_part));
    }
    SECTION("a ball beyond the light casts no shadow: the shadow ray ends at the light") {
        // On the line from (3, 0, 0) through the light, as far again past it.
        add_shape(s, Sphere{Vec3{-3.0, 8.0, 0.0}, 0.5}, add_material(s, matte(Color{1.0}, 1.0)));
        RayCounts counts;
        CHECK(near(shade(s, down, counts), ambient_part + direct_part));
        CHECK(counts.shadow == 1);
    }
    SECTION("a light behind the surface casts no shadow ray at all") {
        s.lights[0].position = Vec3{0.0, -4.0, 0.0};
        RayCounts counts;
        CHECK(near(shade(s, down, counts), ambient_part));
        CHECK(counts.shadow == 0);
    }
    SECTION("the far side of a ball, turned from the light, casts no shadow ray either") {
        Scene ball = empty_scene();
        add_shape(ball, Sphere{Vec3{0.0}, 1.0}, add_material(ball, matte(Color{1.0}, 1.0)));
        add_point_light(ball, Vec3{10.0, 0.0, 0.0}, 1.0);
        RayCounts counts;
        Color c = shade(ball, Ray{Vec3{-5.0, 0.0, 0.0}, Vec3{1.0, 0.0, 0.0}}, counts);
        CHECK(c == Color{0.0});
        CHECK(counts.shadow == 0);
    }
}

TEST_CASE("shading: a directional light shines from infinitely far away", "[shading]") {
    Scene s = empty_scene();
    add_shape(s, kFloor, add_material(s, matte(Color{0.5}, 1.0)));
    Light sun;
    sun.kind = LightKind::directional;
    sun.direction = glm::normalize(Vec3{0.0, -4.0, 3.0});  // cos θ = 4/5 on the floor
    sun.intensity = 1.5;
    s.lights.push_back(sun);
    const Ray down{Vec3{0.0, 1.0, 0.0}, Vec3{0.0, -1.0, 0.0}};
    RayCounts counts;
    CHECK(near(shade(s, down, counts), Color{1.0 * 1.5 * 0.5 * 0.8}));
    CHECK(counts.shadow == 1);

    SECTION("and anything towards the light, however far, casts a shadow") {
        add_shape(s, Sphere{Vec3{0.0, 4000.0, -3000.0}, 10.0},
                  add_material(s, matte(Color{1.0}, 1.0)));
        CHECK(shade(s, down, counts) == Color{0.0});
    }
}

TEST_CASE("shading: a perfect mirror shows what it faces", "[shading]") {
    Scene s = empty_scene();
    s.ambient = Color{1.0};
    // A green wall x = 5 lit by ambient light only: its colour is exactly its own.
    const Color wall_colour{0.2, 0.7, 0.3};
    Material wall = matte(wall_colour, 0.0);
    wall.ambient = 1.0;
    add_shape(s, Plane{Vec3{5.0, 0.0, 0.0}, Vec3{-1.0, 0.0, 0.0}}, add_material(s, wall));
    // A red mirror floor that reflects everything and shows none of its own colour.
    Material mirror = matte(Color{0.9, 0.1, 0.1}, 0.0);
    mirror.reflect = 1.0;
    add_shape(s, kFloor, add_material(s, mirror));
    // Down at 45° onto the floor at (1, 0, 0), then up at 45° into the wall.
    const Ray ray{Vec3{0.0, 1.0, 0.0}, Vec3{1.0, -1.0, 0.0}};

    SECTION("the mirror returns the wall's colour and counts one reflection ray") {
        RayCounts counts;
        CHECK(near(shade(s, ray, counts), wall_colour));
        CHECK(counts.reflection == 1);
        CHECK(counts.refraction == 0);
        CHECK(counts.camera_hits == 1);  // the camera ray's; the reflected ray's is not one
    }
    SECTION("at max_depth 1 the camera ray spawns no reflection") {
        s.image.max_depth = 1;
        RayCounts counts;
        CHECK(shade(s, ray, counts) == Color{0.0});
        CHECK(counts.reflection == 0);
    }
}

TEST_CASE("shading: a glass ball splits light by Fresnel", "[shading]") {
    Scene s = empty_scene();
    const Color sky{0.3, 0.6, 0.9};
    s.image.background = sky;
    Material glass = matte(Color{1.0}, 0.0);
    glass.transparency = 1.0;
    glass.ior = 1.5;
    add_shape(s, Sphere{Vec3{0.0}, 1.0}, add_material(s, glass));
    const double r0 = 0.04;  // ((1 - 1.5)/(1 + 1.5))²

    SECTION("head on, depth 2: only the 4% reflected off the front reaches the sky") {
        // The refracted ray reaches the back surface at depth 2 and may spawn nothing more.
        s.image.max_depth = 2;
        RayCounts counts;
        Color c = shade(s, Ray{Vec3{0.0, 0.0, -5.0}, Vec3{0.0, 0.0, 1.0}}, counts);
        CHECK(near(c, r0 * sky));
        CHECK(counts.reflection == 1);
        CHECK(counts.refraction == 1);
    }
    SECTION("head on, depth 3: plus 96% in and 96% out again") {
        s.image.max_depth = 3;
        RayCounts counts;
        Color c = shade(s, Ray{Vec3{0.0, 0.0, -5.0}, Vec3{0.0, 0.0, 1.0}}, counts);
        CHECK(near(c, (r0 + (1.0 - r0) * (1.0 - r0)) * sky));
        CHECK(counts.reflection == 2);  // off the front, and back inside off the rear
        CHECK(counts.refraction == 2);  // in, and out
    }
    SECTION("at cos = 0.8 the reflected share is Schlick's R0 + (1 - R0)(1 - cos)^5") {
        s.image.max_depth = 2;
        RayCounts counts;
        Color c = shade(s, Ray{Vec3{0.0, 0.6, -5.0}, Vec3{0.0, 0.0, 1.0}}, counts);
        CHECK(near(c, (r0 + (1.0 - r0) * std::pow(0.2, 5.0)) * sky));
    }
    SECTION("the refracted rays bend by Snell's law, n1 sin(t1) = n2 sin(t2), in and out") {
        // The ray meets the ball at (0, 0.6, -0.8): sin = 0.6 outside, 0.4 inside.
        s.image.max_depth = 3;
        RayCounts counts;
        TraceContext ctx{s, counts};
        ShadingRecord record;
        trace(ctx, Ray{Vec3{0.0, 0.6, -5.0}, Vec3{0.0, 0.0, 1.0}}, 1, 1.0, &record);
        auto refracted = [](const ShadingRecord& r) -> const ShadingRecord* {
            for (const auto& [w, child] : r.children)
                if (child->kind == ShadingRecord::Kind::refraction) return child.get();
            return nullptr;
        };
        // The sine of the angle between a ray and a surface normal.
        auto sine = [](const Ray& ray, const Vec3& normal) {
            return glm::length(glm::cross(glm::normalize(ray.dir), normal));
        };
        const ShadingRecord* in = refracted(record);
        REQUIRE(in);
        CHECK_THAT(sine(record.ray, record.normal), WithinAbs(0.6, kExact));
        CHECK_THAT(sine(in->ray, record.normal), WithinAbs(0.4, kExact));  // 1 · 0.6 = 1.5 · 0.4
        // At the back surface the ray meets the normal at 0.4 again, and leaves at 0.6.
        const ShadingRecord* out = refracted(*in);
        REQUIRE(out);
        CHECK_THAT(sine(in->ray, in->normal), WithinAbs(0.4, kAfterOffset));
        CHECK_THAT(sine(out->ray, in->normal), WithinAbs(0.6, kAfterOffset));
    }
    SECTION("inside the glass beyond the critical angle everything is reflected") {
        // From (0, 0.9, 0) along +z the ray meets the surface 64° from its normal (> 41.8°).
        s.image.max_depth = 2;
        RayCounts counts;
        shade(s, Ray{Vec3{0.0, 0.9, 0.0}, Vec3{0.0, 0.0, 1.0}}, counts);
        CHECK(counts.reflection == 1);
        CHECK(counts.refraction == 0);
    }
}

TEST_CASE("shading: glass with fixed weights and no reflect still casts its reflected ray",
          "[shading]") {
    // SPD's rule (NFF's weights, gears' glass): every hit on a transmitter spawns a reflected
    // ray, which at weight 0 adds nothing to the colour.
    Scene s = empty_scene();
    const Color sky{0.3, 0.6, 0.9};
    s.image.background = sky;
    s.image.max_depth = 3;
    Material glass = matte(Color{1.0}, 0.0);
    glass.transparency = 1.0;
    glass.ior = 1.5;
    glass.fresnel = false;
    add_shape(s, Sphere{Vec3{0.0}, 1.0}, add_material(s, glass));
    const Ray ray{Vec3{0.0, 0.3, -5.0}, Vec3{0.0, 0.0, 1.0}};
    RayCounts counts;
    CHECK(near(shade(s, ray, counts), sky));  // in and out at weight 1: the sky
    CHECK(counts.refraction == 2);
    CHECK(counts.reflection == 2);  // off the front, and inside off the back
    RayCounts recorded;
    TraceContext ctx{s, recorded};
    ShadingRecord record;
    trace(ctx, ray, 1, 1.0, &record);
    REQUIRE(record.children.size() == 2);
    CHECK(record.children[0].second->kind == ShadingRecord::Kind::reflection);
    CHECK(record.children[0].first == 0.0);

    SECTION("a cutoff skips it, as any ray too weak for the pixel") {
        s.image.cutoff = 1e-3;
        RayCounts cut;
        CHECK(near(shade(s, ray, cut), sky));
        CHECK(cut.reflection == 0);
        CHECK(cut.refraction == 2);
    }
}

TEST_CASE("shading: a smooth normal turned away from the ray gives way to the face's",
          "[shading]") {
    // The face's normal is -z, towards the ray; the vertex normals lean so far to +y that the
    // ray sees their back. Shaded with them, Fresnel's cosine was negative: 4.4 times the sky
    // reflected, no refracted ray.
    Scene s = empty_scene();
    s.image.background = Color{1.0};
    Material glass = matte(Color{1.0}, 0.0);
    glass.transparency = 1.0;
    glass.ior = 1.5;
    Triangle t{Vec3{-2.0, -2.0, 0.0}, Vec3{0.0, 2.0, 0.0}, Vec3{2.0, -2.0, 0.0}};
    t.n0 = t.n1 = t.n2 = glm::normalize(Vec3{0.0, 1.0, -0.1});
    t.has_normals = true;
    add_shape(s, t, add_material(s, glass));
    const Ray ray{Vec3{0.0, -0.5, -1.0}, Vec3{0.0, 0.5, 1.0}};
    auto hit = closest_hit(s, nullptr, ray, Range::forward());
    REQUIRE(hit);
    SurfacePoint sp = surface_point(s, ray, *hit);
    CHECK(glm::dot(ray.dir, sp.shading) < 0.0);
    CHECK(sp.shading == sp.facing);
    // Everything seen is sky, split between the reflected and the refracted ray: 1 in all.
    RayCounts counts;
    CHECK(near(shade(s, ray, counts), Color{1.0}));
    CHECK(counts.reflection == 1);
    CHECK(counts.refraction == 1);
}

TEST_CASE("shading: the Phong highlight peaks in the mirror direction", "[shading]") {
    Scene s = empty_scene();
    Material shiny = matte(Color{1.0, 0.0, 0.0}, 0.0);  // red, but the highlight is white
    shiny.specular = 0.7;
    shiny.shininess = 32.0;
    add_shape(s, kFloor, add_material(s, shiny));
    add_point_light(s, Vec3{-2.0, 4.0, 0.0}, 2.0);
    const Vec3 eye{2.0, 4.0, 0.0};
    auto look_at_floor = [&](Vec3 target) {
        RayCounts counts;
        return shade(s, Ray{eye, target - eye}, counts);
    };

    // At the origin the light's mirror direction points exactly at the eye.
    const Color peak = look_at_floor(Vec3{0.0});
    CHECK(near(peak, Color{0.7 * 2.0}));  // specular · intensity
    for (Vec3 off : {Vec3{0.2, 0.0, 0.0}, Vec3{-0.2, 0.0, 0.0}, Vec3{0.0, 0.0, 0.2}}) {
        CAPTURE(off.x, off.z);
        CHECK(look_at_floor(off).r < peak.r);
    }
    SECTION("away from the peak it falls off as (r.v)^shininess") {
        Vec3 p{0.5, 0.0, 0.0};
        Vec3 r = glm::normalize(Vec3{2.5, 4.0, 0.0});  // the light's direction, mirrored
        Vec3 v = glm::normalize(eye - p);
        CHECK_THAT(look_at_floor(p).g,
                   WithinAbs(0.7 * 2.0 * std::pow(glm::dot(r, v), 32.0), kExact));
    }
}

TEST_CASE("shading: packets and the shadow cache give trace()'s colours, to the bit", "[shading]") {
    // 4,900 opaque balls over a floor, every fifth a mirror, under four lights: 19,600
    // (primitive, light) pairs, more than the cache's entries, so pairs share entries.
    Scene s = empty_scene();
    s.ambient = Color{0.1};
    Material dull = matte(Color{0.7, 0.5, 0.3}, 0.8);
    Material mirror = dull;
    mirror.reflect = 0.6;
    const int m_dull = add_material(s, dull);
    const int m_mirror = add_material(s, mirror);
    add_shape(s, kFloor, m_dull);
    for (int i = 0; i < 70; ++i)
        for (int k = 0; k < 70; ++k)
            add_shape(s, Sphere{Vec3{i - 35.0, 0.45 + 0.3 * ((i * k) % 3), k - 35.0}, 0.45},
                      (i + k) % 5 == 0 ? m_mirror : m_dull);
    add_point_light(s, Vec3{-20.0, 15.0, -10.0}, 0.5);
    add_point_light(s, Vec3{25.0, 8.0, 5.0}, 0.4);
    add_point_light(s, Vec3{0.0, 30.0, 30.0}, 0.3);
    add_point_light(s, Vec3{5.0, 2.0, -40.0}, 0.3);
    REQUIRE(s.primitives.size() * s.lights.size() > kShadowCacheEntries);
    const Bvh bvh = build_bvh(s.primitives);

    RayCounts one_counts, packet_counts;
    TraceContext alone{s, one_counts, &bvh};  // no cache
    std::vector<std::int32_t> cache(kShadowCacheEntries, -1);
    TraceContext packed{s, packet_counts, &bvh, cache.data()};
    const Vec3 eye{0.0, 12.0, -45.0};
    int shadowed = 0;
    for (int y = 0; y < 48; ++y)
        for (int x0 = 0; x0 < 64; x0 += kRayPacket) {
            Ray rays[kRayPacket];
            double weights[kRayPacket];
            for (int r = 0; r < kRayPacket; ++r) {
                const Vec3 target{(x0 + r) - 32.0, 0.0, y * 1.5 - 30.0};
                rays[r] = Ray{eye, target - eye};
                weights[r] = 1.0;
            }
            Color out[kRayPacket];
            trace_rays(packed, rays, kRayPacket, 1, weights, out);
            for (int r = 0; r < kRayPacket; ++r) {
                const Color want = trace(alone, rays[r], 1, 1.0);
                CAPTURE(x0 + r, y);
                CHECK(out[r] == want);
                shadowed += want.x < 0.2 ? 1 : 0;
            }
        }
    CHECK(packet_counts.shadow == one_counts.shadow);
    CHECK(packet_counts.reflection == one_counts.reflection);
    CHECK(packet_counts.reflection > 0);
    CHECK(shadowed > 100);  // the cache had blockers to remember
}

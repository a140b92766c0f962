// The error bar covers the error: over a battery of solids with closed forms (plain, CSG,
// transformed, bounded by infinite parts), seen in both projections, along an axis and
// obliquely, with and without adaptive refinement, the estimate lies within three reported
// error bars of the true volume in at least nine cases in ten.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "core/math.h"
#include "scene/load.h"
#include "volume/measure.h"

using namespace strahl;

namespace {

struct Solid {
    const char* name;
    std::string text;
    double volume;
};

std::vector<Solid> battery() {
    const double pi = kPi;
    return {
        {"sphere", "sphere { center 0.3 -0.2 0.1  radius 1 }", 4.0 / 3.0 * pi},
        {"box", "box { min 0 0 0  max 2 1 0.5 }", 1.0},
        {"cylinder", "cylinder { base 0 0 0  top 0 2 0  radius 1 }", 2.0 * pi},
        {"cone", "cone { base 0 0 0  base_radius 1  top 0 2 0  top_radius 0.4 }",
         pi * 2.0 / 3.0 * (1.0 + 0.4 + 0.16)},
        {"torus", "torus { center 0 0 0  major 1  minor 0.3 }", 2.0 * pi * pi * 0.09},
        {"cube less ball",
         "difference { box { min -0.5 -0.5 -0.5  max 0.5 0.5 0.5 }\n"
         "  sphere { center 0 0 0  radius 0.6 } }",
         // The cube less the ball's part inside it: the ball of 0.6 pokes out of all six faces.
         1.0 - (4.0 / 3.0 * pi * 0.216 - 6.0 * pi * 0.01 * (1.8 - 0.1) / 3.0)},
        {"two balls",
         "union { sphere { center 0 0 0  radius 1 }  sphere { center 1 0 0  radius 1 } }",
         8.0 / 3.0 * pi - 5.0 * pi / 12.0},
        {"cap",
         "intersection { sphere { center 0 0 0  radius 1 }  plane { point 0 0.4 0  normal 0 -1 0 } "
         "}",
         pi * 0.36 * 2.4 / 3.0},
        {"steinmetz",
         "intersection { cylinder { base 0 0 0  top 1 0 0  radius 1  infinite }\n"
         "  cylinder { base 0 0 0  top 0 1 0  radius 1  infinite } }",
         16.0 / 3.0},
        {"ellipsoid", "sphere { center 0 0 0  radius 1  scale 0.8 1.5 0.6  rotate 1 1 0 30 }",
         4.0 / 3.0 * pi * 0.72},
        {"turned box", "box { min -1 -1 -1  max 1 1 1  rotate 0 1 0 30  rotate 1 0 0 10 }", 8.0},
    };
}

}  // namespace

TEST_CASE("volume battery: the error lies within three error bars in nine cases in ten",
          "[volume]") {
    int cases = 0, covered = 0;
    for (const Solid& solid : battery()) {
        Scene scene = load_scene_from_string(solid.text + "\n", "battery.scene", nullptr, false);
        for (VolumeProjection projection : {VolumeProjection::parallel, VolumeProjection::central})
            for (bool adaptive : {false, true})
                for (Vec3 dir : {default_view_direction(), Vec3{0, 0, 1}})
                    for (int rays : {128, 256}) {
                        VolumeRequest req;
                        req.projection = projection;
                        req.adaptive = adaptive;
                        req.direction = dir;
                        req.rays = rays;
                        VolumeReport r = measure_volume(scene, req);
                        const double error = std::abs(r.volume - solid.volume);
                        const bool inside = error <= 3.0 * r.std_error;
                        ++cases;
                        covered += inside ? 1 : 0;
                        if (!inside)
                            WARN(solid.name
                                 << (projection == VolumeProjection::central ? " central"
                                                                             : " parallel")
                                 << (adaptive ? " adaptive" : "") << " dir " << dir.x << ' '
                                 << dir.y << ' ' << dir.z << " N " << rays << ": error " << error
                                 << " is " << error / r.std_error << " bars");
                    }
    }
    CAPTURE(cases, covered);
    CHECK(covered >= 0.9 * cases);
}

TEST_CASE("volume battery: no bias that every shifted lattice shares", "[volume]") {
    // Sixteen lattices make a tight bar, so a bias they all share stands out: central rays weighed
    // by their cell's solid angle (not the density where they cross) were 21 bars off here, and
    // refinement choosing its cells from the lattice it refines 1772 bars on the box.
    Scene box =
        load_scene_from_string("box { min 0 0 0  max 2 1 0.5 }\n", "box.scene", nullptr, false);
    Scene hollow = load_scene_from_string(
        "difference { box { min -0.5 -0.5 -0.5  max 0.5 0.5 0.5 }\n"
        "  sphere { center 0 0 0  radius 0.6 } }\n",
        "hollow.scene", nullptr, false);
    const double hollow_volume = 0.20203546598;
    VolumeRequest central;
    central.projection = VolumeProjection::central;
    central.rays = 512;
    central.replicas = 16;
    VolumeReport c = measure_volume(box, central);
    CHECK(std::abs(c.volume - 1.0) <= 3.0 * c.std_error);
    VolumeRequest adaptive;
    adaptive.adaptive = true;
    adaptive.rays = 256;
    adaptive.replicas = 16;
    for (Vec3 dir : {default_view_direction(), Vec3{0, 0, 1}}) {
        adaptive.direction = dir;
        VolumeReport a = measure_volume(box, adaptive);
        CHECK(std::abs(a.volume - 1.0) <= 3.0 * a.std_error);
        VolumeReport h = measure_volume(hollow, adaptive);
        CHECK(std::abs(h.volume - hollow_volume) <= 3.0 * h.std_error);
    }
    // Few rays per side: a cell is then wider than the window's margin, and a refined cell
    // reaching into the solid with its own ray outside the window must still be cast (it was
    // not: 5 to 6 bars low, every time).
    Scene cube =
        load_scene_from_string("box { min 0 0 0  max 1 1 1 }\n", "cube.scene", nullptr, false);
    VolumeRequest coarse;
    coarse.adaptive = true;
    coarse.direction = Vec3{0, 0, 1};
    coarse.replicas = 64;
    for (int rays : {12, 16, 20}) {
        INFO(rays << " rays per side");
        coarse.rays = rays;
        VolumeReport a = measure_volume(cube, coarse);
        CHECK(std::abs(a.volume - 1.0) <= 3.0 * a.std_error);
    }
}

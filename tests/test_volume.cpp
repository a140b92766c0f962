// Volume mode against analytic volumes, and its parts: the inside segments and categories, the
// pixel solid angle, the fitted views, the guard rails, and reproducibility.
#include <unistd.h>

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/diag.h"
#include "encode_mesh.h"
#include "generate_mesh.h"
#include "intersect/queries.h"
#include "intersect/scene_bvh.h"
#include "intersect/segments.h"
#include "intersect/surface.h"
#include "mesh/mesh_analysis.h"
#include "scene/load.h"
#include "volume/estimate.h"
#include "volume/measure.h"

using namespace strahl;

namespace {

Scene scene_of(const std::string& body) {
    return load_scene_from_string("material \"m\" { color 1 1 1 }\n" + body, "test.scene", nullptr,
                                  false);
}

double rel(double estimate, double exact) {
    return estimate / exact - 1.0;
}

VolumeReport measure(const std::string& body, VolumeRequest req = {}) {
    return measure_volume(scene_of(body), req);
}

const double kSphereVolume = 4.0 / 3.0 * kPi;

Crossing cr(double t, CrossingKind kind, int prim) {
    return Crossing{t, kind, Part::surface, -1, prim};
}

}  // namespace

TEST_CASE("volume: crossings become inside segments by winding count and parity", "[volume]") {
    using K = CrossingKind;
    std::vector<bool> solids(3, false);
    LineSegments line;
    SECTION("two overlapping solids count once by winding, the overlap is outside by parity") {
        CrossingList c{cr(1, K::enter, 0), cr(2, K::enter, 1), cr(3, K::exit, 0),
                       cr(4, K::exit, 1)};
        inside_segments(c, InsideRule::winding, solids, line);
        REQUIRE(line.inside.size() == 1);
        CHECK(line.inside[0].t_in == 1.0);
        CHECK(line.inside[0].t_out == 4.0);
        inside_segments(c, InsideRule::parity, solids, line);
        REQUIRE(line.inside.size() == 2);
        CHECK(line.inside[0].t_out == 2.0);
        CHECK(line.inside[1].t_in == 3.0);
        CHECK_FALSE(line.open_end);
    }
    SECTION("touches do not change the inside; between an entry and an exit they are counted") {
        CrossingList c{cr(0.5, K::touch, 2), cr(1, K::enter, 0), cr(1.5, K::touch, 2),
                       cr(2, K::exit, 0)};
        inside_segments(c, InsideRule::winding, solids, line);
        REQUIRE(line.inside.size() == 1);
        CHECK(line.inside[0].touches == 1);
        SegmentCounts counts;
        count_categories(c, line, counts);
        CHECK(counts.to_first_entry == 1);
        CHECK(counts.inside == 0);
        CHECK(counts.inside_with_touches == 1);
        CHECK(counts.after_last_exit == 1);
    }
    SECTION("rays that only touch, and rays that miss") {
        SegmentCounts counts;
        CrossingList touch{cr(1, K::touch, 0)};
        inside_segments(touch, InsideRule::winding, solids, line);
        count_categories(touch, line, counts);
        CrossingList none;
        inside_segments(none, InsideRule::winding, solids, line);
        count_categories(none, line, counts);
        CHECK(counts.touches_only == 1);
        CHECK(counts.miss == 1);
        CHECK(counts.to_first_entry == 0);
    }
    SECTION("a shared mesh edge reported by both triangles counts once") {
        std::vector<bool> surfaces(3, true);
        CrossingList c{cr(1, K::enter, 0), cr(1 + 1e-13, K::enter, 1), cr(3, K::exit, 2)};
        inside_segments(c, InsideRule::winding, surfaces, line);
        REQUIRE(line.inside.size() == 1);
        CHECK(line.inside[0].t_out == 3.0);
        CHECK_FALSE(line.open_end);
        // Two solids entered at one distance are two entries, not one reported twice.
        CrossingList s{cr(1, K::enter, 0), cr(1, K::enter, 1), cr(2, K::exit, 0),
                       cr(3, K::exit, 1)};
        inside_segments(s, InsideRule::winding, solids, line);
        REQUIRE(line.inside.size() == 1);
        CHECK(line.inside[0].t_out == 3.0);
    }
    SECTION("an origin inside and a surface that does not close") {
        CrossingList c{cr(-1, K::enter, 0), cr(1, K::exit, 0), cr(2, K::enter, 1)};
        inside_segments(c, InsideRule::winding, solids, line);
        CHECK(line.origin_inside);
        CHECK(line.open_end);
    }
}

TEST_CASE("volume: analytic solids at the default settings", "[volume]") {
    SECTION("sphere") {
        VolumeReport r = measure("sphere { center 0.3 1 -2  radius 1.5  material \"m\" }");
        double exact = kSphereVolume * 1.5 * 1.5 * 1.5;
        CHECK(std::abs(rel(r.volume, exact)) <= 1e-5);
        REQUIRE(r.exact_sum);
        CHECK(*r.exact_sum == Approx(exact).epsilon(1e-15));
        CHECK(r.exact_sum_is_exact);
        REQUIRE(r.centroid);
        CHECK(glm::length(*r.centroid - Vec3{0.3, 1, -2}) <= 1e-5);
        CHECK(r.std_error > 0.0);
        CHECK(r.error_method.find("4 shifted lattices") != std::string::npos);
        CHECK(r.signed_volume == Approx(r.volume).epsilon(1e-12));
        CHECK(r.notes.empty());
    }
    SECTION("capped cylinder along an axis and oblique") {
        for (const char* top : {"0 2 0", "1.2 1.4 -0.7"}) {
            VolumeReport r = measure(std::string("cylinder { base 0 0 0  top ") + top +
                                     "  radius 0.6  material \"m\" }");
            double height =
                glm::length(std::get<Cylinder>(scene_of(std::string("cylinder { base 0 0 0  top ") +
                                                        top + "  radius 0.6 }")
                                                   .primitives[0]
                                                   .shape)
                                .top);
            double exact = kPi * 0.36 * height;
            INFO("top " << top);
            CHECK(std::abs(rel(r.volume, exact)) <= 1e-5);
            CHECK(std::abs(rel(*r.exact_sum, exact)) <= 1e-14);
        }
    }
    SECTION("cone frustum and its centroid") {
        VolumeReport r = measure(
            "cone { base 0 0 0  base_radius 1  top 0 0 3  top_radius 0.5  material \"m\" }");
        double exact = kPi * 3.0 / 3.0 * (1.0 + 0.5 + 0.25);
        CHECK(std::abs(rel(r.volume, exact)) <= 1e-5);
        // The frustum's centroid: h/4·(r0² + 2r0r1 + 3r1²)/(r0² + r0r1 + r1²) above the base.
        double zc = 3.0 / 4.0 * (1.0 + 1.0 + 0.75) / 1.75;
        CHECK(std::abs(r.centroid->z - zc) <= 1e-5);
    }
    SECTION("box and torus") {
        VolumeReport b = measure("box { min -1 0 0.5  max 1.5 0.4 2  material \"m\" }");
        CHECK(std::abs(rel(b.volume, 2.5 * 0.4 * 1.5)) <= 1e-5);
        CHECK(glm::length(*b.centroid - Vec3{0.25, 0.2, 1.25}) <= 1e-5);
        VolumeReport t =
            measure("torus { center 1 2 3  axis 1 1 0  major 1.5  minor 0.4  material \"m\" }");
        double exact = 2.0 * kPi * kPi * 1.5 * 0.16;
        CHECK(*t.exact_sum == Approx(exact).epsilon(1e-14));
        CHECK(std::abs(rel(t.volume, exact)) <= 1e-5);
        CHECK(glm::length(*t.centroid - Vec3{1, 2, 3}) <= 1e-5);
    }
    SECTION("two overlapping spheres: the union counts the lens once") {
        // Radius 1, centres 1 apart: the lens is π(4r + d)(2r − d)²/12.
        std::string body =
            "sphere { center 0 0 0  radius 1  material \"m\" }\n"
            "sphere { center 1 0 0  radius 1  material \"m\" }";
        double lens = kPi * (4.0 + 1.0) * 1.0 / 12.0;
        VolumeReport r = measure(body);
        CHECK(std::abs(rel(r.volume, 2 * kSphereVolume - lens)) <= 1e-5);
        CHECK_FALSE(r.exact_sum_is_exact);  // the closed forms only bound it
        // The winding integral counts the lens twice (the divergence theorem's answer), and
        // the report says the solids overlap.
        CHECK(std::abs(rel(r.signed_volume, 2 * kSphereVolume)) <= 1e-5);
        REQUIRE(r.notes.size() == 1);
        CHECK_THAT(r.notes[0], Catch::Contains("overlap"));
        CHECK(*r.exact_sum == Approx(2 * kSphereVolume));
        VolumeRequest parity;
        parity.rule = InsideRule::parity;
        VolumeReport p = measure(body, parity);
        CHECK(std::abs(rel(p.volume, 2 * kSphereVolume - 2 * lens)) <= 1e-5);
    }
    SECTION("CSG and transformed solids") {
        // A spherical cap of height h on a sphere of radius r: πh²(3r − h)/3.
        auto cap = [](double r, double h) { return kPi * h * h * (3.0 * r - h) / 3.0; };
        // The unit cube less a centred ball of radius 0.6, which pokes out through each face
        // (0.5 from the centre) in a cap of height 0.1; the caps do not meet (the edges are
        // 0.707 away).
        double cube_minus_ball = 1.0 - (kSphereVolume * 0.216 - 6.0 * cap(0.6, 0.1));
        CHECK(cube_minus_ball == Approx(0.2020354660).epsilon(1e-10));
        VolumeReport d = measure(
            "difference { box { min -0.5 -0.5 -0.5  max 0.5 0.5 0.5 }\n"
            "             sphere { center 0 0 0  radius 0.6 }  material \"m\" }");
        CHECK(std::abs(rel(d.volume, cube_minus_ball)) <= 1e-5);
        CHECK_FALSE(d.exact_sum);  // CSG has no closed form
        CHECK(glm::length(*d.centroid) <= 1e-5);

        // Sphere ∩ half-space: a cap on a ball of radius 1.2, cut square to an oblique normal
        // (a plane is the half-space behind its normal); its height is r less the plane's
        // distance from the centre.
        VolumeReport c = measure(
            "intersection { sphere { center 0.3 -0.2 0.1  radius 1.2 }\n"
            "  plane { point 0.6 0.4 0.5  normal -1 -2 -2 }  material \"m\" }");
        double distance =
            glm::dot(Vec3{0.6, 0.4, 0.5} - Vec3{0.3, -0.2, 0.1}, glm::normalize(Vec3{1, 2, 2}));
        CHECK(std::abs(rel(c.volume, cap(1.2, 1.2 - distance))) <= 1e-5);

        // A box turned and stretched: its volume times the scales' product.
        VolumeReport b = measure(
            "box { min 0 0 0  max 2 1 0.5  scale 1.5 0.8 1.2  rotate 1 1 0 35  "
            "translate 0.5 -1 2  material \"m\" }");
        CHECK(std::abs(rel(b.volume, 1.44)) <= 1e-5);
        REQUIRE(b.exact_sum);
        CHECK(*b.exact_sum == Approx(1.44).epsilon(1e-14));
        // An ellipsoid of semi-axes 2, 0.5 and 1.25, turned: 4/3·π·abc.
        VolumeReport e = measure(
            "sphere { center 0 0 0  radius 1  scale 2 0.5 1.25  rotate 0 0 1 20  "
            "translate 1 1 1  material \"m\" }");
        CHECK(std::abs(rel(e.volume, kSphereVolume * 1.25)) <= 1e-5);
        CHECK(glm::length(*e.centroid - Vec3{1, 1, 1}) <= 1e-5);
        CHECK(*e.exact_sum == Approx(kSphereVolume * 1.25).epsilon(1e-14));
        // A union with a half-space renders, but has no finite volume.
        CHECK_THROWS_WITH(measure("union { sphere { center 0 0 0  radius 1 }\n"
                                  "  plane { point 0 0 0  normal 0 1 0 }  material \"m\" }"),
                          Catch::Contains("has no bound strahl can find"));
    }
}

TEST_CASE("volume: central projection with exact weights agrees with parallel", "[volume]") {
    std::string body =
        "sphere { center 0 0 0  radius 1  material \"m\" }\n"
        "cylinder { base 2 0 0  top 2 1.5 0.5  radius 0.5  material \"m\" }";
    VolumeRequest central;
    central.projection = VolumeProjection::central;
    VolumeReport c = measure(body, central);
    VolumeReport p = measure(body);
    double exact = kSphereVolume + kPi * 0.25 * std::sqrt(1.5 * 1.5 + 0.25);
    CHECK(std::abs(rel(c.volume, exact)) <= 1e-5);
    CHECK(std::abs(rel(p.volume, exact)) <= 1e-5);
    CHECK(glm::length(*c.centroid - *p.centroid) <= 1e-4);
}

TEST_CASE("volume: the pyramid formula is biased, and more rays do not help", "[volume]") {
    // A unit sphere filling a 60° view (angular radius 0.9·30°), seen by the scene's camera.
    double beta = 0.9 * 30.0 * kPi / 180.0;
    double distance = 1.0 / std::sin(beta);
    auto text = [&](Vec3 look) {
        return "perspective { eye 0 0 " + std::to_string(-distance) + "  look_at " +
               std::to_string(look.x) + " " + std::to_string(look.y) + " " +
               std::to_string(look.z - distance) +
               "  fov 60 }\nimage { width 256 height 256 }\n"
               "sphere { center 0 0 0  radius 1  material \"m\" }";
    };
    VolumeRequest pyramid;
    pyramid.projection = VolumeProjection::central;
    pyramid.weights = CentralWeights::pyramid;
    pyramid.scene_camera = true;
    pyramid.replicas = 1;
    VolumeRequest exact = pyramid;
    exact.weights = CentralWeights::exact;
    exact.replicas = 4;

    Scene centred = scene_of(text(Vec3{0, 0, distance}));
    pyramid.rays = 256;
    double coarse = rel(measure_volume(centred, pyramid).volume, kSphereVolume);
    pyramid.rays = 1024;
    double fine = rel(measure_volume(centred, pyramid).volume, kSphereVolume);
    // docs/volume.md: +14 % for a centred sphere filling a 60° view.
    CHECK(fine == Approx(0.1406).margin(0.003));
    CHECK(std::abs(fine - coarse) <= 0.002);  // the bias does not shrink with N
    CHECK(std::abs(rel(measure_volume(centred, exact).volume, kSphereVolume)) <= 1e-5);

    // Off centre it grows: a sphere of angular radius 10.71° whose centre is seen at image
    // point (T/2, T/2), 22.2° off the axis: +29.6 %.
    double t = std::tan(30.0 * kPi / 180.0);
    Vec3 c = glm::normalize(Vec3{0.5 * t, 0.5 * t, 1.0}) / std::sin(10.71 * kPi / 180.0);
    Scene turned = scene_of(
        "perspective { eye 0 0 0  look_at 0 0 1  fov 60 }\nimage { width 256 height 256 }\n"
        "sphere { center " +
        std::to_string(c.x) + " " + std::to_string(c.y) + " " + std::to_string(c.z) +
        "  radius 1  material \"m\" }");
    pyramid.rays = 1024;
    CHECK(rel(measure_volume(turned, pyramid).volume, kSphereVolume) ==
          Approx(0.296).margin(0.005));
    CHECK(std::abs(rel(measure_volume(turned, exact).volume, kSphereVolume)) <= 1e-5);
}

TEST_CASE("volume: guard rails", "[volume]") {
    SECTION("a solid not wholly in view") {
        Scene s = scene_of(
            "perspective { eye 0 0 -3  look_at 0 0 0  fov 20 }\n"
            "sphere \"big\" { center 0 0 0  radius 1  material \"m\" }");
        VolumeRequest req;
        req.scene_camera = true;
        req.rays = 64;
        CHECK_THROWS_WITH(measure_volume(s, req),
                          Catch::Contains("'big' is not wholly inside the view"));
    }
    SECTION("the camera inside a solid") {
        Scene s = scene_of(
            "perspective { eye 0 0 0  look_at 0 0 1  fov 60 }\n"
            "sphere \"room\" { center 0 0 0  radius 100  material \"m\" }\n");
        VolumeRequest req;
        req.scene_camera = true;
        req.rays = 64;
        CHECK_THROWS_WITH(measure_volume(s, req), Catch::Contains("the camera is inside 'room'"));
        Scene behind = scene_of(
            "perspective { eye 0 0 0  look_at 0 0 1  fov 60 }\n"
            "sphere \"back\" { center 0 0 -3  radius 0.5  material \"m\" }\n"
            "sphere { center 0 0 4  radius 0.5  material \"m\" }\n");
        CHECK_THROWS_WITH(measure_volume(behind, req), Catch::Contains("'back' lies behind"));
        Scene partly = scene_of(
            "perspective { eye 0 0 0  look_at 0 0 1  fov 60 }\n"
            "sphere \"cut\" { center 0 2 0  radius 0.5  material \"m\" }\n");
        CHECK_THROWS_WITH(measure_volume(partly, req), Catch::Contains("'cut' lies partly behind"));
    }
    SECTION("unbounded solids are refused, planes and open surfaces left out") {
        CHECK_THROWS_WITH(
            measure("cylinder { base 0 0 0  top 0 1 0  radius 1  infinite  material \"m\" }"),
            Catch::Contains("is unbounded"));
        VolumeReport r = measure(
            "plane { point 0 -1 0  normal 0 1 0  material \"m\" }\n"
            "cylinder { base 0 0 0  top 0 1 0  radius 1  open  material \"m\" }\n"
            "sphere { center 0 0 0  radius 1  material \"m\" }");
        CHECK(r.solids == 1);
        REQUIRE(r.notes.size() == 2);
        CHECK_THAT(r.notes[0], Catch::Contains("plane"));
        CHECK_THAT(r.notes[1], Catch::Contains("open cylinder"));
        CHECK_THROWS_WITH(measure("plane { point 0 -1 0  normal 0 1 0  material \"m\" }"),
                          Catch::Contains("nothing to measure"));
    }
}

TEST_CASE("volume: the same numbers for any thread count", "[volume]") {
    std::string body =
        "sphere { center 0 0 0  radius 1  material \"m\" }\n"
        "cone { base 0.5 0 0  base_radius 0.8  top 0.5 2 0  top_radius 0.1  material \"m\" }";
    VolumeRequest req;
    req.rays = 300;
    req.adaptive = true;
    req.threads = 1;
    VolumeReport one = measure(body, req);
    req.threads = 3;
    VolumeReport three = measure(body, req);
    CHECK(one.volume == three.volume);
    CHECK(one.std_error == three.std_error);
    CHECK(*one.centroid == *three.centroid);
    CHECK(one.rays == three.rays);
    CHECK(one.counts.inside == three.counts.inside);
}

TEST_CASE("volume: adaptive refinement casts rays where the surface is", "[volume]") {
    // A cylinder seen along its axis: the thickness jumps from 0 to the full height at the
    // outline, where a lattice converges slowest; refining there pays most.
    std::string body = "cylinder { base 0 0 0  top 0 2 0  radius 1  material \"m\" }";
    VolumeRequest plain;
    plain.direction = Vec3{0, -1, 0};
    plain.replicas = 4;
    plain.rays = 1024;
    VolumeRequest adaptive = plain;
    adaptive.rays = 256;
    adaptive.adaptive = true;
    adaptive.split = 8;
    VolumeReport p = measure(body, plain);
    VolumeReport a = measure(body, adaptive);
    // Only the cells along the outline are refined: about 8 per unit of outline length in
    // cells, far fewer than the 65 536 cells of each of the 4 lattices.
    CHECK(a.refined_cells > 4 * 1000);
    CHECK(a.refined_cells < 4 * 4000);
    CHECK(a.rays < p.rays / 4);
    double exact = 2.0 * kPi;
    CHECK(std::abs(rel(a.volume, exact)) < std::abs(rel(p.volume, exact)));
}

TEST_CASE("volume: several views, and the convergence table", "[volume]") {
    std::string body = "cylinder { base 0 0 0  top 0 1 0  radius 0.5  material \"m\" }";
    VolumeRequest req;
    req.views = 5;
    req.replicas = 1;
    req.rays = 256;
    VolumeReport r = measure(body, req);
    REQUIRE(r.views.size() == 5);
    for (const ViewResult& v : r.views) CHECK(std::abs(rel(v.volume, kPi * 0.25)) <= 1e-3);
    CHECK(r.error_method.find("5 views") != std::string::npos);

    // A sphere looks the same from every view: only the lattices' own shifts tell the views'
    // estimates apart, which the error bar counts as independent.
    VolumeRequest round;
    round.views = 4;
    round.rays = 128;
    VolumeReport s = measure("sphere { center 0 0 0  radius 1  material \"m\" }", round);
    REQUIRE(s.views.size() == 4);
    for (size_t i = 1; i < s.views.size(); ++i) {
        CHECK(s.views[i].volume != s.views[0].volume);
        CHECK(std::abs(rel(s.views[i].volume, 4.0 / 3.0 * kPi)) <= 1e-3);
    }

    VolumeRequest conv;
    conv.rays = 512;
    conv.convergence = true;
    VolumeReport c = measure(body, conv);
    REQUIRE(c.convergence.size() == 6);  // 16, 32, ..., 512
    CHECK(c.convergence.front().n == 16);
    CHECK(c.convergence.back().n == 512);
    CHECK(c.reference_source == "the closed-form volumes");
    // The error falls by orders of magnitude from N = 16 to N = 512.
    double first = std::abs(rel(c.convergence.front().volume, *c.reference));
    double last = std::abs(rel(c.convergence.back().volume, *c.reference));
    CHECK(last < first / 100.0);
}

TEST_CASE("volume: meshes, with the divergence theorem beside the ray cast", "[volume][mesh]") {
    namespace fs = std::filesystem;
    fs::path dir = fs::temp_directory_path() / ("strahl-volume-mesh-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    auto write = [&](const std::string& name, const Mesh& m) {
        std::string path = (dir / name).string();
        write_stl_binary(m, path);
        return path;
    };
    SECTION("two overlapping closed cubes: 1.875, not the divergence theorem's 2, and a warning") {
        Mesh a = make_cube_mesh(Vec3{0.0}, Vec3{1.0});
        Mesh b = make_cube_mesh(Vec3{0.5}, Vec3{1.5});
        for (auto t : b.triangles) {
            for (auto& i : t) i += static_cast<std::int32_t>(a.positions.size());
            a.triangles.push_back(t);
        }
        a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
        VolumeReport r = measure_volume(load_scene(write("two-cubes.stl", a)), VolumeRequest{});
        CHECK(std::abs(r.volume - 1.875) <= 1e-5);
        REQUIRE(r.meshes.size() == 1);
        CHECK(r.meshes[0].divergence_volume == Approx(2.0).epsilon(1e-12));
        CHECK(r.meshes[0].shells == 2);
        bool warned = false;
        for (const std::string& n : r.notes)
            warned = warned || n.find("overlap") != std::string::npos;
        CHECK(warned);
    }
    SECTION("an icosphere: the ray cast matches the polyhedron's exact volume") {
        Mesh ico = make_icosphere(4, 1.0);
        double exact = divergence_volume(ico);
        VolumeReport r = measure_volume(load_scene(write("ico.stl", ico)), VolumeRequest{});
        CHECK(std::abs(r.volume / exact - 1.0) <= 1e-5);
        CHECK(r.open_rays == 0);
        CHECK(r.notes.empty());
        CHECK(r.meshes[0].open_edges == 0);
    }
    SECTION("an open mesh is left out, with its open edges counted") {
        Mesh box = make_cube_mesh(Vec3{0.0}, Vec3{1.0});
        box.triangles.resize(10);  // one face gone
        // Alone, there is nothing to measure, and the refusal says why.
        CHECK_THROWS_WITH(measure_volume(load_scene(write("open.stl", box)), VolumeRequest{}),
                          Catch::Contains("nothing to measure") &&
                              Catch::Contains("4 edges belong to one triangle only"));
        // Beside a sphere, the sphere is measured and the mesh named as left out.
        std::string scene = (dir / "beside.scene").string();
        std::ofstream(scene) << "mesh \"open\" { file \"open.stl\" }\n"
                                "sphere { center 5 0 0  radius 1 }\n";
        VolumeReport r = measure_volume(load_scene(scene, nullptr, false), VolumeRequest{});
        CHECK(r.solids == 1);
        CHECK(std::abs(r.volume / (4.0 / 3.0 * kPi) - 1.0) < 1e-5);
        CHECK(r.open_rays == 0);
        REQUIRE(r.left_out.size() == 1);
        CHECK(r.left_out[0].open_edges == 4);
        CHECK(r.left_out[0].surfaces == 10);
        CHECK(r.left_out[0].loc.line == 1);
        REQUIRE(r.meshes.size() == 1);
        CHECK(r.meshes[0].open_edges == 4);
    }
    SECTION("a mesh in a native scene, moved and scaled") {
        write("cube.stl", make_cube_mesh(Vec3{0.0}, Vec3{1.0}));
        std::string scene = (dir / "placed.scene").string();
        std::ofstream(scene) << "material \"m\" { color 1 1 1 }\n"
                                "mesh \"brick\" { file \"cube.stl\"  scale 2 1 0.5  rotate 0 1 0 30"
                                "  translate 5 0 0  material \"m\" }\n";
        Scene s = load_scene(scene, nullptr, false);
        REQUIRE(s.primitives.size() == 1);
        CHECK(std::holds_alternative<TriangleMesh>(s.primitives[0].shape));
        CHECK(s.primitives[0].name == "brick");
        VolumeReport r = measure_volume(s, VolumeRequest{});
        CHECK(std::abs(r.volume - 1.0) <= 1e-5);
        CHECK(std::abs(r.centroid->x -
                       (5.0 + std::cos(kPi / 6) * 1.0 + std::sin(kPi / 6) * 0.25)) <= 1e-4);
    }
    SECTION("a mirrored mesh keeps its outside out") {
        // scale -1 turns counter-clockwise corners clockwise; unmended, every face would face
        // inwards: the divergence theorem gave -1 and the counted volume 0.
        write("cube.stl", make_cube_mesh(Vec3{0.0}, Vec3{1.0}));
        std::string scene = (dir / "mirrored.scene").string();
        std::ofstream(scene) << "material \"m\" { color 1 1 1 }\n"
                                "mesh { file \"cube.stl\"  scale -1 2 1  material \"m\" }\n";
        Scene s = load_scene(scene, nullptr, false);
        VolumeReport r = measure_volume(s, VolumeRequest{});
        CHECK(std::abs(r.volume - 2.0) <= 1e-5);
        REQUIRE(r.meshes.size() == 1);
        CHECK(r.meshes[0].divergence_volume == Approx(2.0).epsilon(1e-12));
        CHECK(r.meshes[0].inconsistent_edges == 0);
        // A ray from outside meets it from outside.
        Ray ray{Vec3{-0.5, 1.0, -5.0}, Vec3{0.0, 0.0, 1.0}};
        auto hit = closest_hit(s, nullptr, ray, Range::forward());
        REQUIRE(hit);
        CHECK(surface_point(s, ray, *hit).front_face);
    }
    fs::remove_all(dir);
}

TEST_CASE("volume: an NFF triangle soup that closes is measured like a mesh (SPD tetra)",
          "[volume][mesh]") {
    // SPD's tetra: a Sierpinski pyramid, closed tetrahedra touching at edges and corners,
    // written as separate `p 3` polygons. Level L has 4^L tetrahedra of edge 2^-L, so their
    // volume is (1/2)^L of the whole one's.
    namespace fs = std::filesystem;
    const Vec3 apex[4] = {Vec3{1, 1, 1}, Vec3{-1, -1, 1}, Vec3{-1, 1, -1}, Vec3{1, -1, -1}};
    std::vector<std::array<Vec3, 4>> tets{{apex[0], apex[1], apex[2], apex[3]}};
    const int levels = 3;
    for (int l = 0; l < levels; ++l) {
        std::vector<std::array<Vec3, 4>> finer;
        for (const auto& t : tets)
            for (int k = 0; k < 4; ++k) {
                std::array<Vec3, 4> s;
                for (int j = 0; j < 4; ++j) s[static_cast<size_t>(j)] = 0.5 * (t[k] + t[j]);
                finer.push_back(s);
            }
        tets = std::move(finer);
    }
    std::ostringstream nff;
    nff.precision(17);
    nff << "v\nfrom 0 0 -8\nat 0 0 0\nup 0 1 0\nangle 30\nhither 1\nresolution 64 64\n"
           "b 0 0 0\nl 5 5 -5\nf 1 0 0 1 0 0 0 0\n";
    for (const auto& t : tets)
        for (int skip = 0; skip < 4; ++skip) {
            // The face without vertex `skip`, wound counter-clockwise seen from outside.
            std::vector<Vec3> f;
            for (int j = 0; j < 4; ++j)
                if (j != skip) f.push_back(t[static_cast<size_t>(j)]);
            Vec3 out = f[0] - t[static_cast<size_t>(skip)];
            if (glm::dot(glm::cross(f[1] - f[0], f[2] - f[0]), out) < 0.0) std::swap(f[1], f[2]);
            nff << "p 3\n";
            for (const Vec3& v : f) nff << v.x << ' ' << v.y << ' ' << v.z << '\n';
        }
    fs::path path =
        fs::temp_directory_path() / ("strahl-tetra-" + std::to_string(::getpid()) + ".nff");
    std::ofstream(path) << nff.str();
    Scene scene = load_scene(path.string());
    fs::remove(path);
    REQUIRE(scene.primitives.size() == 4 * tets.size());
    const double whole = 8.0 / 3.0;  // the regular tetrahedron on alternate corners of [-1, 1]^3
    const double exact = whole * std::pow(0.5, levels);
    VolumeRequest req;
    req.rays = 512;
    VolumeReport r = measure_volume(scene, req);
    INFO("volume " << r.volume << " exact " << exact);
    CHECK(std::abs(r.volume - exact) <= 1e-5 * exact);
    CHECK(r.open_rays == 0);
    // Touching at edges and corners is no overlap: the union is the winding integral.
    CHECK(std::abs(r.signed_volume - r.volume) <= 1e-9 * exact);
}

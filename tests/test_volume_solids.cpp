// What volume mode measures, and what it says it left out: closed shells only (bare surfaces
// joined by their edges, meshes shell by shell, inside-out shells turned, cavities kept), a
// window for each group of solids, empty and bounded intersections, and the scene camera's
// view checked solid by solid.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/diag.h"
#include "encode_mesh.h"
#include "generate_mesh.h"
#include "intersect/segments.h"
#include "scene/load.h"
#include "volume/measure.h"

using namespace strahl;

namespace {

Scene scene_of(const std::string& text) {
    return load_scene_from_string(text, "test.scene", nullptr, false);
}

VolumeReport measure(const std::string& text, VolumeRequest req = {}) {
    if (req.rays == VolumeRequest{}.rays) req.rays = 256;
    return measure_volume(scene_of(text), req);
}

/// Within `bars` error bars of the exact volume, and the bar itself not zero.
bool within(const VolumeReport& r, double exact, double bars = 4.0) {
    return r.std_error > 0.0 && std::abs(r.volume - exact) <= bars * r.std_error;
}

bool any_note(const VolumeReport& r, const std::string& text) {
    for (const std::string& n : r.notes)
        if (n.find(text) != std::string::npos) return true;
    return false;
}

const double kBall = 4.0 / 3.0 * kPi;

/// A regular tetrahedron's four faces as triangle statements, wound outwards (or all inwards).
std::string tetra(bool inwards, const std::string& turn_one = "") {
    const char* v[4] = {"1 1 1", "1 -1 -1", "-1 1 -1", "-1 -1 1"};
    // Faces opposite each corner, counter-clockwise seen from outside.
    const int f[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};
    std::string out;
    for (int k = 0; k < 4; ++k) {
        bool flip = inwards != (turn_one == std::to_string(k));
        int b = flip ? f[k][2] : f[k][1], c = flip ? f[k][1] : f[k][2];
        out += std::string("triangle { a ") + v[f[k][0]] + "  b " + v[b] + "  c " + v[c] + " }\n";
    }
    return out;
}
const double kTetra = 8.0 / 3.0;  // the cube [-1, 1]³ less its four corner tetrahedra (4/3 each)

/// Both meshes in one, as one file holds them.
Mesh join(Mesh a, const Mesh& b) {
    auto base = static_cast<std::int32_t>(a.positions.size());
    a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
    for (auto t : b.triangles) {
        for (auto& i : t) i += base;
        a.triangles.push_back(t);
    }
    return a;
}

}  // namespace

TEST_CASE("volume solids: a sphere beside any open surface measures the sphere", "[volume]") {
    const std::string ball = "sphere { center 0 0 0  radius 1 }\n";
    for (const std::string& surface :
         {std::string("triangle { a -5 3 -5  b 5 3 -5  c 0 3 5 }\n"),     // above it
          std::string("triangle { a -5 -3 -5  b 0 -3 5  c 5 -3 -5 }\n"),  // below, facing up
          std::string("polygon { vertices -9 -2 -9  9 -2 -9  9 -2 9  -9 -2 9 }\n"),
          std::string("triangle { a -5 0 -5  b 5 0 -5  c 0 0 5 }\n")}) {  // through it
        CAPTURE(surface);
        VolumeReport r = measure(ball + surface);
        CHECK(r.solids == 1);
        CHECK(within(r, kBall));
        REQUIRE(r.left_out.size() == 1);
        CHECK(r.left_out[0].loc.line == 2);
        CHECK(r.left_out[0].surfaces == 1);
        CHECK(r.left_out[0].open_edges > 0);
        CHECK(any_note(r, "do not close a solid") == false);
        CHECK(any_note(r, "does not close a solid"));
    }
}

TEST_CASE("volume solids: lone triangles that close a shell are a solid, wound outwards",
          "[volume]") {
    VolumeReport r = measure(tetra(false));
    CHECK(r.solids == 1);
    CHECK(r.left_out.empty());
    CHECK(within(r, kTetra));
    CHECK(r.notes.empty());
    SECTION("inside out: measured the right way round, and said so") {
        VolumeReport in = measure(tetra(true));
        CHECK(within(in, kTetra));
        CHECK(any_note(in, "inside out"));
        CHECK(in.signed_volume == Approx(in.volume));
    }
    SECTION("one face the wrong way: turned to match its neighbours") {
        VolumeReport one = measure(tetra(false, "2"));
        CHECK(within(one, kTetra));
        CHECK(any_note(one, "1 of its triangles faced the other way"));
    }
    SECTION("one face missing: left out, at its first surface, with the open edges") {
        std::string three = tetra(false);
        three = three.substr(0, three.rfind("triangle"));
        three += "sphere { center 5 0 0  radius 1 }\n";
        VolumeReport open = measure(three);
        CHECK(open.solids == 1);
        CHECK(within(open, kBall));
        REQUIRE(open.left_out.size() == 1);
        CHECK(open.left_out[0].surfaces == 3);
        CHECK(open.left_out[0].open_edges == 3);
        CHECK(open.left_out[0].loc.line == 1);
        CHECK_THAT(open.left_out[0].what, Catch::StartsWith("3 surfaces (the first, the triangle"));
    }
    SECTION("nothing closed at all: refused, with why") {
        CHECK_THROWS_WITH(
            measure("triangle { a 0 0 0  b 1 0 0  c 0 1 0 }\n"),
            Catch::Contains("nothing to measure") && Catch::Contains("does not close a solid"));
    }
}

TEST_CASE("volume solids: meshes shell by shell, cavities kept, inside-out shells turned",
          "[volume][mesh]") {
    namespace fs = std::filesystem;
    fs::path dir =
        fs::temp_directory_path() / ("strahl-volume-solids-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    auto write = [&](const std::string& name, Mesh m) {
        write_stl_binary(m, (dir / name).string());
        return (dir / name).string();
    };
    auto inward = [](Mesh m) {
        for (auto& t : m.triangles) std::swap(t[1], t[2]);
        return m;
    };
    const Mesh outer = make_cube_mesh(Vec3{0.0}, Vec3{2.0});
    const Mesh inner = make_cube_mesh(Vec3{0.5}, Vec3{1.5});
    SECTION("a closed mesh wound inwards") {
        VolumeReport r = measure_volume(load_scene(write("in.stl", inward(outer))), {});
        CHECK(std::abs(r.volume - 8.0) < 1e-5);
        CHECK(any_note(r, "inside out"));
        REQUIRE(r.meshes.size() == 1);
        // Its divergence theorem is that of what was measured, beside its own ray cast.
        CHECK(r.meshes[0].divergence_volume == Approx(8.0));
        REQUIRE(r.meshes[0].ray_cast);
        CHECK(*r.meshes[0].ray_cast == Approx(r.volume));
        CHECK_FALSE(any_note(r, "overlap"));
    }
    SECTION("a mesh beside a sphere: compared with its own ray cast, not the scene's") {
        write("cube.stl", outer);
        std::string scene = (dir / "beside.scene").string();
        std::ofstream(scene) << "mesh { file \"cube.stl\" }\nsphere { center 9 0 0  radius 1 }\n";
        VolumeReport r = measure_volume(load_scene(scene, nullptr, false), {});
        REQUIRE(r.meshes.size() == 1);
        REQUIRE(r.meshes[0].ray_cast);
        CHECK(std::abs(*r.meshes[0].ray_cast - 8.0) < 1e-4);
        CHECK(std::abs(r.volume - 8.0 - kBall) < 1e-4);
    }
    SECTION("a hollow cube: the inner wall wound inwards is a cavity, not inside out") {
        VolumeReport r =
            measure_volume(load_scene(write("hollow.stl", join(outer, inward(inner)))), {});
        CHECK(std::abs(r.volume - 7.0) < 1e-5);
        CHECK(r.notes.empty());
        CHECK(r.meshes[0].divergence_volume == Approx(7.0));
    }
    SECTION("the hollow cube turned inside out as a whole: both walls turned") {
        VolumeReport r =
            measure_volume(load_scene(write("out.stl", join(inward(outer), inner))), {});
        CHECK(std::abs(r.volume - 7.0) < 1e-5);
        CHECK(any_note(r, "it is inside out"));
    }
    SECTION("a closed shell and an open one: the closed one measured") {
        Mesh open = make_cube_mesh(Vec3{5.0}, Vec3{6.0});
        open.triangles.resize(10);
        VolumeReport r = measure_volume(load_scene(write("half.stl", join(outer, open))), {});
        CHECK(std::abs(r.volume - 8.0) < 1e-5);
        REQUIRE(r.left_out.size() == 1);
        CHECK_THAT(r.left_out[0].what, Catch::StartsWith("1 of the 2 shells of mesh"));
        CHECK(r.left_out[0].open_edges == 4);
        CHECK(r.meshes[0].divergence_volume == Approx(8.0));
    }
    fs::remove_all(dir);
}

TEST_CASE("volume solids: intersections that are empty or bounded by their parts", "[volume]") {
    SECTION("two balls 2.1 apart, intersected: empty, volume 0, without a ray") {
        VolumeReport r = measure(
            "intersection { sphere { center 0 0 0 radius 1 } sphere { center 2.1 0 0 radius 1 } "
            "}\n");
        CHECK(r.volume == 0.0);
        CHECK(r.rays == 0);
        CHECK(any_note(r, "is empty"));
    }
    SECTION("the Steinmetz solids of two and three infinite cylinders") {
        const std::string x = "cylinder { base 0 0 0  top 1 0 0  radius 1  infinite }\n";
        const std::string y = "cylinder { base 0 0 0  top 0 1 0  radius 1  infinite }\n";
        const std::string z = "cylinder { base 0 0 0  top 0 0 1  radius 1  infinite }\n";
        CHECK(within(measure("intersection {\n" + x + y + "}\n"), 16.0 / 3.0));
        CHECK(
            within(measure("intersection {\n" + x + y + z + "}\n"), 8.0 * (2.0 - std::sqrt(2.0))));
        // Moved and turned along the axes, their boxes follow.
        CHECK(within(measure("intersection {\n" + x + y + " translate 3 0 0  rotate 0 0 1 90 }\n"),
                     16.0 / 3.0));
    }
    SECTION("an infinite cylinder between two planes across it is a capped cylinder") {
        VolumeReport r = measure(
            "intersection { cylinder { base 0 0 0  top 0 1 0  radius 1  infinite }\n"
            "  plane { point 0 1 0  normal 0 1 0 }  plane { point 0 -1 0  normal 0 -1 0 } }\n");
        CHECK(within(r, 2.0 * kPi));
    }
    SECTION("unbounded alone, or along no axis: refused at its statement") {
        CHECK_THROWS_WITH(measure("\ncylinder { base 0 0 0  top 0 1 0  radius 1  infinite }\n"),
                          Catch::StartsWith("the cylinder at test.scene:2:1 is unbounded"));
        // Bounded, but not by their parts' boxes (a Steinmetz solid turned off the axes, a
        // tetrahedron of four planes): refused without calling them infinite.
        for (const char* scene :
             {"intersection { cylinder { base 0 0 0  top 1 1 0  radius 1  infinite }\n"
              "  cylinder { base 0 0 0  top 1 -1 0  radius 1  infinite } }\n",
              "intersection { plane { point 0 0 0  normal -1 -1 -1 }  plane { point 1 0 0  normal "
              "1 0 0 }\n  plane { point 0 1 0  normal 0 1 0 }  plane { point 0 0 1  normal 0 0 1 "
              "} }\n"}) {
            CAPTURE(scene);
            CHECK_THROWS_WITH(measure(scene), Catch::Contains("has no bound strahl can find") &&
                                                  !Catch::Contains("infinite,") &&
                                                  !Catch::Contains("is unbounded"));
        }
    }
}

TEST_CASE("volume solids: a window for each group of solids whose boxes overlap", "[volume]") {
    SECTION("two unit balls 1e5 apart") {
        VolumeReport r =
            measure("sphere { center 0 0 0  radius 1 }\nsphere { center 100000 0 0  radius 1 }\n");
        CHECK(within(r, 2.0 * kBall));
        REQUIRE(r.groups.size() == 2);
        for (const GroupResult& g : r.groups)
            CHECK(std::abs(g.volume - kBall) <= 4.0 * g.std_error);
    }
    SECTION("a small ball far from a large one still gets its share of rays") {
        VolumeRequest req;
        req.rays = 128;
        VolumeReport r = measure(
            "sphere { center 0 0 0  radius 10 }\nsphere { center 1000 0 0  radius 0.01 }\n", req);
        REQUIRE(r.groups.size() == 2);
        CHECK(r.groups[0].rays == 128);
        CHECK(r.groups[1].rays == kMinWindowRays);
        CHECK(r.groups[1].volume > 0.0);
        CHECK(r.warnings.empty());
    }
    SECTION("a row of balls seen end on, each in its window") {
        std::string row;
        for (int i = 0; i < 200; ++i)
            row += "sphere { center 0 0 " + std::to_string(2.5 * i) + "  radius 1 }\n";
        VolumeRequest req;
        req.direction = Vec3{0, 0, 1};
        VolumeReport r = measure(row, req);
        CHECK(r.groups.size() == 200);
        CHECK(within(r, 200 * kBall, 3.0));
    }
    SECTION("a solid few rays cross is warned about, and one no ray crosses too") {
        VolumeRequest req;
        req.rays = 64;
        VolumeReport r = measure(
            "box { min -1 -1 -1  max 1 1 1 }\nsphere { center 1 1 1  radius 0.001 }\n", req);
        REQUIRE(r.groups.size() == 1);
        REQUIRE(r.warnings.size() == 1);
        CHECK_THAT(r.warnings[0], Catch::Contains("1 solid was crossed by fewer than 10 rays") &&
                                      Catch::Contains("it is missing from the estimate"));
    }
}

TEST_CASE("volume solids: the scene camera's view holds each solid wholly, or is refused",
          "[volume]") {
    VolumeRequest req;
    req.scene_camera = true;
    req.rays = 128;
    const std::string camera = "perspective { eye 0 0 -10  look_at 0 0 0  fov 40 }\n";
    SECTION("a ball outside the view, alone or beside one in it") {
        for (const std::string& others :
             {std::string(), std::string("sphere { center 0 0 0  radius 1 }\n")}) {
            CHECK_THROWS_WITH(
                measure(camera + others + "sphere \"away\" { center 10 0 0  radius 1 }\n", req),
                Catch::Contains("'away' is not wholly inside the view"));
        }
    }
    SECTION("a torus outside: its box does not tell, no ray meets it") {
        CHECK_THROWS_WITH(measure(camera + "sphere { center 0 0 0  radius 1 }\n"
                                           "torus \"ring\" { center 0 12 0  major 1  minor 0.2 }\n",
                                  req),
                          Catch::Contains("'ring' is not in the view") ||
                              Catch::Contains("'ring' is not wholly inside"));
    }
    SECTION("a union reaching out of the view by a thin spike: its support tells") {
        CHECK_THROWS_WITH(
            measure("perspective { eye 0 0 -5  look_at 0 0 0  fov 40 }\n"
                    "union { sphere { center 0 0 0  radius 1 }\n"
                    "  cylinder { base 0 0 0  top 66430 74746 6949  radius 0.0001 } }\n",
                    req),
            Catch::Contains("the union at test.scene:2:1 is not wholly inside the view"));
    }
    SECTION("a box face on through a telephoto lens: the lattice turned in the image too") {
        // With the image's rows along the box's edges, every shifted lattice met the same
        // number of rays: 1.00008805 +- 8.5e-16.
        VolumeReport r = measure(
            "perspective { eye 0 0 -3000  look_at 0 0 0  fov 0.0345952 }\n"
            "box { min -0.5 -0.5 -0.5  max 0.5 0.5 0.5 }\n",
            req);
        CHECK(within(r, 1.0));
        CHECK(r.std_error > 1e-9);
    }
    SECTION("an orthographic camera: its plane must not cut a solid, nor one lie behind") {
        const std::string ortho = "orthographic { eye 0 0 0  look_at 0 0 1  width 10 }\n";
        CHECK_THROWS_WITH(measure(ortho + "sphere \"cut\" { center 0 0 0  radius 1 }\n", req),
                          Catch::Contains("'cut' lies partly behind the camera's plane"));
        CHECK_THROWS_WITH(measure(ortho + "sphere \"back\" { center 0 0 -5  radius 1 }\n"
                                          "sphere { center 0 0 5  radius 1 }\n",
                                  req),
                          Catch::Contains("'back' lies behind the camera's plane"));
        VolumeReport r = measure(ortho + "sphere { center 1 0 5  radius 1 }\n", req);
        CHECK(r.projection == VolumeProjection::parallel);
        CHECK(within(r, kBall));
    }
    SECTION("--views K: K camera positions around its look_at, averaged") {
        req.views = 5;
        VolumeReport r = measure(camera + "box { min -1 -1 -1  max 1 0.5 2 }\n", req);
        REQUIRE(r.views.size() == 5);
        CHECK(within(r, 2 * 1.5 * 3));
        for (std::size_t i = 1; i < r.views.size(); ++i)
            CHECK(glm::length(r.views[i].direction - r.views[0].direction) > 0.1);
    }
}

TEST_CASE("volume solids: seen along an axis, the rotated lattice keeps a box exact", "[volume]") {
    // Rows parallel to the box's edges stall near 1e-3 (the lattice not turned: 5e-4 at N = 1024);
    // the rotated lattice is 1e-5 off at N = 512.
    VolumeRequest req;
    req.direction = Vec3{0, 0, 1};
    req.rays = 512;
    VolumeReport r = measure("box { min 0 0 0  max 2 1 0.5 }\n", req);
    CHECK(std::abs(r.volume - 1.0) < 5e-5);
    CHECK(within(r, 1.0));
}

TEST_CASE("volume solids: only a positive winding is inside", "[volume]") {
    // Leaving a shell wound inwards before entering it: winding -1 between, which is outside.
    CrossingList c = {Crossing{1.0, CrossingKind::exit, Part::surface, -1, 0},
                      Crossing{2.0, CrossingKind::enter, Part::surface, -1, 0}};
    LineSegments line;
    inside_segments(c, InsideRule::winding, {false}, line);
    CHECK(line.inside.empty());
    REQUIRE(line.windings.size() == 1);
    CHECK(line.windings[0].winding == -1);
    CHECK_FALSE(line.open_end);
}

TEST_CASE("volume solids: SPD's balls and mount measure their spheres, not their floors",
          "[volume][nff]") {
    const std::string spd = std::string(STRAHL_SOURCE_DIR) + "/scenes/spd/";
    // The sum of balls-s4's 7381 closed forms; the floor polygon is left out with a note.
    VolumeReport balls = measure_volume(load_scene(spd + "balls-s4.nff"), {});
    CHECK(std::abs(balls.volume - 0.78216720239) < 1e-5);
    CHECK(balls.solids == 7381);
    REQUIRE(balls.left_out.size() == 1);
    CHECK_THAT(balls.left_out[0].what, Catch::StartsWith("the polygon at"));
    CHECK(balls.warnings.empty());
    // mount: a fractal mountain of open triangles, and four glass spheres.
    VolumeRequest req;
    req.rays = 512;
    VolumeReport mount = measure_volume(load_scene(spd + "mount.nff"), req);
    CHECK(mount.solids == 4);
    CHECK(within(mount, *mount.exact_sum));
    REQUIRE(mount.left_out.size() == 1);
    CHECK(mount.left_out[0].surfaces == 512);
}

TEST_CASE("volume solids: faces that lie on one another are each crossed", "[volume][mesh]") {
    namespace fs = std::filesystem;
    fs::path dir =
        fs::temp_directory_path() / ("strahl-volume-faces-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    auto write = [&](const std::string& name, const Mesh& m) {
        write_stl_binary(m, (dir / name).string());
        return (dir / name).string();
    };
    const Mesh cube = make_cube_mesh(Vec3{0.0}, Vec3{1.0});
    const Mesh half = make_cube_mesh(Vec3{0.0}, Vec3{1.0, 1.0, 0.5});  // on the cube's floor
    for (Vec3 dir_ : {default_view_direction(), Vec3{0, 0, 1}, Vec3{0, 0, -1}}) {
        CAPTURE(dir_.x, dir_.y, dir_.z);
        VolumeRequest req;
        req.direction = dir_;
        req.rays = 256;
        // Two shells sharing the floor, in one file: entered twice there, the union is the cube
        // (it measured 0.70, and 0.5 seen along z).
        VolumeReport two = measure_volume(load_scene(write("two.stl", join(cube, half))), req);
        CHECK(within(two, 1.0));
        CHECK(any_note(two, "overlap"));
        // A face doubled with both windings on the floor: a sheet with no inside (0.66, or 0).
        Mesh sheet = make_cube_mesh(Vec3{0.0}, Vec3{1.0});
        Mesh doubled = sheet;
        for (int k = 0; k < 2; ++k) {  // the floor's two triangles, once each way
            std::array<std::int32_t, 3> t = sheet.triangles[static_cast<std::size_t>(k)];
            doubled.triangles.push_back(t);
            std::swap(t[1], t[2]);
            doubled.triangles.push_back(t);
        }
        VolumeReport d = measure_volume(load_scene(write("doubled.stl", doubled)), req);
        CHECK(within(d, 1.0));
        CHECK(d.open_rays == 0);
    }
    SECTION("two copies of one mesh: the union once, parity none") {
        VolumeReport once = measure_volume(load_scene(write("twice.stl", join(cube, cube))), {});
        CHECK(within(once, 1.0));
        VolumeRequest parity;
        parity.rule = InsideRule::parity;
        VolumeReport none =
            measure_volume(load_scene(write("twice.stl", join(cube, cube))), parity);
        CHECK(std::abs(none.volume) < 1e-9);
    }
    fs::remove_all(dir);
}

TEST_CASE("volume solids: what the error bar cannot see is warned about", "[volume]") {
    auto warned = [](const VolumeReport& r, const std::string& text) {
        for (const std::string& w : r.warnings)
            if (w.find(text) != std::string::npos) return true;
        return false;
    };
    SECTION("a needle of a union seen end on") {
        VolumeRequest req;
        req.direction = Vec3{0, 0, 1};
        VolumeReport r = measure(
            "union { sphere { center 0 0 0  radius 1 }\n"
            "  cylinder { base 1.5 0 0  top 1.5 0 1000  radius 5e-4 } }\n",
            req);
        CHECK(warned(r, "the cylinder that is part 2 of the union at test.scene:1:1"));
        // Seen from the side, it is crossed by many rays: no warning.
        CHECK_FALSE(warned(measure("union { sphere { center 0 0 0  radius 1 }\n"
                                   "  cylinder { base 1.5 0 0  top 1.5 0 3  radius 0.2 } }\n"),
                           "so thin"));
    }
    SECTION("a disc of a union seen edge on, tilted across the window's axes") {
        // Its outline is a thin strip along the window's diagonal, whose axis-parallel box
        // holds thousands of cells: the smallest rectangle round it holds less than one.
        VolumeRequest req;
        req.direction = Vec3{1, 0, 0};
        const char* scene =
            "union { sphere { center 0 0 0  radius 1 }\n"
            "  cylinder { base 0 0 0  top 0 0 1e-6  radius 2  rotate 1 0 0 45  "
            "translate 0 3.2 0 } }\n";
        CHECK(warned(measure(scene, req), "the cylinder that is part 2 of the union"));
        // A disc of some thickness, tilted the same way, is crossed by many rays.
        CHECK_FALSE(warned(measure("union { sphere { center 0 0 0  radius 1 }\n"
                                   "  cylinder { base 0 0 0  top 0 0 0.2  radius 2  "
                                   "rotate 1 0 0 45  translate 0 3.2 0 } }\n",
                                   req),
                           "so thin"));
    }
    SECTION("a box far from the origin for its size") {
        VolumeRequest req;
        req.direction = Vec3{0, 0, 1};
        VolumeReport r = measure("box { min 100000000000 0 0  max 100000000001 1 1 }\n", req);
        CHECK(warned(r, "lies 1e+11 from the origin"));
        // Farther still, rounding puts it on the fitted window's border: refused, saying so.
        CHECK_THROWS_WITH(measure("sphere { center 1e12 0 0  radius 1e-3 }\n"),
                          Catch::Contains("only rounding puts it on the border") &&
                              Catch::Contains("lies 1e+12 from the origin"));
        CHECK(measure("box { min 0 0 0  max 1 1 1 }\n", req).warnings.empty());
    }
    SECTION("one lattice, or two") {
        VolumeRequest one;
        one.replicas = 1;
        CHECK(
            warned(measure("sphere { center 0 0 0  radius 1 }\n", one), "one lattice is a guide"));
        VolumeRequest two;
        two.replicas = 2;
        CHECK(warned(measure("sphere { center 0 0 0  radius 1 }\n", two), "only two estimates"));
        CHECK(measure("sphere { center 0 0 0  radius 1 }\n").warnings.empty());
    }
}

// The NFF reader: viewpoint, background, lights (SPD's intensity rule), `f` materials, every
// entity kind, comments, golden diagnostics for malformed files (tests/data/bad-nff), and the
// primitive counts of the SPD scenes in scenes/spd; a file without `v` where no camera is needed.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "golden_diagnostics.h"
#include "scene/load.h"
#include "scene/nff_reader.h"

using namespace strahl;
using Catch::Matchers::WithinAbs;
namespace fs = std::filesystem;

namespace {

constexpr double kExact = 1e-12;  // answers that are exact up to a few roundings

// A viewpoint in SPD's layout, one keyword per line.
const std::string kView =
    "v\n"
    "from 2.1 1.3 1.7\n"
    "at 0 0 0\n"
    "up 0 0 1\n"
    "angle 45\n"
    "hither 0.01\n"
    "resolution 320 200\n";

Scene read(const std::string& text, std::vector<std::string>* warnings = nullptr) {
    return read_nff(text, "t.nff", warnings);
}

std::string read_error(const std::string& text) {
    try {
        read(text);
    } catch (const InputError& e) {
        return e.diagnostic();
    }
    return "no error";
}

template <class T>
int count_of(const Scene& s) {
    return static_cast<int>(
        std::count_if(s.primitives.begin(), s.primitives.end(),
                      [](const auto& p) { return std::holds_alternative<T>(p.shape); }));
}

const Material& material_of(const Scene& s, size_t prim) {
    return s.materials[static_cast<size_t>(s.primitives[prim].material)];
}

double distance(const Vec3& a, const Vec3& b) {
    return glm::length(a - b);
}

fs::path spd_scene(const char* name) {
    return fs::path(STRAHL_SOURCE_DIR) / "scenes" / "spd" / name;
}

}  // namespace

TEST_CASE("nff: the viewpoint sets the camera and the image size", "[nff]") {
    Scene s = read(kView);
    CHECK(s.source == "t.nff");
    CHECK(s.camera.projection == Projection::perspective);
    CHECK(s.camera.eye == Vec3{2.1, 1.3, 1.7});
    CHECK(s.camera.look_at == Vec3{0.0});
    CHECK(s.camera.up == Vec3{0.0, 0.0, 1.0});
    // NFF's angle is the full field of view, used as is; hither is ignored.
    CHECK(s.camera.fov == 45.0);
    CHECK(s.image.width == 320);
    CHECK(s.image.height == 200);
    // SPD's rules: one ray per pixel sample, depth 5 counting the eye ray, no cutoff.
    CHECK(s.image.samples == 1);
    CHECK(s.image.max_depth == 5);
    CHECK(s.image.cutoff == 0.0);
    CHECK(s.image.background == Color{0.0});  // black unless `b` says otherwise
    CHECK(s.primitives.empty());
    CHECK(s.lights.empty());

    SECTION("the keywords may share lines: NFF is read by tokens") {
        Scene one_line =
            read("v from 2.1 1.3 1.7 at 0 0 0 up 0 0 1 angle 45 hither 0.01 resolution 320 200");
        CHECK(one_line.camera.eye == s.camera.eye);
        CHECK(one_line.camera.fov == s.camera.fov);
        CHECK(one_line.image.width == 320);
    }
}

TEST_CASE("nff: background, before or after the viewpoint", "[nff]") {
    Scene before = read("b 0.078 0.361 0.753\n" + kView);
    CHECK(before.image.background == Color{0.078, 0.361, 0.753});
    Scene after = read(kView + "b 0.5 0.25 1\n");
    CHECK(after.image.background == Color{0.5, 0.25, 1.0});
}

TEST_CASE("nff: lights with and without colour, at SPD's intensity", "[nff]") {
    Scene s = read(kView +
                   "l 4 3 2\n"
                   "l 1 -4 4 0.5 0.25 1\n"
                   "l -3 1 5\n"
                   "s 0 0 0 1\n");
    REQUIRE(s.lights.size() == 3);
    CHECK(s.lights[0].kind == LightKind::point);
    CHECK(s.lights[0].position == Vec3{4.0, 3.0, 2.0});
    CHECK(s.lights[0].color == Color{1.0});  // no colour given: white
    CHECK(s.lights[1].position == Vec3{1.0, -4.0, 4.0});
    CHECK(s.lights[1].color == Color{0.5, 0.25, 1.0});
    CHECK(s.lights[2].color == Color{1.0});
    CHECK(s.lights[1].loc.line == 9);
    // sqrt(n) / (2 n) for every light and for the ambient term: sqrt(3)/6 for three.
    const double expected = std::sqrt(3.0) / 6.0;
    for (const Light& l : s.lights) CHECK_THAT(l.intensity, WithinAbs(expected, kExact));
    CHECK_THAT(s.ambient.r, WithinAbs(expected, kExact));
    CHECK(s.ambient.g == s.ambient.r);
    CHECK(s.ambient.b == s.ambient.r);
    CHECK(count_of<Sphere>(s) == 1);

    SECTION("one light gets 1/2, four get 1/4") {
        Scene one = read(kView + "l 0 0 9\n");
        REQUIRE(one.lights.size() == 1);
        CHECK_THAT(one.lights[0].intensity, WithinAbs(0.5, kExact));
        CHECK_THAT(one.ambient.r, WithinAbs(0.5, kExact));
        Scene four = read(kView + "l 0 0 9\nl 1 0 9\nl 0 1 9\nl 1 1 9\n");
        for (const Light& l : four.lights) CHECK_THAT(l.intensity, WithinAbs(0.25, kExact));
        CHECK_THAT(four.ambient.r, WithinAbs(0.25, kExact));
    }
}

TEST_CASE("nff: f maps onto the Whitted material", "[nff]") {
    Scene s = read(kView +
                   "s 9 9 9 1\n"  // before any f: the default material
                   "f 1 0.9 0.7 0.5 0.25 3.0827 0 0\n"
                   "s 0 0 0 1\n"
                   "f 0.2 0.4 0.6 0.1 0.7 100000 0.5 1.33\n"
                   "s 1 0 0 1\n"
                   "s 2 0 0 1\n");
    REQUIRE(s.primitives.size() == 4);
    CHECK(s.primitives[0].material == 0);
    CHECK(s.materials[0].name == "default");
    CHECK(s.materials[0].ambient == 0.1);  // NFF's Ka, below, for it too

    const Material& opaque = material_of(s, 1);
    CHECK(opaque.color == Color{1.0, 0.9, 0.7});
    CHECK(opaque.diffuse == 0.5);    // Kd
    CHECK(opaque.specular == 0.25);  // Ks is the highlight weight ...
    CHECK(opaque.reflect == 0.25);   // ... and the mirror weight
    CHECK(opaque.shininess == 3.0827);
    CHECK(opaque.transparency == 0.0);
    CHECK(opaque.ior == Material{}.ior);  // ior 0 with T = 0 is ignored
    CHECK_FALSE(opaque.fresnel);          // fixed weights, no Fresnel split
    CHECK(opaque.ambient == 0.1);         // NFF has no Ka; SPD's own reader takes 0.1
    CHECK(opaque.loc.line == 9);

    const Material& glass = material_of(s, 2);
    CHECK(glass.color == Color{0.2, 0.4, 0.6});
    CHECK(glass.diffuse == 0.1);
    CHECK(glass.specular == 0.7);
    CHECK(glass.reflect == 0.7);
    CHECK(glass.shininess == 100000.0);
    CHECK(glass.transparency == 0.5);
    CHECK(glass.ior == 1.33);  // T > 0: the ior counts
    CHECK_FALSE(glass.fresnel);
    CHECK(glass.ambient == 0.1);  // whatever Kd and T are
    // An f applies to every object after it, until the next f.
    CHECK(s.primitives[3].material == s.primitives[2].material);
    CHECK(s.primitives[2].material != s.primitives[1].material);
}

TEST_CASE("nff: c on one line (SPD) and on three lines (the spec) read the same", "[nff]") {
    const std::string one_line = "c 0 0 0 0.5 0 0 2 0.5\n";
    const std::string three_lines =
        "c\n"
        "0 0 0 0.5\n"
        "0 0 2 0.5\n";
    for (const std::string& text : {one_line, three_lines}) {
        Scene s = read(kView + text);
        REQUIRE(s.primitives.size() == 1);
        // Equal radii: an open cylinder (NFF's c has no caps).
        const auto* c = std::get_if<Cylinder>(&s.primitives[0].shape);
        REQUIRE(c);
        CHECK(c->kind == CylinderKind::open);
        CHECK(c->base == Vec3{0.0});
        CHECK(c->top == Vec3{0.0, 0.0, 2.0});
        CHECK(c->radius == 0.5);
        CHECK(s.primitives[0].loc.line == 8);
        CHECK(s.primitives[0].loc.col == 1);
    }
    SECTION("unequal radii: an open cone from base to apex") {
        Scene s = read(kView + "c 1 2 3 1.5\n1 2 7 0.25\n");
        REQUIRE(s.primitives.size() == 1);
        const auto* c = std::get_if<Cone>(&s.primitives[0].shape);
        REQUIRE(c);
        CHECK_FALSE(c->capped);
        CHECK(c->base == Vec3{1.0, 2.0, 3.0});
        CHECK(c->top == Vec3{1.0, 2.0, 7.0});
        CHECK(c->base_radius == 1.5);
        CHECK(c->top_radius == 0.25);
        CHECK_THAT(c->height, WithinAbs(4.0, kExact));
        // A pointed cone (apex radius 0) is allowed too.
        Scene tip = read(kView + "c 0 0 0 1 0 0 1 0\n");
        CHECK(count_of<Cone>(tip) == 1);
    }
}

TEST_CASE("nff: spheres", "[nff]") {
    Scene s = read(kView + "s 0.272166 0.272166 0.544331 0.166667\ns -1e-3 2E2 -0 1e-16\n");
    REQUIRE(s.primitives.size() == 2);
    const auto& a = std::get<Sphere>(s.primitives[0].shape);
    CHECK(a.center == Vec3{0.272166, 0.272166, 0.544331});
    CHECK(a.radius == 0.166667);
    const auto& b = std::get<Sphere>(s.primitives[1].shape);  // %g spellings
    CHECK(b.center == Vec3{-1e-3, 200.0, 0.0});
    CHECK(b.radius == 1e-16);
}

TEST_CASE("nff: polygons become triangles or polygons", "[nff]") {
    SECTION("3 vertices: a triangle, in the given order") {
        Scene s = read(kView + "p 3\n0 0 0\n1 0 0\n0 1 0\n");
        REQUIRE(s.primitives.size() == 1);
        const auto& t = std::get<Triangle>(s.primitives[0].shape);
        CHECK(t.v0 == Vec3{0.0});
        CHECK(t.v1 == Vec3{1.0, 0.0, 0.0});
        CHECK(t.v2 == Vec3{0.0, 1.0, 0.0});
        CHECK_FALSE(t.has_normals);
    }
    SECTION("4 vertices: a polygon, normal by the right-hand rule") {
        // SPD's balls backdrop: counter-clockwise seen from +z.
        Scene s = read(kView + "p 4\n12 12 -0.5\n-12 12 -0.5\n-12 -12 -0.5\n12 -12 -0.5\n");
        REQUIRE(s.primitives.size() == 1);
        const auto& p = std::get<Polygon>(s.primitives[0].shape);
        CHECK(p.vertices.size() == 4);
        CHECK(p.normal == Vec3{0.0, 0.0, 1.0});
    }
    SECTION("a concave polygon stays one polygon and keeps its notch") {
        Scene s = read(kView + "p 6\n0 0 0\n3 0 0\n3 1 0\n1 1 0\n1 3 0\n0 3 0\n");
        REQUIRE(s.primitives.size() == 1);
        const auto& p = std::get<Polygon>(s.primitives[0].shape);
        CHECK(p.vertices.size() == 6);
        Ray in_notch{Vec3{2.0, 2.0, 1.0}, Vec3{0.0, 0.0, -1.0}};
        Ray in_arm{Vec3{2.0, 0.5, 1.0}, Vec3{0.0, 0.0, -1.0}};
        CHECK_FALSE(first_hit(p, in_notch, Range::forward()));
        CHECK(first_hit(p, in_arm, Range::forward()));
    }
    SECTION("pp: triangles with unit vertex normals for smooth shading") {
        Scene s = read(kView +
                       "pp 3\n"
                       "0 0 0 0 0 2\n"
                       "1 0 0 1 0 1\n"
                       "0 1 0 0 3 4\n");
        REQUIRE(s.primitives.size() == 1);
        const auto& t = std::get<Triangle>(s.primitives[0].shape);
        CHECK(t.has_normals);
        CHECK(t.n0 == Vec3{0.0, 0.0, 1.0});
        CHECK_THAT(distance(t.n1, Vec3{1.0, 0.0, 1.0} / std::sqrt(2.0)), WithinAbs(0.0, kExact));
        CHECK_THAT(distance(t.n2, Vec3{0.0, 0.6, 0.8}), WithinAbs(0.0, kExact));
        CHECK(t.v1 == Vec3{1.0, 0.0, 0.0});
    }
    SECTION("pp with 4 vertices: a fan of two smooth triangles") {
        Scene s = read(kView +
                       "pp 4\n"
                       "0 0 0 0 0 1\n"
                       "1 0 0 0 0 1\n"
                       "1 1 0 0 1 1\n"
                       "0 1 0 0 0 1\n");
        REQUIRE(count_of<Triangle>(s) == 2);
        const auto& second = std::get<Triangle>(s.primitives[1].shape);
        CHECK(second.v0 == Vec3{0.0});
        CHECK(second.v1 == Vec3{1.0, 1.0, 0.0});
        CHECK(second.v2 == Vec3{0.0, 1.0, 0.0});
        CHECK_THAT(distance(second.n1, glm::normalize(Vec3{0.0, 1.0, 1.0})),
                   WithinAbs(0.0, kExact));
    }
    SECTION("a concave pp keeps its notch, as the same outline as a p does") {
        // A U: fanned from its first corner, the triangles covered the notch between the arms.
        const std::string u =
            "-3 -3 0 0 0 1\n3 -3 0 0 0 1\n3 3 0 0 0 1\n1 3 0 0 0 1\n"
            "1 0 0 0 0 1\n-1 0 0 0 0 1\n-1 3 0 0 0 1\n-3 3 0 0 0 1\n";
        Scene s = read(kView + "pp 8\n" + u);
        REQUIRE(count_of<Triangle>(s) == 6);
        auto hits = [&](double x, double y) {
            Ray down{Vec3{x, y, 10.0}, Vec3{0.0, 0.0, -1.0}};
            for (const Primitive& p : s.primitives)
                if (first_hit(std::get<Triangle>(p.shape), down, Range::forward())) return true;
            return false;
        };
        CHECK_FALSE(hits(0.0, 1.5));  // the notch
        CHECK(hits(0.0, -1.5));       // the base
        CHECK(hits(2.0, 2.0));        // an arm
        CHECK(hits(-2.0, 2.0));
    }
}

TEST_CASE("nff: degenerate polygons are skipped with one warning", "[nff]") {
    std::vector<std::string> warnings;
    Scene s = read(kView +
                       "p 3\n0 0 0\n1 1 1\n2 2 2\n"                     // collinear triangle
                       "pp 3\n0 0 0 0 0 1\n0 0 0 0 0 1\n1 0 0 0 0 1\n"  // repeated vertex
                       "p 4\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n"              // collinear quad
                       "p 3\n0 0 0\n1 0 0\n0 1 0\n",                    // a good one
                   &warnings);
    REQUIRE(s.primitives.size() == 1);
    CHECK(std::holds_alternative<Triangle>(s.primitives[0].shape));
    REQUIRE(warnings.size() == 1);
    // Positioned at the first one skipped (line 8, after the 7 lines of the viewpoint).
    CHECK(warnings[0] ==
          "t.nff:8:1: warning: skipped 3 degenerate polygons of zero area, the first here");

    SECTION("one skipped: singular, and no warning list is fine") {
        std::vector<std::string> w;
        read(kView + "p 3\n0 0 0\n1 1 1\n2 2 2\n", &w);
        REQUIRE(w.size() == 1);
        CHECK(w[0] == "t.nff:8:1: warning: skipped 1 degenerate polygon of zero area");
        CHECK_NOTHROW(read(kView + "p 3\n0 0 0\n1 1 1\n2 2 2\n"));
    }
    SECTION("a patch counts once, and one of zero area may have zero normals") {
        // SPD skips what has no area before it looks at the normals.
        std::vector<std::string> w;
        Scene one = read(kView +
                             "pp 4\n0 0 0 0 0 1\n1 0 0 0 0 1\n2 0 0 0 0 1\n3 0 0 0 0 1\n"
                             "pp 3\n0 0 0 0 0 0\n0 0 0 0 0 0\n1 0 0 0 0 1\n"
                             "pp 4\n0 0 0 0 0 1\n1 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n",
                         &w);
        REQUIRE(w.size() == 1);
        CHECK(w[0] ==
              "t.nff:8:1: warning: skipped 2 degenerate polygons of zero area, the first "
              "here");
        // The third has an area: its sliver at the repeated corner is left out, not counted.
        CHECK(count_of<Triangle>(one) == 1);
        // With an area, a zero normal is an error, at the normal.
        CHECK(read_error(kView + "pp 3\n0 0 0 0 0 0\n1 0 0 0 0 1\n0 1 0 0 0 1\n") ==
              "t.nff:9:7: error: vertex normal is zero");
    }
    SECTION("no degenerate polygon, no warning") {
        std::vector<std::string> w;
        read(kView + "p 3\n0 0 0\n1 0 0\n0 1 0\n", &w);
        CHECK(w.empty());
    }
}

TEST_CASE("nff: comments run to the end of the line", "[nff]") {
    Scene s = read("# a scene\n" + kView +
                   "s 0 0 0 1 # the first sphere; s 5 5 5 5 is not read\n"
                   "#s 1 1 1 1\n"
                   "s 2 0 0 1\n");
    CHECK(count_of<Sphere>(s) == 2);
    CHECK(s.primitives[1].loc.line == 11);
}

TEST_CASE("nff: a few errors spelled out", "[nff]") {
    // The golden files below cover the rest; these show the position arithmetic inline.
    CHECK(read_error("") ==
          "t.nff:1:1: error: NFF file has no viewpoint: add a 'v' entity (from, at, up, angle, "
          "hither, resolution)");
    CHECK(read_error(kView + "s 0 0 0 0\n") ==
          "t.nff:8:9: error: the radius must be greater than 0");
    CHECK(read_error(kView + "  f 1 1 1 1 0 1 1 11\n") ==
          "t.nff:8:19: error: ior must be greater than 0 and at most 10 when T > 0, got 11");
    CHECK(read_error(kView + "s 0 0 0 1e13\n") == "t.nff:8:9: error: number '1e13' is too large");
    CHECK(read_error(kView + "{\n") ==
          "t.nff:8:1: error: expected an NFF keyword (v b l f c s p "
          "pp), found '{'");
}

TEST_CASE("nff: a file without a viewpoint is read when no camera is needed", "[nff]") {
    const std::string spheres = "s 0 0 0 1\ns 3 0 0 0.5\n";
    Scene s = read_nff(spheres, "t.nff", nullptr, false);
    CHECK_FALSE(s.has_camera);
    CHECK(count_of<Sphere>(s) == 2);
    CHECK(read_nff(kView + spheres, "t.nff", nullptr, false).has_camera);
    CHECK(read(kView + spheres).has_camera);
    // Through load_scene too, which volume mode calls so.
    CHECK_FALSE(load_scene_from_string(spheres, "mem.nff", nullptr, false).has_camera);
    CHECK(read_error(spheres) ==
          "t.nff:1:1: error: NFF file has no viewpoint: add a 'v' entity (from, at, up, angle, "
          "hither, resolution)");
}

TEST_CASE("nff: every bad file gives its expected message", "[nff]") {
    // tests/data/bad-nff/NAME.nff must fail to load with exactly NAME.expected.
    size_t checked =
        testing::check_golden_diagnostics(fs::path(STRAHL_TEST_DATA_DIR) / "bad-nff", ".nff");
    CHECK(checked >= 12);
}

TEST_CASE("nff: load_scene reads .nff files, whatever the case of the extension", "[nff]") {
    fs::path file = fs::temp_directory_path() / "strahl-test-nff-ext.NFF";
    std::ofstream(file, std::ios::binary) << kView << "s 0 0 0 1\n";
    Scene s = load_scene(file.string());
    CHECK(count_of<Sphere>(s) == 1);
    CHECK(s.source == file.string());
    fs::remove(file);
    // In memory, the name picks the reader.
    CHECK(count_of<Sphere>(load_scene_from_string(kView + "s 0 0 0 1\n", "mem.nff")) == 1);
}

TEST_CASE("nff: the SPD scenes load with the right primitives", "[nff][spd]") {
    struct Expect {
        const char* file;
        int spheres, cylinders, polygons;
    };
    for (const Expect& e : {Expect{"balls-s3.nff", 820, 0, 1}, Expect{"balls-s4.nff", 7381, 0, 1},
                            Expect{"rings-s3.nff", 420, 420, 1}}) {
        CAPTURE(e.file);
        std::vector<std::string> warnings;
        Scene s = load_scene(spd_scene(e.file).string(), &warnings);
        CHECK(warnings.empty());
        CHECK(count_of<Sphere>(s) == e.spheres);
        CHECK(count_of<Cylinder>(s) == e.cylinders);
        CHECK(count_of<Polygon>(s) == e.polygons);
        CHECK(count_of<Cone>(s) == 0);
        CHECK(count_of<Triangle>(s) == 0);
        CHECK(count_of<Plane>(s) == 0);
        CHECK(static_cast<int>(s.primitives.size()) == e.spheres + e.cylinders + e.polygons);
        REQUIRE(s.lights.size() == 3);
        for (const Light& l : s.lights)
            CHECK_THAT(l.intensity, WithinAbs(std::sqrt(3.0) / 6.0, kExact));
        CHECK(s.image.width == 512);
        CHECK(s.image.height == 512);
        CHECK(s.image.background == Color{0.078, 0.361, 0.753});
        CHECK(s.camera.fov == 45.0);
        // Every c in rings is an open cylinder (equal radii, no caps).
        for (const Primitive& p : s.primitives)
            if (const auto* c = std::get_if<Cylinder>(&p.shape))
                CHECK(c->kind == CylinderKind::open);
    }
}

TEST_CASE("nff: SPD's mount and gears load with the right primitives", "[nff][spd]") {
    std::vector<std::string> warnings;
    Scene mount = load_scene(spd_scene("mount.nff").string(), &warnings);  // size 4
    CHECK(count_of<Sphere>(mount) == 4);
    CHECK(count_of<Triangle>(mount) == 512);
    CHECK(mount.primitives.size() == 516);
    CHECK(mount.lights.size() == 1);
    Scene gears = load_scene(spd_scene("gears-s4.nff").string(), &warnings);
    CHECK(count_of<Polygon>(gears) == 9345);  // faces are concave 144-gons, sides are squares
    CHECK(gears.primitives.size() == 9345);
    CHECK(gears.lights.size() == 5);
    CHECK(warnings.empty());
}

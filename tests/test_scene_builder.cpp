// The builder: good scenes give exactly the expected Scene values (defaults, normalisation,
// material indices, labels, includes), and warnings for unused materials.
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>

#include "generate_mesh.h"
#include "scene/builder.h"
#include "scene/load.h"
#include "scene/parser.h"

using namespace strahl;
namespace fs = std::filesystem;

namespace {

const char* kCamera = "perspective { eye 0 0 -5 look_at 0 0 0 }\n";

Scene load(const std::string& text, std::vector<std::string>* warnings = nullptr) {
    return load_scene_from_string(text, "t.scene", warnings);
}

std::string load_error(const std::string& text) {
    try {
        load(text);
    } catch (const InputError& e) {
        return e.diagnostic();
    }
    return "no error";
}

/// A fresh directory under the system temp dir, removed again at the end of the test.
struct TempDir {
    fs::path path;
    TempDir() {
        auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
        path = fs::temp_directory_path() / ("strahl-scene-test-" + std::to_string(stamp));
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    std::string write(const std::string& name, const std::string& text) const {
        fs::path p = path / name;
        fs::create_directories(p.parent_path());
        std::ofstream(p, std::ios::binary) << text;
        return p.string();
    }
};

}  // namespace

TEST_CASE("builder: a minimal scene takes every default", "[builder]") {
    Scene s = load(kCamera);
    CHECK(s.source == "t.scene");
    ImageSettings image;
    CHECK(s.image.width == image.width);
    CHECK(s.image.height == image.height);
    CHECK(s.image.samples == 1);
    CHECK(s.image.max_depth == 5);
    CHECK(s.image.background == Color{0.0});
    CHECK(s.image.cutoff == 0.0);
    CHECK(s.camera.projection == Projection::perspective);
    CHECK(s.camera.eye == Vec3{0, 0, -5});
    CHECK(s.camera.look_at == Vec3{0.0});
    CHECK(s.camera.up == Vec3{0, 1, 0});
    CHECK(s.camera.fov == 45.0);
    CHECK(s.ambient == Color{0.0});
    CHECK(s.lights.empty());
    CHECK(s.primitives.empty());
    REQUIRE(s.materials.size() == 1);
    CHECK(s.materials[0].name == "default");
}

TEST_CASE("builder: default_material", "[builder]") {
    Material m = default_material();
    CHECK(m.name == "default");
    CHECK(m.color == Color{0.8});
    CHECK(m.diffuse == 0.9);
    CHECK(m.ambient == Material{}.ambient);
    CHECK(m.specular == 0.0);
    CHECK_FALSE(m.checker);
}

TEST_CASE("builder: image and camera settings", "[builder]") {
    Scene s = load(
        "image { width 320 height 200 samples 4 max_depth 8 background 0.1 0.2 0.3 cutoff 0.01 }\n"
        "orthographic { eye 1 2 3 look_at 1 2 0 up 1 0 0 width 7.5 }\n");
    CHECK(s.image.width == 320);
    CHECK(s.image.height == 200);
    CHECK(s.image.samples == 4);
    CHECK(s.image.max_depth == 8);
    CHECK(s.image.background == Color{0.1, 0.2, 0.3});
    CHECK(s.image.cutoff == 0.01);
    CHECK(s.camera.projection == Projection::orthographic);
    CHECK(s.camera.eye == Vec3{1, 2, 3});
    CHECK(s.camera.look_at == Vec3{1, 2, 0});
    CHECK(s.camera.up == Vec3{1, 0, 0});
    CHECK(s.camera.view_width == 7.5);

    Scene p = load("perspective { eye 0 5 0 look_at 0 0 0 up 0 0 1 fov 179 }");
    CHECK(p.camera.fov == 179.0);
    CHECK(p.camera.up == Vec3{0, 0, 1});  // stored as given, not normalised
}

TEST_CASE("builder: lights", "[builder]") {
    Scene s = load(std::string(kCamera) +
                   "point_light { position 1 2 3 }\n"
                   "point_light { position 0 9 0 color 1 0.5 0 intensity 2.5 }\n"
                   "directional_light { direction 0 -2 0 }\n"
                   "directional_light { direction 3 0 4 intensity 0 }\n"
                   "ambient_light { color 0.5 0.5 1 intensity 0.2 }\n");
    REQUIRE(s.lights.size() == 4);
    CHECK(s.lights[0].kind == LightKind::point);
    CHECK(s.lights[0].position == Vec3{1, 2, 3});
    CHECK(s.lights[0].color == Color{1.0});
    CHECK(s.lights[0].intensity == 1.0);
    CHECK(s.lights[0].loc.line == 2);
    CHECK(s.lights[0].loc.col == 1);
    CHECK(s.lights[1].color == Color{1, 0.5, 0});
    CHECK(s.lights[1].intensity == 2.5);
    CHECK(s.lights[2].kind == LightKind::directional);
    CHECK(s.lights[2].direction == Vec3{0, -1, 0});
    CHECK(s.lights[3].direction.x == Approx(0.6));
    CHECK(s.lights[3].direction.z == Approx(0.8));
    CHECK(s.lights[3].intensity == 0.0);
    CHECK(s.ambient.x == Approx(0.1));
    CHECK(s.ambient.z == Approx(0.2));

    Scene a = load(std::string(kCamera) + "ambient_light { }");
    CHECK(a.ambient == Color{1.0});
}

TEST_CASE("builder: shapes", "[builder]") {
    Scene s = load(std::string(kCamera) +
                   "sphere \"ball\" { center 1 2 3 radius 0.5 }\n"
                   "cylinder { base 0 0 0 top 0 2 0 radius 1 }\n"
                   "cylinder { base 0 0 0 top 0 0 3 radius 2 open }\n"
                   "cylinder { infinite base 1 0 0 top 2 0 0 radius 1 }\n"
                   "plane \"floor\" { point 0 -1 0 normal 0 5 0 }\n");
    REQUIRE(s.primitives.size() == 5);

    const Primitive& ball = s.primitives[0];
    CHECK(ball.name == "ball");
    CHECK(ball.material == 0);
    CHECK(ball.loc.line == 2);
    const auto& sphere = std::get<Sphere>(ball.shape);
    CHECK(sphere.center == Vec3{1, 2, 3});
    CHECK(sphere.radius == 0.5);

    const auto& capped = std::get<Cylinder>(s.primitives[1].shape);
    CHECK(s.primitives[1].name.empty());
    CHECK(capped.kind == CylinderKind::capped);
    CHECK(capped.axis == Vec3{0, 1, 0});
    CHECK(capped.height == 2.0);
    CHECK(std::get<Cylinder>(s.primitives[2].shape).kind == CylinderKind::open);
    CHECK(std::get<Cylinder>(s.primitives[2].shape).radius == 2.0);
    CHECK(std::get<Cylinder>(s.primitives[3].shape).kind == CylinderKind::infinite);

    const auto& plane = std::get<Plane>(s.primitives[4].shape);
    CHECK(s.primitives[4].name == "floor");
    CHECK(plane.point == Vec3{0, -1, 0});
    CHECK(plane.normal == Vec3{0, 1, 0});
}

TEST_CASE("builder: tiny vectors are normalised without underflow", "[builder]") {
    Scene s = load(std::string(kCamera) + "plane { point 0 0 0 normal 1e-200 1e-200 0 }");
    const auto& plane = std::get<Plane>(s.primitives.at(0).shape);
    CHECK(plane.normal.x == Approx(std::sqrt(0.5)));
    CHECK(plane.normal.y == Approx(std::sqrt(0.5)));
}

TEST_CASE("builder: materials", "[builder]") {
    std::vector<std::string> warnings;
    Scene s = load(std::string(kCamera) +
                       "material \"red\" { color 1 0 0 }\n"
                       "material \"glass\" { ambient 0 diffuse 0.1 specular 0.5 shininess 200\n"
                       "                   reflect 0.1 transparency 0.9 ior 1.33 }\n"
                       "material \"floor\" { checker { even 1 1 1 odd 0.1 0.1 0.1 size 2 } }\n"
                       "sphere { center 0 0 0 radius 1 material \"glass\" }\n"
                       "sphere { center 0 0 0 radius 1 material { color 0 0 1 reflect 1 } }\n"
                       "plane { point 0 0 0 normal 0 1 0 material \"floor\" }\n"
                       "sphere { center 0 0 0 radius 1 }\n"
                       "sphere { center 0 0 0 radius 1 material \"default\" }\n",
                   &warnings);
    REQUIRE(s.materials.size() == 5);
    CHECK(s.materials[0].name == "default");
    const Material& red = s.materials[1];
    CHECK(red.name == "red");
    CHECK(red.color == Color{1, 0, 0});
    CHECK(red.diffuse == 0.9);
    CHECK(red.loc.line == 2);

    const Material& glass = s.materials[2];
    CHECK(glass.name == "glass");
    CHECK(glass.color == Color{0.8});
    CHECK(glass.ambient == 0.0);
    CHECK(glass.diffuse == 0.1);
    CHECK(glass.specular == 0.5);
    CHECK(glass.shininess == 200.0);
    CHECK(glass.reflect == 0.1);
    CHECK(glass.transparency == 0.9);
    CHECK(glass.ior == 1.33);
    CHECK_FALSE(glass.checker);

    const Material& floor = s.materials[3];
    REQUIRE(floor.checker);
    CHECK(floor.checker->even == Color{1.0});
    CHECK(floor.checker->odd == Color{0.1});
    CHECK(floor.checker->size == 2.0);

    const Material& inline_blue = s.materials[4];
    CHECK(inline_blue.name.empty());
    CHECK(inline_blue.color == Color{0, 0, 1});
    CHECK(inline_blue.reflect == 1.0);
    CHECK(inline_blue.loc.line == 7);

    REQUIRE(s.primitives.size() == 5);
    CHECK(s.primitives[0].material == 2);
    CHECK(s.primitives[1].material == 4);
    CHECK(s.primitives[2].material == 3);
    CHECK(s.primitives[3].material == 0);
    CHECK(s.primitives[4].material == 0);

    REQUIRE(warnings.size() == 1);
    CHECK(warnings[0] == "t.scene:2:1: warning: material 'red' is never used");
}

TEST_CASE("builder: checker defaults", "[builder]") {
    Scene s = load(std::string(kCamera) + "material \"c\" { checker { } }\n" +
                   "sphere { center 0 0 0 radius 1 material \"c\" }");
    REQUIRE(s.materials.at(1).checker);
    CHECK(s.materials[1].checker->even == Color{1.0});
    CHECK(s.materials[1].checker->odd == Color{0.0});
    CHECK(s.materials[1].checker->size == 1.0);
}

TEST_CASE("builder: no warnings pointer is fine", "[builder]") {
    CHECK_NOTHROW(load(std::string(kCamera) + "material \"unused\" { }"));
}

TEST_CASE("builder: limits are inclusive where documented", "[builder]") {
    Scene s = load(std::string(kCamera) +
                   "image { width 16384 height 1 samples 1024 max_depth 16 cutoff 1 }\n"
                   "material \"m\" { ior 10 shininess 1000000 reflect 1 ambient 0 }\n"
                   "sphere { center 1e12 -1e12 0 radius 1e12 material \"m\" }");
    CHECK(s.image.width == 16384);
    CHECK(s.image.samples == 1024);
    CHECK(s.image.max_depth == 16);
    CHECK(s.materials[1].ior == 10.0);
    CHECK(std::get<Sphere>(s.primitives[0].shape).radius == 1e12);
}

TEST_CASE("builder: includes from files", "[builder]") {
    TempDir dir;
    dir.write("parts/materials.scene",
              "material \"gold\" { color 1 0.8 0 specular 0.8 }\n"
              "include \"../lights.scene\"\n");
    dir.write("lights.scene", "point_light { position 0 10 0 }\n");
    std::string main =
        dir.write("main.scene", std::string(kCamera) +
                                    "include \"parts/materials.scene\"\n"
                                    "sphere { center 0 0 0 radius 1 material \"gold\" }\n");
    std::vector<std::string> warnings;
    Scene s = load_scene(main, &warnings);
    CHECK(warnings.empty());
    CHECK(s.source == main);
    REQUIRE(s.materials.size() == 2);
    CHECK(s.materials[1].name == "gold");
    CHECK(s.materials[1].loc.file == (dir.path / "parts/materials.scene").string());
    REQUIRE(s.lights.size() == 1);
    CHECK(s.lights[0].loc.file == (dir.path / "lights.scene").string());
    CHECK(s.primitives.at(0).material == 1);
}

TEST_CASE("builder: errors in included files name the included file", "[builder]") {
    TempDir dir;
    dir.write("bad.scene", "\nsphere { radius -1 center 0 0 0 }\n");
    std::string main = dir.write("main.scene", std::string(kCamera) + "include \"bad.scene\"\n");
    try {
        load_scene(main);
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK(e.loc().file == (dir.path / "bad.scene").string());
        CHECK(e.loc().line == 2);
        CHECK(e.loc().col == 17);
        CHECK(std::string(e.what()) == "'radius' must be greater than 0, got -1");
    }
}

TEST_CASE("builder: an include may be used twice but not inside itself", "[builder]") {
    TempDir dir;
    dir.write("light.scene", "point_light { position 0 1 0 }\n");
    std::string main = dir.write("main.scene", std::string(kCamera) +
                                                   "include \"light.scene\"\n"
                                                   "include \"./light.scene\"\n");
    CHECK(load_scene(main).lights.size() == 2);

    std::string self = dir.write("self.scene", "include \"sub/../self.scene\"\n");
    try {
        load_scene(self);
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()) == "include cycle: '" + self + "' includes itself");
    }
}

TEST_CASE("builder: include depth is limited", "[builder]") {
    TempDir dir;
    // Each file dN.scene includes d(N+1).scene. (Built with append: "d" + std::to_string(i)
    // trips a false -Wrestrict in GCC 12 at -O3.)
    auto name = [](int i) { return std::string("d").append(std::to_string(i)).append(".scene"); };
    for (int i = 0; i <= 40; ++i) {
        dir.write(name(i), std::string("include \"").append(name(i + 1)).append("\"\n"));
    }
    try {
        load_scene((dir.path / "d0.scene").string());
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK(e.loc().file == (dir.path / "d32.scene").string());
        CHECK(std::string(e.what()) == "includes are nested more than 32 levels deep");
    }
}

TEST_CASE("builder: build_scene reads includes through the callback", "[builder]") {
    syntax::File root = parse_text(std::string(kCamera) + "include \"x.scene\"", "dir/root.scene");
    std::vector<std::string> asked;
    Scene s = build_scene(
        root,
        [&](const std::string& path, const SourceLoc&) {
            asked.push_back(path);
            return parse_text("sphere { center 0 0 0 radius 3 }", path);
        },
        [](const std::string& path, const SourceLoc& loc) -> Mesh {
            throw InputError(loc, "no mesh expected: " + path);
        });
    REQUIRE(asked.size() == 1);
    CHECK(asked[0] == "dir/x.scene");
    REQUIRE(s.primitives.size() == 1);
    CHECK(s.primitives[0].loc.file == "dir/x.scene");
}

TEST_CASE("builder: build_scene reads meshes through the callback", "[builder]") {
    syntax::File root = parse_text(std::string(kCamera) +
                                       "mesh { file \"m/cube.stl\" }\n"
                                       "mesh { file \"cube.off\" }",
                                   "dir/root.scene");
    std::vector<std::string> asked;
    Scene s = build_scene(
        root,
        [](const std::string& path, const SourceLoc& loc) -> syntax::File {
            throw InputError(loc, "no include expected: " + path);
        },
        [&](const std::string& path, const SourceLoc& loc) {
            asked.push_back(path);
            CHECK(loc.line == (asked.size() == 1 ? 2 : 3));
            CHECK(loc.col == 13);
            return make_cube_mesh(Vec3(0.0), Vec3(static_cast<double>(asked.size())));
        });
    CHECK(asked == std::vector<std::string>{"dir/m/cube.stl", "dir/cube.off"});
    REQUIRE(s.meshes.size() == 2);
    CHECK(s.meshes[1].mesh.positions.size() == 8);
    CHECK(s.primitives.size() == 2);
}

TEST_CASE("load: file errors", "[builder]") {
    try {
        load_scene("no/such/file.scene");
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK(e.diagnostic() ==
              "no/such/file.scene: error: cannot open scene file 'no/such/file.scene': No such "
              "file or directory");
        CHECK(e.loc().file == "no/such/file.scene");
        CHECK_FALSE(e.loc().valid());
    }
    try {
        load_scene("model.obj3");
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK(e.diagnostic() ==
              "model.obj3: error: scene file 'model.obj3' has the unsupported extension '.obj3' "
              "(supported: .scene, .nff, or a mesh: .obj, .stl, .ply, .off)");
    }
    TempDir dir;
    fs::create_directories(dir.path / "d.scene");
    try {
        load_scene((dir.path / "d.scene").string());
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK_THAT(e.what(), Catch::EndsWith(": Is a directory"));
    }
    // In memory, a name without an extension is fine.
    CHECK_NOTHROW(load_scene_from_string(kCamera, "<memory>"));
    CHECK(load_error("sphere { }").find("t.scene:1:1: error: sphere is missing 'center'") == 0);
}

TEST_CASE("load: the good example scenes", "[builder]") {
    std::string dir = std::string(STRAHL_TEST_DATA_DIR) + "/good/";
    std::vector<std::string> warnings;
    Scene s = load_scene(dir + "everything.scene", &warnings);
    CHECK(warnings.empty());
    CHECK(s.camera.projection == Projection::perspective);
    CHECK(s.lights.size() == 3);
    CHECK(s.primitives.size() >= 5);
    CHECK(s.materials.size() >= 5);

    Scene o = load_scene(dir + "orthographic.scene", &warnings);
    CHECK(o.camera.projection == Projection::orthographic);
    CHECK(warnings.empty());
}

TEST_CASE("builder: cones, triangles and polygons", "[builder]") {
    Scene s = load(std::string(kCamera) + R"(
cone { base 0 0 0  base_radius 1  top 0 2 0  top_radius 0.25 }
cone "funnel" { base 1 0 0  base_radius 0  top 1 3 0  top_radius 1  open }
triangle { a 0 0 0  b 2 0 0  c 0 2 0 }
triangle { a 0 0 0  b 2 0 0  c 0 2 0  normal_a 0 0 2  normal_b 0 1 1  normal_c 1 0 1 }
polygon { vertices 0 0 0  2 0 0  2 1 0  1 1 0  1 2 0  0 2 0 }
)");
    REQUIRE(s.primitives.size() == 5);
    const auto& cone = std::get<Cone>(s.primitives[0].shape);
    CHECK(cone.capped);
    CHECK(cone.base_radius == 1.0);
    CHECK(cone.top_radius == 0.25);
    CHECK(cone.height == 2.0);
    CHECK(cone.axis == Vec3{0, 1, 0});
    const auto& funnel = std::get<Cone>(s.primitives[1].shape);
    CHECK_FALSE(funnel.capped);
    CHECK(s.primitives[1].name == "funnel");
    const auto& flat = std::get<Triangle>(s.primitives[2].shape);
    CHECK_FALSE(flat.has_normals);
    CHECK(flat.v1 == Vec3{2, 0, 0});
    const auto& smooth = std::get<Triangle>(s.primitives[3].shape);
    REQUIRE(smooth.has_normals);
    CHECK(smooth.n0 == Vec3{0, 0, 1});  // normalised
    CHECK(glm::length(smooth.n1) == Approx(1.0));
    const auto& poly = std::get<Polygon>(s.primitives[4].shape);
    CHECK(poly.vertices.size() == 6);
    CHECK(poly.normal == Vec3{0, 0, 1});  // counter-clockwise seen from +z
}

TEST_CASE("builder: boxes and tori", "[builder]") {
    Scene s = load(std::string(kCamera) + R"(
box "crate" { min -1 0 -1  max 1 2 0.5 }
torus { center 0 1 0  major 2  minor 0.5 }
torus "ring" { center 1 2 3  axis 0 0 4  major 1  minor 0.25  material { color 1 0 0 } }
)");
    REQUIRE(s.primitives.size() == 3);
    const auto& box = std::get<Box>(s.primitives[0].shape);
    CHECK(box.lo == Vec3{-1, 0, -1});
    CHECK(box.hi == Vec3{1, 2, 0.5});
    CHECK(s.primitives[0].name == "crate");
    const auto& plain = std::get<Torus>(s.primitives[1].shape);
    CHECK(plain.center == Vec3{0, 1, 0});
    CHECK(plain.axis == Vec3{0, 1, 0});  // the default
    CHECK(plain.major == 2.0);
    CHECK(plain.minor == 0.5);
    const auto& ring = std::get<Torus>(s.primitives[2].shape);
    CHECK(ring.axis == Vec3{0, 0, 1});  // normalised
    CHECK(s.primitives[2].material != 0);

    CHECK(load_error("box { min 0 0 0  max 1 1 0 }")
              .find("t.scene:1:18: error: 'max' must be greater than 'min' on every axis, but z "
                    "goes from 0 to 0") == 0);
    CHECK(load_error("torus { center 0 0 0  major 1  minor 2 }")
              .find("t.scene:1:32: error: 'minor' (2) must be less than 'major' (1)") == 0);
    CHECK(load_error("torus { center 0 0 0  major 1  minor 0 }")
              .find("t.scene:1:38: error: 'minor' must be greater than 0, got 0") == 0);
    CHECK(load_error("torus { center 0 0 0  axis 0 0 0  major 1  minor 0.5 }")
              .find("t.scene:1:23: error: 'axis' must not be zero") == 0);
}

TEST_CASE("builder: transform steps apply in the order written", "[builder][transform]") {
    Scene s = load(std::string(kCamera) +
                   "sphere { center 0 0 0  radius 1  scale 1 2 1  rotate 0 0 1 90  "
                   "translate 2 0 0 }\n"
                   "box { translate 1 0 0  min 0 0 0  max 1 1 1  rotate 0 1 0 90  "
                   "rotate 1 0 0 90  scale 3 }\n"
                   "sphere { center 0 0 0  radius 1 }\n");
    REQUIRE(s.primitives.size() == 3);
    const auto* e = std::get_if<Transformed>(&s.primitives[0].shape);
    REQUIRE(e);
    CHECK(std::holds_alternative<Sphere>(*e->shape));
    // Stretched along y to (0, 2, 0), a quarter turn about z to (-2, 0, 0), then moved.
    Affine w = to_world(*e);
    CHECK(glm::length(w.point(Vec3{0, 1, 0}) - Vec3{0, 0, 0}) <= 1e-12);
    CHECK(glm::length(w.point(Vec3{0.0}) - Vec3{2, 0, 0}) <= 1e-12);
    // The steps run in file order wherever the shape's own parameters stand, and repeat.
    const auto* b = std::get_if<Transformed>(&s.primitives[1].shape);
    REQUIRE(b);
    Affine bw = to_world(*b);
    Affine expected = scaling(Vec3{3.0}) * rotation(Vec3{1, 0, 0}, 90) *
                      rotation(Vec3{0, 1, 0}, 90) * translation(Vec3{1, 0, 0});
    Vec3 corner{1, 1, 1};
    CHECK(glm::length(bw.point(corner) - expected.point(corner)) <= 1e-12);
    CHECK(std::holds_alternative<Sphere>(s.primitives[2].shape));  // no steps: not wrapped
}

TEST_CASE("builder: a transform may squash a shape to kFlatRel of its width, not flatter",
          "[builder][transform]") {
    const std::string sphere = std::string(kCamera) + "sphere { center 0 0 0  radius 1  ";
    // Judged against the largest factor, whatever the scene's size; turned or not.
    for (const char* steps :
         {"scale 1 1 1e-9", "scale 1e-9 1 1", "scale 1e-8 1e-8 1e-17", "scale 1e3 1e3 1e-6",
          "scale 1 1 1e-5  rotate 1 2 3 40  scale 1e-4", "scale 1e-100"}) {
        CAPTURE(steps);
        CHECK_NOTHROW(load(sphere + steps + " }"));
    }
    for (const char* steps : {"scale 1 1 9e-10", "scale 1e-200 1 1", "scale 1e3 1e3 1e-7",
                              "scale 1e-5 1 1  rotate 0 0 1 30  scale 1 1e-5 1"}) {
        CAPTURE(steps);
        CHECK_THAT(load_error(sphere + steps + " }"),
                   Catch::Contains("error: the transform squashes the shape flat"));
    }
    CHECK_THAT(load_error(sphere + "scale 1 1 9e-10 }"),
               Catch::Contains("it shrinks it 1.11e+09 times more in one direction"));
    // A mesh is placed by the same steps.
    CHECK_THAT(load_error(std::string(kCamera) + "mesh { file \"" STRAHL_SOURCE_DIR
                                                 "/scenes/meshes/gem.obj\"  scale 1 1e-10 1 }"),
               Catch::Contains("the transform squashes the shape flat"));
}

TEST_CASE("builder: CSG blocks", "[builder][csg]") {
    Scene s =
        load(std::string(kCamera) +
             "material \"ivory\" { color 1 1 0.9 }\n"
             "difference \"die\" {\n"
             "    intersection {\n"
             "        box { min -1 -1 -1  max 1 1 1 }\n"
             "        sphere { center 0 0 0  radius 1.4 }\n"
             "        translate 0 0 0.5\n"
             "    }\n"
             "    sphere { center 0 1.1 0  radius 0.2 }\n"
             "    plane { point 0 -0.9 0  normal 0 1 0 }\n"
             "    material \"ivory\"  rotate 0 1 0 30\n"
             "}\n"
             "union { sphere { center 0 0 0 radius 1 }  plane { point 0 0 0 normal 0 1 0 } }\n"
             "intersection { sphere { center 0 0 0 radius 1 } }\n");
    REQUIRE(s.primitives.size() == 3);
    const Primitive& die = s.primitives[0];
    CHECK(die.name == "die");
    CHECK(s.materials[static_cast<size_t>(die.material)].name == "ivory");
    CHECK(std::string(shape_name(die.shape)) == "difference");
    // The block's own steps wrap the whole tree; the nested block's are passed to its leaves.
    const auto* placed = std::get_if<Transformed>(&die.shape);
    REQUIRE(placed);
    const Csg& csg = std::get<Csg>(*placed->shape);
    REQUIRE(csg.tree->leaves.size() == 4);
    CHECK(csg.tree->nodes.size() == 2);
    CHECK(csg.tree->nodes[0].op == CsgOp::subtract);
    CHECK(csg.tree->nodes[1].op == CsgOp::intersect);
    CHECK(std::holds_alternative<Transformed>(csg.tree->leaves[0]));
    CHECK(std::holds_alternative<Transformed>(csg.tree->leaves[1]));
    CHECK(std::holds_alternative<Sphere>(csg.tree->leaves[2]));
    CHECK(std::holds_alternative<Plane>(csg.tree->leaves[3]));
    CHECK(csg.tree->flipped == std::vector<bool>{false, false, true, true});
    // An unbounded union is fine for rendering (volume mode refuses it).
    CHECK_FALSE(bounds(s.primitives[1].shape).finite());
    CHECK(s.primitives[2].material == 0);
    CHECK(std::get<Csg>(s.primitives[2].shape).tree->leaves.size() == 1);
}

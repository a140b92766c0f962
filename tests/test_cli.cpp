// The strahl command line as a user meets it: help and version, exit codes (0 success,
// 1 runtime failure, 2 bad input), no output file on bad input, the summary line, and a render
// split into regions and joined with oiiotool equal to the full render.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>

#include "cli_sandbox.h"

namespace fs = std::filesystem;
using namespace cli_sandbox;

namespace {

const std::string kSmallScene =
    mirror_and_glass_scene("image { width 40 height 30 samples 1 background 0.2 0.3 0.5 }");

/// Whether some line of `text` matches `pattern` as a whole.
bool has_line(const std::string& text, const std::string& pattern) {
    std::regex re(pattern);
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (std::regex_match(line, re)) return true;
    return false;
}

}  // namespace

TEST_CASE("version and help", "[cli]") {
    Sandbox box;
    Result v = box.run(strahl("--version"));
    CHECK(v.code == 0);
    CHECK(v.out.rfind("strahl ", 0) == 0);
    Result h = box.run(strahl("--help"));
    CHECK(h.code == 0);
    CHECK(h.out.find("render") != std::string::npos);
    Result rh = box.run(strahl("render --help"));
    CHECK(rh.code == 0);
    for (const char* flag : {"--output", "--width", "--height", "--spp", "--max-depth", "--threads",
                             "--quiet", "--stats", "--region"})
        CHECK(rh.out.find(flag) != std::string::npos);
}

TEST_CASE("no command, an unknown command or a bad flag is exit 2", "[cli]") {
    Sandbox box;
    CHECK(box.run(strahl("")).code == 2);
    CHECK(box.run(strahl("paint x.scene")).code == 2);
    box.write("s.scene", kSmallScene);
    CHECK(box.run(strahl("render s.scene --width 0")).code == 2);
    CHECK(box.run(strahl("render s.scene --spp many")).code == 2);
    CHECK(box.run(strahl("render s.scene --region 0 0 10")).code == 2);
    CHECK(box.file_count() == 1);  // only the scene: nothing was written
}

TEST_CASE("a render writes the image and one summary line", "[cli]") {
    Sandbox box;
    box.write("small.scene", kSmallScene);
    Result r = box.run(strahl("render small.scene"));
    REQUIRE(r.code == 0);
    CHECK(box.exists("small.png"));  // default output: the scene's name, in the current folder
    CHECK(r.out.find("40x30, 1 spp") != std::string::npos);
    CHECK(r.out.find("camera") != std::string::npos);
    CHECK(r.out.find("shadow") != std::string::npos);
    CHECK(r.out.find("reflection") != std::string::npos);
    CHECK(r.out.find("refraction") != std::string::npos);
    CHECK(r.out.find("Mrays/s") != std::string::npos);
    CHECK(r.out.find("wrote small.png") != std::string::npos);
    CHECK(r.err.empty());  // stderr is not a terminal here: no progress bar
}

TEST_CASE("quiet prints nothing, stats prints the counts in full", "[cli]") {
    Sandbox box;
    box.write("small.scene", kSmallScene);
    Result q = box.run(strahl("render small.scene -o q.png --quiet"));
    CHECK(q.code == 0);
    CHECK(q.out.empty());
    CHECK(q.err.empty());
    Result s = box.run(strahl("render small.scene -o s.png --stats"));
    CHECK(s.code == 0);
    CHECK(has_line(s.out, R"(\s+camera\s+1200)"));  // 40 x 30 x 1 spp
    CHECK(s.out.find("total") != std::string::npos);
}

TEST_CASE("flags override the scene's settings", "[cli]") {
    Sandbox box;
    box.write("small.scene", kSmallScene);
    Result r =
        box.run(strahl("render small.scene -o o.png --width 20 --height 10 --spp 4 "
                       "--max-depth 1 --stats"));
    REQUIRE(r.code == 0);
    CHECK(r.out.find("20x10, 4 spp") != std::string::npos);
    CHECK(has_line(r.out, R"(\s+camera\s+800)"));
    CHECK(has_line(r.out, R"(\s+reflection\s+0)"));  // depth 1: no reflection rays
}

TEST_CASE("a bad scene is exit 2 with file:line:col, and no file is created or touched", "[cli]") {
    Sandbox box;
    box.write("bad.scene", "perspective { eye 0 0 -1 look_at 0 0 0 }\nsphere { radius -1 }\n");
    Result r = box.run(strahl("render bad.scene -o out.png"));
    CHECK(r.code == 2);
    CHECK(r.err.rfind("bad.scene:2:", 0) == 0);
    CHECK(r.err.find(": error: ") != std::string::npos);
    CHECK_FALSE(box.exists("out.png"));
    // An existing output keeps its bytes.
    box.write("out.png", "precious");
    CHECK(box.run(strahl("render bad.scene -o out.png")).code == 2);
    CHECK(box.read("out.png") == "precious");
}

TEST_CASE("an NFF file without a viewpoint: volume measures it, render refuses it", "[cli]") {
    Sandbox box;
    // A unit sphere and one of radius 1/2: 4/3 pi (1 + 1/8) = 1.5 pi in all.
    box.write("balls.nff", "s 0 0 0 1\ns 3 0 0 0.5\n");
    Result volume = box.run(strahl("volume balls.nff --rays 256"));
    CHECK(volume.code == 0);
    CHECK(volume.err.empty());
    CHECK(has_line(volume.out, R"(\s+solids\s+2 measured)"));
    CHECK(has_line(volume.out, R"(\s+closed form\s+4\.71238898 .*)"));
    Result ray = box.run(strahl("ray balls.nff --from -5 0 0 --to 0 0 0"));
    CHECK(ray.code == 0);
    CHECK(has_line(ray.out, R"(\s+t = 0\.8\s+enter .*)"));
    // A fitted view needs no camera, the scene's own does.
    const std::string no_v =
        "balls.nff:1:1: error: NFF file has no viewpoint: add a 'v' entity (from, at, up, "
        "angle, hither, resolution)\n";
    Result scene_camera = box.run(strahl("volume balls.nff --camera scene"));
    CHECK(scene_camera.code == 2);
    CHECK(scene_camera.err == no_v);
    Result render = box.run(strahl("render balls.nff -o balls.png"));
    CHECK(render.code == 2);
    CHECK(render.err == no_v);
    CHECK_FALSE(box.exists("balls.png"));
}

TEST_CASE("a missing scene or an unknown image format is exit 2", "[cli]") {
    Sandbox box;
    Result missing = box.run(strahl("render nowhere.scene"));
    CHECK(missing.code == 2);
    CHECK(missing.err.find("nowhere.scene") != std::string::npos);
    box.write("small.scene", kSmallScene);
    Result format = box.run(strahl("render small.scene -o picture.xyz"));
    CHECK(format.code == 2);
    CHECK(format.err.find("unknown image format") != std::string::npos);
    CHECK_FALSE(box.exists("picture.xyz"));
}

TEST_CASE("an output into a folder that is not there is refused before the render", "[cli]") {
    Sandbox box;
    box.write("small.scene", kSmallScene);
    box.write("file.txt", "not a folder");
    for (const char* output : {"no/such/folder/x.png", "file.txt/x.png"}) {
        CAPTURE(output);
        Result r = box.run(strahl(std::string("render small.scene --spp 64 -o ") + output));
        CHECK(r.code == 2);
        CHECK_THAT(r.err, Catch::Contains(std::string("cannot write '") + output +
                                          "': there is no folder"));
        CHECK(r.out.empty());  // no summary line: nothing was rendered
    }
    // The write's own failures, found at the end, are exit 1 ("output:" tests).
}

TEST_CASE("a mistyped command or flag value says what is wrong, exit 2", "[cli]") {
    Sandbox box;
    box.write("small.scene", kSmallScene);
    Result typo = box.run(strahl("rendr small.scene"));
    CHECK(typo.code == 2);
    CHECK(typo.err ==
          "strahl: error: unknown command 'rendr' (did you mean 'render'?); the commands are "
          "render, volume, ray and view\n");
    Result file = box.run(strahl("small.scene"));
    CHECK(file.code == 2);
    CHECK_THAT(file.err, Catch::Contains("(to render that file: strahl render small.scene)"));
    // Values: not a number at all, not a whole one, out of range; in strahl's own form.
    const std::pair<const char*, const char*> values[] = {
        {"--width abc", "strahl: error: --width: 'abc' is not a whole number"},
        {"--spp 2.5", "strahl: error: --spp: '2.5' is not a whole number"},
        {"--spp 0", "strahl: error: --spp: 0 is not from 1 to 1024"},
    };
    for (const auto& [flag, message] : values) {
        CAPTURE(flag);
        Result r = box.run(strahl(std::string("render small.scene -o x.png ") + flag));
        CHECK(r.code == 2);
        CHECK_THAT(r.err, Catch::StartsWith(message));
        CHECK_FALSE(box.exists("x.png"));
    }
    Result nan = box.run(strahl("volume small.scene --margin nan"));
    CHECK(nan.code == 2);
    CHECK_THAT(nan.err, Catch::StartsWith("strahl: error: --margin: 'nan' is not a number\n"));
    Result huge = box.run(strahl("volume small.scene --margin 1e999"));
    CHECK(huge.code == 2);
    CHECK_THAT(huge.err, Catch::StartsWith("strahl: error: --margin: 1e999 is not from 1 to 100"));
}

TEST_CASE("numbers on the command line are plain decimal, as in scene files", "[cli]") {
    Sandbox box;
    box.write("small.scene", kSmallScene);
    // CLI11 alone reads a leading zero as octal: this would be a 16x16 region of 32x24, 8 spp.
    Result r = box.run(strahl(
        "render small.scene -o r.png --width 040 --height 030 --spp 010 --region 0000 0010 0020 "
        "0030"));
    CHECK(r.code == 0);
    CHECK_THAT(r.out, Catch::StartsWith("20x20 (region of 40x30), 10 spp,"));
    CHECK(box.run(strahl("render small.scene -o r.png --width 08 --height +09 -q")).code == 0);
    Result v =
        box.run(strahl("volume small.scene --rays 020 --views 03 --replicas 010 --margin 01.5e0 "
                       "--map m.png --map-size 020"));
    CHECK(v.code == 0);
    CHECK_THAT(v.out, Catch::Contains("20 rays per side, 3 views x 10 lattices"));
    CHECK_THAT(v.out, Catch::Contains("wrote m.png (20x"));
    // Another base (CLI11 alone takes 0x10 as 16), inf, nan or a C99 hex float is refused,
    // for every command.
    const std::pair<const char*, const char*> refused[] = {
        {"render small.scene --width 0x10",
         "--width: '0x10' is not a whole number (numbers are "
         "plain decimal, as in scene files)"},
        {"render small.scene --region 0 0 0X10 10", "--region: '0X10' is not a whole number"},
        {"render small.scene --threads 0b11", "--threads: '0b11' is not a whole number"},
        {"render small.scene --spp 1e1", "--spp: '1e1' is not a whole number"},
        {"volume small.scene --rays 0x40", "--rays: '0x40' is not a whole number"},
        {"volume small.scene --margin 0x1p1",
         "--margin: '0x1p1' is not a number (numbers are "
         "plain decimal, as in scene files)"},
        {"volume small.scene --dir 0x1 1 1", "--dir: '0x1' is not a number"},
        {"volume small.scene --dir inf 1 1", "--dir: 'inf' is not a number"},
        {"volume small.scene --exact 0x10", "--exact: '0x10' is not a number"},
        {"ray small.scene --from 0 0 -0x5 --dir 0 0 1", "--from: '-0x5' is not a number"},
        {"ray small.scene --from 0 0 -5 --to 0 0 nan", "--to: 'nan' is not a number"},
        {"view small.scene --frames 0x2", "--frames: '0x2' is not a whole number"},
        {"view small.scene --width 0x10", "--width: '0x10' is not a whole number"},
    };
    for (const auto& [command, message] : refused) {
        CAPTURE(command);
        Result bad = box.run("env -u DISPLAY -u WAYLAND_DISPLAY " + strahl(command));
        CHECK(bad.code == 2);
        CHECK_THAT(bad.err, Catch::StartsWith(std::string("strahl: error: ") + message));
    }
    CHECK(box.file_count() == 3);  // the scene, r.png and m.png
}

TEST_CASE("sizes are judged relative to the scene: a tiny up is an up, a flat scale is refused",
          "[cli]") {
    Sandbox box;
    const std::string scene = kSmallScene;
    box.write("plain.scene", scene);
    const std::string tiny = "up 0 1e-200 0";  // every ray NaN if the frame underflows
    std::string with_tiny = scene;
    with_tiny.replace(with_tiny.find("fov 50"), 6, tiny + " fov 50");
    box.write("tiny.scene", with_tiny);
    REQUIRE(box.run(strahl("render plain.scene -q -o plain.png")).code == 0);
    REQUIRE(box.run(strahl("render tiny.scene -q -o tiny.png")).code == 0);
    CHECK(box.read("tiny.png") == box.read("plain.png"));
    // Judged against 0, it measures "volume 0 ± 0", exit 0.
    box.write("flat.scene",
              std::string(kSmallScene) + "sphere { center 0 0 0  radius 1  scale 1e-200 1 1 }\n");
    for (const char* command : {"volume flat.scene", "render flat.scene -o flat.png"}) {
        CAPTURE(command);
        Result r = box.run(strahl(command));
        CHECK(r.code == 2);
        CHECK_THAT(r.err, Catch::StartsWith("flat.scene:10:34: error: the transform squashes the "
                                            "shape flat"));
        CHECK(r.out.empty());
    }
}

TEST_CASE("a region outside the image is exit 2", "[cli]") {
    Sandbox box;
    box.write("small.scene", kSmallScene);
    Result r = box.run(strahl("render small.scene -o r.png --region 0 0 41 30"));
    CHECK(r.code == 2);
    CHECK(r.err.find("--region") != std::string::npos);
    CHECK_FALSE(box.exists("r.png"));
}

TEST_CASE("the same bytes for any thread count", "[cli]") {
    Sandbox box;
    box.write("small.scene", kSmallScene);
    REQUIRE(box.run(strahl("render small.scene -o t1.png --threads 1 --spp 4 -q")).code == 0);
    REQUIRE(box.run(strahl("render small.scene -o t2.png --threads 2 --spp 4 -q")).code == 0);
    REQUIRE(box.run(strahl("render small.scene -o t7.png --threads 7 --spp 4 -q")).code == 0);
    CHECK(box.read("t1.png") == box.read("t2.png"));
    CHECK(box.read("t1.png") == box.read("t7.png"));
}

TEST_CASE("regions rendered apart and joined with oiiotool equal the full image", "[cli]") {
    Sandbox box;
    box.write("small.scene", kSmallScene);
    REQUIRE(box.run(strahl("render small.scene -o full.png -q")).code == 0);
    // Four uneven pieces, as a scheduler might hand them out.
    REQUIRE(box.run(strahl("render small.scene -o a.exr -q --region 0 0 25 13")).code == 0);
    REQUIRE(box.run(strahl("render small.scene -o b.exr -q --region 25 0 40 13")).code == 0);
    REQUIRE(box.run(strahl("render small.scene -o c.exr -q --region 0 13 17 30")).code == 0);
    REQUIRE(box.run(strahl("render small.scene -o d.exr -q --region 17 13 40 30")).code == 0);
    REQUIRE(box.run(strahl("render small.scene -o full.exr -q")).code == 0);
    // Each piece is black outside its data window, so the sum of the pieces is the picture.
    Result join = box.run("oiiotool a.exr b.exr --add c.exr --add d.exr --add -o joined.exr");
    INFO(join.err);
    REQUIRE(join.code == 0);
    Result diff = box.run("idiff -fail 0 -warn 0 full.exr joined.exr");
    INFO(diff.out);
    CHECK(diff.code == 0);
}

TEST_CASE("a progress bar appears when stderr is a terminal", "[cli]") {
    // `script` (util-linux) runs the command on a pseudo-terminal and records what it shows.
    Sandbox box;
    box.write("small.scene", kSmallScene);
    Result r = box.run("script -qec \"" + strahl("render small.scene -o p.png") + "\" /dev/null");
    REQUIRE(r.code == 0);
    CHECK(r.out.find("rendering [") != std::string::npos);
    CHECK(r.out.find("100%") != std::string::npos);
    CHECK(r.out.find("left") != std::string::npos);
    // --quiet: no bar even on a terminal.
    Result q =
        box.run("script -qec \"" + strahl("render small.scene -o q.png -q") + "\" /dev/null");
    REQUIRE(q.code == 0);
    CHECK(q.out.find("rendering [") == std::string::npos);
}

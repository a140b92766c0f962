// `strahl view` as a user and a script meet it: --help, exit 2 for a bad scene before any
// window, exit 1 with a hint without a display, and under a virtual display (xvfb-run) the
// refinement steps, the final screenshot against `strahl render`, reloading an edited scene,
// and a mouse click (sent by xdotool) explaining its pixel. Other commands never load GLFW or
// OpenGL.
#include <catch2/catch.hpp>
#include <regex>
#include <string>

#include "cli_sandbox.h"

using namespace cli_sandbox;

namespace {

// Four samples per pixel: three refinement steps (8x6 at 1 spp, 64x48 at 1 spp, at 4 spp).
const std::string kScene =
    mirror_and_glass_scene("image { width 64 height 48 samples 4 background 0.2 0.3 0.5 }");

const std::string kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY ";

/// `command` on a virtual screen of its own. Fails the test (never skips it) without xvfb-run.
std::string on_virtual_display(const Sandbox& box, const std::string& command) {
    Result which = box.run("command -v xvfb-run");
    INFO("xvfb-run is missing: install xvfb and xauth (tools/install-deps.sh)");
    REQUIRE(which.code == 0);
    return "xvfb-run -a -s '-screen 0 1024x768x24' " + command;
}

/// oiiotool's mean absolute difference of two images (it prints none when they are equal).
double mean_difference(const Sandbox& box, const std::string& a, const std::string& b) {
    Result diff = box.run("oiiotool " + a + " " + b + " --diff");
    INFO(diff.out << diff.err);
    std::smatch m;
    if (std::regex_search(diff.out, m, std::regex(R"(Mean error = ([0-9.eE+-]+))")))
        return std::stod(m[1]);
    REQUIRE(diff.out.find("PASS") != std::string::npos);
    return 0.0;
}

}  // namespace

TEST_CASE("view: --help lists every flag and the keys", "[view]") {
    Sandbox box;
    Result top = box.run(strahl("--help"));
    CHECK_THAT(top.out, Catch::Contains("view"));
    Result h = box.run(strahl("view --help"));
    REQUIRE(h.code == 0);
    for (const char* item :
         {"--width", "--height", "--spp", "--max-depth", "--threads", "--save-as", "--frames",
          "--screenshot", "left click", "explain the pixel's ray", "orbit", "pan", "zoom",
          "camera statement", "reload", "thickness", "Esc", "strahl render"})
        CHECK_THAT(h.out, Catch::Contains(item));
}

TEST_CASE("view: a bad scene or flag is exit 2 before any window opens", "[view]") {
    Sandbox box;
    box.write("bad.scene", "perspective { eye 0 0 -1 look_at 0 0 0 }\nsphere { radius -1 }\n");
    // No display either: getting as far as the window would be exit 1.
    Result r = box.run(kNoDisplay + strahl("view bad.scene"));
    CHECK(r.code == 2);
    CHECK(r.err.rfind("bad.scene:2:", 0) == 0);
    CHECK_THAT(r.err, Catch::Contains(": error: "));
    box.write("good.scene", kScene);
    CHECK(box.run(kNoDisplay + strahl("view good.scene --screenshot shot.xyz")).code == 2);
    CHECK(box.run(kNoDisplay + strahl("view good.scene --frames 0")).code == 2);
    CHECK(box.run(kNoDisplay + strahl("view missing.scene")).code == 2);
}

TEST_CASE("view: without a display it is exit 1 with a hint, not a crash", "[view]") {
    Sandbox box;
    box.write("x.scene", kScene);
    Result r = box.run(kNoDisplay + strahl("view x.scene"));
    CHECK(r.code == 1);
    CHECK_THAT(r.err, Catch::Contains("strahl: error: cannot open a window"));
    CHECK_THAT(r.err, Catch::Contains("strahl render x.scene"));
    CHECK_FALSE(box.exists("x-view.png"));
}

TEST_CASE("view: other commands never load GLFW or OpenGL", "[view]") {
    Sandbox box;
    box.write("x.scene", kScene);
    // The dynamic loader lists every library it opens. A render to EXR loads the image module
    // (whose OpenImageIO brings GLVND's dispatch library along), never the window module or GLFW.
    Result r = box.run("LD_DEBUG=files " + strahl("render x.scene -o x.exr --quiet"));
    REQUIRE(r.code == 0);
    CHECK_THAT(r.err, Catch::Contains("libstrahl-io.so"));
    CHECK_THAT(r.err, !Catch::Contains("libstrahl-preview"));
    CHECK_THAT(r.err, !Catch::Contains("libglfw"));
    CHECK_THAT(r.err, !Catch::Contains("libOpenGL"));
    // Start-up itself loads no graphics library at all.
    Result v = box.run("LD_DEBUG=files " + strahl("--version"));
    REQUIRE(v.code == 0);
    CHECK_THAT(v.err, !Catch::Contains("libGL"));
    CHECK_THAT(v.err, !Catch::Contains("libX11"));
}

TEST_CASE("view: the last refinement step equals strahl render", "[view]") {
    Sandbox box;
    box.write("small.scene", kScene);
    Result v = box.run(
        on_virtual_display(box, strahl("view small.scene --frames 10 --screenshot shot.png")));
    INFO(v.err);
    REQUIRE(v.code == 0);
    CHECK_THAT(v.out, Catch::Contains("wrote shot.png (64x48, 4 spp)"));
    REQUIRE(box.run(strahl("render small.scene -o ref.png --quiet")).code == 0);
    CHECK(mean_difference(box, "shot.png", "ref.png") <= 0.03);
}

TEST_CASE("view: --frames stops after that many refinement steps", "[view]") {
    Sandbox box;
    box.write("small.scene", kScene);
    Result coarse =
        box.run(on_virtual_display(box, strahl("view small.scene --frames 1 --screenshot a.png")));
    INFO(coarse.err);
    REQUIRE(coarse.code == 0);
    CHECK_THAT(coarse.out, Catch::Contains("wrote a.png (8x6, 1 spp)"));  // an eighth per side
    Result one =
        box.run(on_virtual_display(box, strahl("view small.scene --frames 2 --screenshot b.png")));
    REQUIRE(one.code == 0);
    CHECK_THAT(one.out, Catch::Contains("wrote b.png (64x48, 1 spp)"));
}

TEST_CASE("view: its numbers are plain decimal", "[view]") {
    Sandbox box;
    box.write("small.scene", kScene);
    // CLI11 alone reads a leading zero as octal: this would be an 8x10 image.
    Result v = box.run(on_virtual_display(
        box, strahl("view small.scene --width 010 --height 012 --frames 02 --screenshot a.png")));
    INFO(v.err);
    REQUIRE(v.code == 0);
    CHECK_THAT(v.out, Catch::Contains("wrote a.png (10x12, 1 spp)"));
}

TEST_CASE("view: a line that cannot reach stdout is exit 1", "[view]") {
    Sandbox box;
    box.write("small.scene", kScene);
    Result v = box.run(on_virtual_display(
        box,
        "sh -c \"" + strahl("view small.scene --frames 1 --screenshot a.png") + " >/dev/full\""));
    CHECK(v.code == 1);
    CHECK_THAT(v.err, Catch::Contains("strahl: error: cannot write to standard output"));
}

TEST_CASE("view: an edit with an error is reported and the viewer keeps running", "[view]") {
    Sandbox box;
    box.write("live.scene", kScene);
    // Start the viewer, wait until it has read the scene (its window module is loaded after
    // that), break the file, wait for the diagnostic, then stop the viewer: `kill` succeeding
    // shows it was still running.
    box.write("watch.sh",
              strahl("view live.scene") +
                  " 2>err.txt &\n"
                  "pid=$!\n"
                  "for i in $(seq 100); do\n"
                  "    grep -q libstrahl-preview /proc/$pid/maps 2>/dev/null && break; sleep 0.1\n"
                  "done\n"
                  "echo 'sphere { radius -1 }' >> live.scene\n"
                  "for i in $(seq 100); do grep -q error: err.txt && break; sleep 0.1; done\n"
                  "kill $pid && echo still-running\n"
                  "wait $pid\n"
                  "cat err.txt\n");
    Result r = box.run(on_virtual_display(box, "sh watch.sh"));
    INFO(r.out << r.err);
    CHECK_THAT(r.out, Catch::Contains("still-running"));
    CHECK_THAT(r.out, Catch::Contains("live.scene:10:"));
    CHECK_THAT(r.out, Catch::Contains(": error: "));
}

TEST_CASE("view: a click explains its pixel as strahl ray --pixel does, a drag does not",
          "[view]") {
    Sandbox box;
    box.write("live.scene", kScene);
    {
        Result which = box.run("command -v xdotool");
        INFO("xdotool is missing: install it (tools/install-deps.sh)");
        REQUIRE(which.code == 0);
    }
    // The window shows the 64x48 image enlarged; pixel (10, 30) is at the same fraction of the
    // window's size, whatever size the window got. The click goes first, while the camera is
    // the scene's; then a drag, which orbits and must print nothing. (The pixel looks at the
    // floor plane: its line also leaves at infinity.)
    box.write(
        "click.sh",
        strahl("view live.scene") +
            " >out.txt 2>err.txt &\n"
            "pid=$!\n"
            // Once the title shows a step (" spp"), the window is mapped and polled.
            "for i in $(seq 300); do\n"
            "    wid=$(xdotool search --onlyvisible --name 'strahl view.* spp' 2>/dev/null | "
            "head -n 1)\n"
            "    [ -n \"$wid\" ] && break; sleep 0.1\n"
            "done\n"
            "eval $(xdotool getwindowgeometry --shell $wid)\n"
            "x=$(( (2 * 10 + 1) * WIDTH / 128 )); y=$(( (2 * 30 + 1) * HEIGHT / 96 ))\n"
            "xdotool mousemove --window $wid $x $y click 1\n"
            "for i in $(seq 200); do grep -q 'as rendered' out.txt && break; sleep 0.1; done\n"
            "xdotool mousedown 1 mousemove_relative 40 0 mousemove_relative 40 10 mouseup 1\n"
            "sleep 1\n"
            "kill $pid && echo still-running\n"
            "wait $pid\n");
    Result r = box.run(on_virtual_display(box, "sh click.sh"));
    INFO(r.out << r.err << box.read("err.txt"));
    CHECK_THAT(r.out, Catch::Contains("still-running"));
    std::string shown = box.read("out.txt");
    Result ray = box.run(strahl("ray live.scene --pixel 10 30"));
    REQUIRE(ray.code == 0);
    CHECK(shown == ray.out);
}

// Ctrl-C during a render: strahl stops within a second with exit code 130, writes nothing (an
// earlier image of the same name is untouched), or with --save-partial the finished tiles.
#include <catch2/catch.hpp>

#include "cli_sandbox.h"

using namespace cli_sandbox;

namespace {

const char* kSlowScene = R"(
image { width 640 height 480 samples 256 }
perspective { eye 0 1 -4  look_at 0 0.5 0  fov 50 }
point_light { position 3 5 -3 }
material "glass" { color 1 1 1 diffuse 0 transparency 0.9 ior 1.5 reflect 0.1 }
plane { point 0 0 0 normal 0 1 0 }
sphere { center -0.6 0.5 0 radius 0.5 material "glass" }
sphere { center 0.6 0.5 -0.5 radius 0.5 material "glass" }
)";

/// A script that starts the render, interrupts it after `delay` seconds, and prints the exit
/// code and how many milliseconds the process took to stop.
std::string interrupted_run(const Sandbox& box, const std::string& args, double delay) {
    box.write("interrupt.sh", strahl(args) + " &\npid=$!\nsleep " + std::to_string(delay) +
                                  "\nstart=$(date +%s%N)\nkill -INT $pid\nwait $pid\ncode=$?\n"
                                  "echo \"$code $(( ($(date +%s%N) - start) / 1000000 ))\"\n");
    return "sh interrupt.sh";
}

}  // namespace

TEST_CASE("interrupt: Ctrl-C stops a render at once and writes nothing", "[interrupt]") {
    Sandbox box;
    box.write("slow.scene", kSlowScene);
    box.write("old.png", "an older image");
    Result r = box.run(interrupted_run(box, "render slow.scene -o old.png -q", 0.8));
    int code = -1, ms = -1;
    REQUIRE(std::sscanf(r.out.c_str(), "%d %d", &code, &ms) == 2);
    CHECK(code == 130);
    CHECK(ms < 1000);
    CHECK(box.read("old.png") == "an older image");
    CHECK_THAT(r.err, Catch::Contains("interrupted: nothing written"));
}

TEST_CASE("interrupt: --save-partial writes the finished tiles", "[interrupt]") {
    Sandbox box;
    box.write("slow.scene", kSlowScene);
    Result r =
        box.run(interrupted_run(box, "render slow.scene -o part.png -q --save-partial", 0.8));
    int code = -1, ms = -1;
    REQUIRE(std::sscanf(r.out.c_str(), "%d %d", &code, &ms) == 2);
    CHECK(code == 130);
    CHECK(box.exists("part.png"));
    CHECK_THAT(r.err, Catch::Contains("wrote the finished tiles to part.png"));
}

TEST_CASE("interrupt: Ctrl-C stops a volume estimate at once and prints nothing",
          "[interrupt][volume]") {
    Sandbox box;
    // 8192 rays a side, 64 views of 64 lattices: hours of work, so only Ctrl-C can end it in
    // time; a row of 8192 rays takes milliseconds, so the stop is quick.
    box.write("solid.scene",
              "sphere { center 0 0 0 radius 1 }\ntorus { center 3 0 0 axis 0 1 0 "
              "major 1 minor 0.3 }\n");
    box.write("old.png", "an older map");
    Result r = box.run(interrupted_run(
        box,
        "volume solid.scene --rays 8192 --views 64 --replicas 64 --map old.png --json "
        ">report.txt",
        0.8));
    int code = -1, ms = -1;
    REQUIRE(std::sscanf(r.out.c_str(), "%d %d", &code, &ms) == 2);
    CHECK(code == 130);
    CHECK(ms < 1000);
    CHECK(box.read("old.png") == "an older map");
    CHECK(box.read("report.txt").empty());
    CHECK_THAT(r.err, Catch::Contains("interrupted: nothing written"));
}

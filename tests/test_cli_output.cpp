// No lost output: an image that exists stays byte for byte as it was whenever strahl fails,
// whether the flags, the scene or the output name are bad or the write itself breaks off,
// and no half-written or temporary file is left behind.
#include <catch2/catch.hpp>
#include <string>

#include "cli_sandbox.h"

using namespace cli_sandbox;

namespace {

const char* kScene =
    "image { width 160 height 120 }\n"
    "perspective { eye 0 0 -5 look_at 0 0 0 }\n"
    "point_light { position 2 3 -4 }\n"
    "sphere { center 0 0 0 radius 1 }\n";

const std::string kOld = "an older image, not to be lost";

}  // namespace

TEST_CASE("output: a failed command leaves an existing image as it was", "[output]") {
    Sandbox box;
    box.write("s.scene", kScene);
    box.write("bad.scene", "perspective { eye 0 0 -5 look_at 0 0 0 }\nsphere { radius -1 }\n");
    for (const char* name : {"old.png", "old.exr", "old.xyz", "map.png", "shot.png"})
        box.write(name, kOld);
    const char* commands[] = {
        "render s.scene -o old.png --spp 0",  // a bad flag
        "render bad.scene -o old.png",        // a bad scene
        "render missing.scene -o old.exr",    // no scene
        "render s.scene -o old.xyz",          // an unknown format
        "render s.scene -o nowhere/old.png",  // a folder that is not there
        "render s.scene -o old.png --region 0 0 999 10",
        "volume bad.scene --map map.png",
        "volume s.scene --map map.png --rays 1",
        "view bad.scene --screenshot shot.png",  // refused before a window opens
    };
    for (const char* command : commands) {
        CAPTURE(command);
        Result r = box.run(strahl(command));
        CHECK(r.code == 2);
        for (const char* name : {"old.png", "old.exr", "old.xyz", "map.png", "shot.png"})
            CHECK(box.read(name) == kOld);
        CHECK(box.file_count() == 7);  // the two scenes and the five old files, nothing else
    }
}

TEST_CASE("output: a write that breaks off keeps the old image and leaves no temporary file",
          "[output]") {
    Sandbox box;
    box.write("s.scene", kScene);
    const char* olds[] = {"old.png", "old.jpg", "old.tif", "old.exr", "map.png"};
    for (const char* name : olds) box.write(name, kOld);
    // A file-size limit of 1 KB makes every write fail part-way, as a full disk would. Before
    // images were encoded in memory, PNG reported success for the cut-off file (which then
    // replaced the old one) and libjpeg ended the process, leaving its temporary file behind.
    // strahl must report it (exit 1), not be killed by SIGXFSZ.
    for (const char* command : {"render s.scene -q -o old.png", "render s.scene -q -o old.jpg",
                                "render s.scene -q -o old.tif", "render s.scene -q -o old.exr",
                                "volume s.scene -q --map map.png"}) {
        CAPTURE(command);
        Result r = box.run("(ulimit -f 1 && " + strahl(command) + ")");
        CHECK(r.code == 1);
        CHECK_THAT(r.err, Catch::StartsWith("strahl: error: cannot write"));
        for (const char* name : olds) CHECK(box.read(name) == kOld);
        CHECK(box.file_count() == 6);  // no temporary file left
    }
    // Without the limit the same commands replace the old files whole.
    REQUIRE(box.run(strahl("render s.scene -q -o old.png")).code == 0);
    CHECK(box.read("old.png").substr(1, 3) == "PNG");
    CHECK(box.file_count() == 6);
}

TEST_CASE("output: a report that cannot reach stdout is exit 1 with the reason", "[output]") {
    Sandbox box;
    box.write("s.scene", kScene);
    // 60 spheres on the ray's line: its explanation is far beyond the 4 KB stdout buffer, so
    // the write fails inside the report, not only in the last flush.
    std::string row = kScene;
    for (int i = 0; i < 60; ++i)
        row += "sphere { center 0 0 " + std::to_string(2 * i + 3) + " radius 0.5 }\n";
    box.write("row.scene", row);
    const char* commands[] = {
        "render s.scene -o a.png",  // the summary line
        "render s.scene -o a.png --stats",
        "volume s.scene --rays 64",
        "volume s.scene --rays 64 --json",
        "volume s.scene --rays 64 --convergence csv",
        "ray s.scene --from 0 0 -5 --dir 0 0 1",
        "ray s.scene --from 0 0 -5 --dir 0 0 1 --json",
        "ray row.scene --from 0 0 -5 --dir 0 0 1",
        "ray row.scene --from 0 0 -5 --dir 0 0 1 --json",
        "render --help",
        "--version",
    };
    for (const char* command : commands) {
        CAPTURE(command);
        Result fine = box.run(strahl(command));
        REQUIRE(fine.code == 0);
        REQUIRE_FALSE(fine.out.empty());
        if (std::string(command).find("row.scene") != std::string::npos)
            CHECK(fine.out.size() > 8192);
        Result full = box.run("( " + strahl(command) + " >/dev/full)");
        CHECK(full.code == 1);
        CHECK(full.err ==
              "strahl: error: cannot write to standard output: No space left on "
              "device\n");
        Result closed = box.run("( " + strahl(command) + " >&-)");
        CHECK(closed.code == 1);
        CHECK_THAT(closed.err, Catch::StartsWith("strahl: error: cannot write to standard output"));
    }
    // -q prints nothing, so there is nothing to fail.
    CHECK(box.run("( " + strahl("render s.scene -o a.png -q") + " >/dev/full)").code == 0);
    CHECK(box.run("( " + strahl("volume s.scene --rays 64 -q") + " >/dev/full)").code == 0);
}

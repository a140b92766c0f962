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

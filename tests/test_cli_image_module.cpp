// Which commands load the image module (io/save_image.h): a render, thickness map or window
// save to PNG, PPM or PFM loads neither it nor OpenImageIO; the other formats load it, and
// without it fail with the module's path named and no file left.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "cli_sandbox.h"

using namespace cli_sandbox;
namespace fs = std::filesystem;

namespace {

const char* kScene =
    "image { width 32 height 24 }\n"
    "perspective { eye 0 0 -5 look_at 0 0 0 }\n"
    "point_light { position 2 3 -4 }\n"
    "sphere { center 0 0 0 radius 1 }\n";

/// The executable alone in the sandbox's bin/, without the module the build has beside it.
std::string lone_strahl(const Sandbox& box) {
    fs::create_directory(box.dir / "bin");
    fs::copy_file(STRAHL_EXECUTABLE, box.dir / "bin" / "strahl");
    return "bin/strahl";
}

}  // namespace

TEST_CASE("image module: PNG, PPM and PFM load no image library", "[module]") {
    Sandbox box;
    box.write("x.scene", kScene);
    // The dynamic loader names every library it opens.
    for (std::string command :
         {"render x.scene -o x.png", "render x.scene -o x.ppm", "render x.scene -o x.pfm",
          "render x.scene --aov depth -o d.png", "volume x.scene --map m.png --map-size 16"}) {
        INFO(command);
        Result r = box.run("LD_DEBUG=files " + strahl(command + " --quiet"));
        REQUIRE(r.code == 0);
        CHECK_THAT(r.err, Catch::Contains("libpng16"));  // the log is there
        CHECK_THAT(r.err, !Catch::Contains("libstrahl-io"));
        CHECK_THAT(r.err, !Catch::Contains("libOpenImageIO"));
    }
    // The other formats do load it.
    for (std::string ext : {"exr", "jpg", "tif", "hdr"}) {
        INFO(ext);
        Result r = box.run("LD_DEBUG=files " + strahl("render x.scene --quiet -o x." + ext));
        REQUIRE(r.code == 0);
        CHECK_THAT(r.err, Catch::Contains("libstrahl-io.so"));
        CHECK_THAT(r.err, Catch::Contains("libOpenImageIO"));
    }
}

TEST_CASE("image module: without it, strahl writes its own formats and refuses the rest",
          "[module]") {
    Sandbox box;
    box.write("x.scene", kScene);
    const std::string lone = "./" + lone_strahl(box);
    for (std::string ext : {"png", "ppm", "pfm"}) {
        INFO(ext);
        Result r = box.run(lone + " render x.scene --quiet -o lone." + ext);
        CHECK(r.code == 0);
        CHECK(r.err.empty());
        // The same bytes as the build's strahl, module beside it.
        REQUIRE(box.run(strahl("render x.scene --quiet -o built." + ext)).code == 0);
        CHECK(box.read("lone." + ext) == box.read("built." + ext));
    }
    const size_t files = box.file_count();
    Result r = box.run(lone + " render x.scene --quiet -o x.exr");
    CHECK(r.code == 1);
    CHECK_THAT(r.err, Catch::StartsWith("strahl: error: cannot load the image module '"));
    CHECK_THAT(r.err, Catch::Contains("libstrahl-io.so"));
    CHECK(box.file_count() == files);  // no image, no temporary file
}

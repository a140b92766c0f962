// tools/spd-balls and tools/spd-rings, SPD's generators written anew: at the sizes shipped in
// scenes/spd/ they write those files byte for byte, and at other sizes the counts SPD's
// formulas give.
#include <catch2/catch.hpp>
#include <string>

#include "cli_sandbox.h"

using namespace cli_sandbox;

namespace {

std::string tool(const std::string& name, const std::string& args) {
    return "'" STRAHL_SOURCE_DIR "/tools/" + name + "' " + args;
}

std::string shipped(const Sandbox& box, const std::string& name) {
    return box.read(std::string(STRAHL_SOURCE_DIR "/scenes/spd/") + name);
}

size_t lines_starting(const std::string& text, const std::string& prefix) {
    size_t n = 0;
    for (size_t at = 0; at < text.size();) {
        if (text.compare(at, prefix.size(), prefix) == 0) ++n;
        size_t end = text.find('\n', at);
        if (end == std::string::npos) break;
        at = end + 1;
    }
    return n;
}

}  // namespace

TEST_CASE("spd-balls writes the shipped balls-s3 and balls-s4, NFF and POV-Ray", "[cli]") {
    Sandbox box;
    for (const std::string size : {"3", "4"}) {
        INFO("size " << size);
        Result nff = box.run(tool("spd-balls", size));
        Result pov = box.run(tool("spd-balls", "-s " + size + " --pov"));
        REQUIRE(nff.code == 0);
        REQUIRE(pov.code == 0);
        CHECK(nff.out == shipped(box, "balls-s" + size + ".nff"));
        CHECK(pov.out == shipped(box, "balls-s" + size + ".pov"));
    }
}

TEST_CASE("spd-balls: sum of 9^k spheres and one floor at any size", "[cli]") {
    Sandbox box;
    Result r = box.run(tool("spd-balls", "2"));
    REQUIRE(r.code == 0);
    const std::string& b2 = r.out;
    CHECK(lines_starting(b2, "s ") == 1 + 9 + 81);
    CHECK(lines_starting(b2, "p 4") == 1);
    Result b0 = box.run(tool("spd-balls", "0 --pov"));
    REQUIRE(b0.code == 0);
    CHECK(lines_starting(b0.out, "sphere {") == 1);
    CHECK(box.run(tool("spd-balls", "-1")).code == 2);
    CHECK(box.run(tool("spd-balls", "3 -s 4")).code == 2);
}

TEST_CASE("spd-rings writes the shipped rings-s3 and rings-s7", "[cli]") {
    Sandbox box;
    for (const std::string size : {"3", "7"}) {
        INFO("size " << size);
        Result r = box.run(tool("spd-rings", size));
        REQUIRE(r.code == 0);
        CHECK(r.out == shipped(box, "rings-s" + size + ".nff"));
    }
}

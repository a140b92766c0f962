// How strahl loads its image module (io/image_module.cpp): the libraries the build listed
// beside it first, leaves first, then the module; and with the list missing or stale, the
// module alone, as any library loads.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_sandbox.h"

using namespace cli_sandbox;
namespace fs = std::filesystem;

namespace {

const char* kScene =
    "image { width 32 height 24 }\n"
    "perspective { eye 0 0 -5 look_at 0 0 0 }\n"
    "point_light { position 2 3 -4 }\n"
    "sphere { center 0 0 0 radius 1 }\n";

const fs::path kBuildDir = fs::path(STRAHL_EXECUTABLE).parent_path();

/// Where the dynamic loader's log (LD_DEBUG=files) first names a library, by path or by name.
size_t opened_at(const std::string& log, const std::string& library) {
    return log.find(library);
}

/// A copy of the executable and the module in the sandbox, the list beside it as given (none
/// when empty), so that tests can change the list without touching the build's.
std::string copy_of_strahl(const Sandbox& box, const std::string& list) {
    fs::create_directory(box.dir / "bin");
    fs::copy_file(STRAHL_EXECUTABLE, box.dir / "bin" / "strahl");
    fs::copy_file(kBuildDir / "libstrahl-io.so", box.dir / "bin" / "libstrahl-io.so");
    if (!list.empty()) box.write("bin/libstrahl-io.so.deps", list);
    return "bin/strahl";
}

}  // namespace

TEST_CASE("image module: the build lists the libraries it loads, leaves first", "[module]") {
    std::ifstream in(kBuildDir / "libstrahl-io.so.deps");
    REQUIRE(in);
    std::vector<std::string> list;
    for (std::string line; std::getline(in, line);) list.push_back(line);
    auto position = [&](const std::string& name) {
        return std::find_if(list.begin(), list.end(),
                            [&](const std::string& path) {
                                return fs::path(path).filename().string().rfind(name, 0) == 0;
                            }) -
               list.begin();
    };
    // Hundreds, OpenImageIO among them after the library of its own that it needs.
    CHECK(list.size() > 100);
    const auto library = position("libOpenImageIO.so");
    const auto util = position("libOpenImageIO_Util.so");
    REQUIRE(library < static_cast<std::ptrdiff_t>(list.size()));
    CHECK(util < library);
    for (const std::string& path : list) {
        INFO(path);
        CHECK(fs::path(path).is_absolute());
    }
}

TEST_CASE("image module: its libraries are opened before it", "[module]") {
    Sandbox box;
    box.write("x.scene", kScene);
    Result r = box.run("LD_DEBUG=files " + strahl("render x.scene -o x.png --quiet"));
    REQUIRE(r.code == 0);
    // Loaded with the module, OpenImageIO would be opened as the module's first dependency.
    const size_t library = opened_at(r.err, "libOpenImageIO.so");
    const size_t module = opened_at(r.err, "libstrahl-io.so");
    REQUIRE(library != std::string::npos);
    REQUIRE(module != std::string::npos);
    CHECK(library < module);
}

TEST_CASE("image module: without its list, or with a stale one, it loads as before", "[module]") {
    const std::string list =
        GENERATE(as<std::string>{}, "", "/nowhere/libgone.so.1\n\nnot a path\n");
    Sandbox box;
    box.write("x.scene", kScene);
    Result r = box.run("./" + copy_of_strahl(box, list) + " render x.scene -o x.png --quiet");
    INFO(r.err);
    CHECK(r.code == 0);
    CHECK(r.err.empty());
    CHECK(box.exists("x.png"));
}

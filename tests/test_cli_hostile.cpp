// Hostile input through the command line (docs/hardening.md): every file in tests/data/hostile/
// with a NAME.expected must make `strahl render` exit 2 with exactly that message and create
// no file, and so must files that cannot be read, inputs nested 100000 deep and requests too
// large for the machine.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_sandbox.h"

using namespace cli_sandbox;
namespace fs = std::filesystem;

namespace {

const fs::path kHostile = fs::path(STRAHL_SOURCE_DIR) / "tests" / "data" / "hostile";

const char* kScene =
    "image { width 32 height 24 }\n"
    "perspective { eye 0 0 -5 look_at 0 0 0 }\n"
    "sphere { center 0 0 0 radius 1 }\n";

std::vector<std::string> names_in(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::string without_trailing_newlines(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    return s;
}

/// Renders `file` from inside `dir` (so messages name it relative to there) into the sandbox.
Result render_in(const Sandbox& box, const fs::path& dir, const std::string& file,
                 const std::string& flags = "") {
    return box.run(
        "(cd '" + dir.string() + "' && " +
        strahl("render '" + file + "' -q -o '" + (box.dir / "out.png").string() + "' " + flags) +
        ")");
}

/// A refusal: exit 2, one message, nothing written.
void check_refused(const Sandbox& box, const Result& r, const std::string& message) {
    CHECK(r.code == 2);
    CHECK(without_trailing_newlines(r.err) == message);
    CHECK(r.out.empty());
    CHECK(box.file_count() == 0);
}

}  // namespace

TEST_CASE("hostile: every hostile file is refused with its expected message", "[hostile]") {
    const std::vector<std::string> before = names_in(kHostile);
    size_t checked = 0;
    for (const std::string& name : before) {
        if (!name.ends_with(".expected")) continue;
        // The input is the one other file with the same stem (helpers have no .expected).
        std::string stem = name.substr(0, name.size() - std::string(".expected").size());
        std::string input;
        for (const std::string& other : before)
            if (other != name && fs::path(other).stem().string() == stem) input = other;
        INFO("file: " << stem);
        REQUIRE(!input.empty());
        const std::string expected = test_files::read_text(kHostile / name);
        Sandbox box;
        check_refused(box, render_in(box, kHostile, input), without_trailing_newlines(expected));
        ++checked;
    }
    CHECK(checked >= 60);
    CHECK(names_in(kHostile) == before);  // no temporary or output file left behind
}

TEST_CASE("hostile: missing, unreadable and special files", "[hostile]") {
    Sandbox box;
    fs::path inputs = box.dir / "in";
    fs::create_directories(inputs);
    auto render = [&](const std::string& file) { return render_in(box, inputs, file); };
    auto in_box = [&](const std::string& name, const std::string& text) {
        std::ofstream(inputs / name) << text;
    };
    // Only the inputs folder may hold anything: the sandbox itself must stay empty.
    auto refused = [&](const Result& r, const std::string& message) {
        CHECK(r.code == 2);
        CHECK(without_trailing_newlines(r.err) == message);
        CHECK_FALSE(box.exists("out.png"));
    };

    refused(render("missing.scene"),
            "missing.scene: error: cannot open scene file 'missing.scene': No such file or "
            "directory");
    refused(render("missing.stl"),
            "missing.stl: error: cannot read mesh file: No such file or directory");

    fs::create_directories(inputs / "folder.scene");
    refused(render("folder.scene"),
            "folder.scene: error: cannot open scene file 'folder.scene': Is a directory");
    fs::create_directories(inputs / "folder.off");
    refused(render("folder.off"), "folder.off: error: cannot read mesh file: Is a directory");

    // A pipe blocks whoever opens it until a writer comes; /dev/zero never ends. Both were
    // read before these checks, so a regression hangs here rather than passing.
    REQUIRE(::mkfifo((inputs / "pipe.scene").c_str(), 0600) == 0);
    refused(render("pipe.scene"),
            "pipe.scene: error: cannot open scene file 'pipe.scene': not a regular file (a "
            "device, pipe or socket)");
    REQUIRE(::mkfifo((inputs / "pipe.ply").c_str(), 0600) == 0);
    refused(render("pipe.ply"),
            "pipe.ply: error: cannot read mesh file: not a regular file (a device, pipe or "
            "socket)");
    in_box("zero.scene", std::string(kScene) + "include \"/dev/zero\"\n");
    refused(render("zero.scene"),
            "zero.scene:4:1: error: cannot open included file '/dev/zero': not a regular file (a "
            "device, pipe or socket)");
    fs::create_symlink("/dev/zero", inputs / "zero.stl");
    in_box("zero_mesh.scene", std::string(kScene) + "mesh { file \"zero.stl\" }\n");
    refused(render("zero_mesh.scene"),
            "zero_mesh.scene:4:13: error: cannot open mesh file 'zero.stl': not a regular file");

    // Permissions do not stop root, so as root the unreadable files are only reported.
    in_box("locked.scene", kScene);
    in_box("locked.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    fs::permissions(inputs / "locked.scene", fs::perms::none);
    fs::permissions(inputs / "locked.obj", fs::perms::none);
    if (::geteuid() == 0) {
        WARN("running as root: files with mode 000 are readable, so that case is not tested");
    } else {
        refused(render("locked.scene"),
                "locked.scene: error: cannot open scene file 'locked.scene': Permission denied");
        refused(render("locked.obj"),
                "locked.obj: error: cannot read mesh file: Permission denied");
    }
    fs::permissions(inputs / "locked.scene", fs::perms::owner_all);
    fs::permissions(inputs / "locked.obj", fs::perms::owner_all);
}

TEST_CASE("hostile: nesting 100000 deep is an error, not a stack overflow", "[hostile]") {
    Sandbox box;
    const int kLevels = 100000;
    std::string csg = "perspective { eye 0 0 -5 look_at 0 0 0 }\n";
    for (int i = 0; i < kLevels; ++i) csg += "union { ";
    csg += "sphere { center 0 0 0 radius 1 }";
    for (int i = 0; i < kLevels; ++i) csg += " }";
    box.write("deep_csg.scene", csg + "\n");
    Result r = box.run(strahl("render deep_csg.scene -q -o out.png"));
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::StartsWith("deep_csg.scene:2:") &&
                          Catch::Contains("nested too deeply (more than 64"));
    CHECK_FALSE(box.exists("out.png"));

    // Unclosed: the parser must give up at the limit, not at the end of the text.
    box.write("open_blocks.scene", std::string(static_cast<size_t>(kLevels), '{'));
    r = box.run(strahl("render open_blocks.scene -q -o out.png"));
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::StartsWith("open_blocks.scene:1:"));

    // A chain of includes, each file including the next.
    for (int i = 0; i < 100; ++i)
        box.write("chain" + std::to_string(i) + ".scene",
                  (i == 0 ? std::string("perspective { eye 0 0 -5 look_at 0 0 0 }\n") : "") +
                      "include \"chain" + std::to_string(i + 1) + ".scene\"\n");
    r = box.run(strahl("render chain0.scene -q -o out.png"));
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("error: includes are nested more than 32"));

    // 100000 transform steps in one shape compose into one map: loads, and renders.
    std::string steps =
        "image { width 8 height 8 }\nperspective { eye 0 0 -5 look_at 0 0 0 }\n"
        "sphere { center 0 0 0 radius 1\n";
    for (int i = 0; i < kLevels; ++i) steps += "  translate 0 0 0\n";
    box.write("steps.scene", steps + "}\n");
    r = box.run(strahl("render steps.scene -q -o steps.png"));
    CHECK(r.code == 0);
    CHECK(r.err.empty());
}

TEST_CASE("hostile: requests too large are refused at once", "[hostile][limits]") {
    Sandbox box;
    box.write("s.scene", kScene);
    auto start = std::chrono::steady_clock::now();
    Result r = box.run(strahl("render s.scene --width 100000 --height 100000 -o big.png"));
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("--width") && Catch::Contains("16384"));
    CHECK(seconds < 5.0);  // a generous bound: it is refused before the scene is read
    CHECK_FALSE(box.exists("big.png"));

    for (const char* flags : {"--spp 1025", "--max-depth 17", "--threads 0", "--height 0"}) {
        CAPTURE(flags);
        r = box.run(strahl(std::string("render s.scene -o big.png ") + flags));
        CHECK(r.code == 2);
        CHECK_FALSE(box.exists("big.png"));
    }
    for (const char* flags :
         {"--rays 65537", "--map-size 16385", "--views 65", "--replicas 65", "--margin nan",
          "--distance inf", "--exact nan", "--exact -1", "--dir 0 0 0", "--dir nan 1 0"}) {
        CAPTURE(flags);
        r = box.run(strahl(std::string("volume s.scene ") + flags));
        CHECK(r.code == 2);
        CHECK(r.out.empty());
    }
    for (const char* flags : {"--from nan 0 0 --dir 1 0 0", "--from 0 0 -5 --dir inf 0 0",
                              "--from 0 0 -5 --to 1e300 0 0"}) {
        CAPTURE(flags);
        r = box.run(strahl(std::string("ray s.scene ") + flags));
        CHECK(r.code == 2);
        CHECK(r.out.empty());
    }
}

TEST_CASE("hostile: an image larger than the memory this process may use is refused",
          "[hostile][limits]") {
    Sandbox box;
    box.write("s.scene", kScene);
    // The budget is physical memory lowered by ulimit -d, which a test can set. Sanitizer
    // runtimes reserve terabytes of address space and cannot start under such a limit.
    const std::string limit = "ulimit -d 2000000 && ";  // 2 GB, in kilobytes
    if (box.run(limit + strahl("--version")).code != 0) {
        WARN("strahl does not start under ulimit -d (a sanitizer build?): not tested");
        return;
    }
    auto start = std::chrono::steady_clock::now();
    Result r = box.run(limit + strahl("render s.scene --width 16384 --height 16384 -o big.exr"));
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    CHECK(r.code == 2);
    CHECK(without_trailing_newlines(r.err) ==
          "strahl: error: a 16384x16384 image needs about 6.4 GB of memory, more than the 2.0 GB "
          "this process may use (the data-size limit, ulimit -d); lower --width and --height, "
          "or render it in pieces with --region");
    CHECK(seconds < 5.0);
    CHECK_FALSE(box.exists("big.exr"));
    // A region of it that fits is fine.
    r = box.run(limit + strahl("render s.scene --width 16384 --height 16384 --region 0 0 64 64 "
                               "-q -o part.exr"));
    CHECK(r.code == 0);
    CHECK(box.exists("part.exr"));

    r = box.run(limit + strahl("volume s.scene --map-size 16384 --map map.png -q"));
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("16384x16384 thickness map needs about"));
    CHECK_FALSE(box.exists("map.png"));
}

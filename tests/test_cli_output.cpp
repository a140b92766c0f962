// No lost output: an image that exists stays byte for byte as it was whenever strahl fails,
// whether the flags, the scene or the output name are bad or the write itself breaks off,
// and no half-written or temporary file is left behind. A write replaces what a write in place
// would: through symbolic links, keeping the file's mode. An output that cannot be made is
// found before any work, and a report that cannot reach stdout is a failure.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "cli_sandbox.h"

namespace fs = std::filesystem;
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
    const char* olds[] = {"old.png", "old.ppm", "old.pfm", "old.jpg",
                          "old.tif", "old.exr", "map.png"};
    for (const char* name : olds) box.write(name, kOld);
    // A file-size limit of 1 KB makes every write fail part-way, as a full disk would. Before
    // images were encoded in memory, PNG reported success for the cut-off file (which then
    // replaced the old one) and libjpeg ended the process, leaving its temporary file behind.
    // strahl must report it (exit 1), not be killed by SIGXFSZ.
    for (const char* command : {"render s.scene -q -o old.png", "render s.scene -q -o old.ppm",
                                "render s.scene -q -o old.pfm", "render s.scene -q -o old.jpg",
                                "render s.scene -q -o old.tif", "render s.scene -q -o old.exr",
                                "volume s.scene -q --map map.png"}) {
        CAPTURE(command);
        Result r = box.run("(ulimit -f 1 && " + strahl(command) + ")");
        CHECK(r.code == 1);
        CHECK_THAT(r.err, Catch::StartsWith("strahl: error: cannot write"));
        for (const char* name : olds) CHECK(box.read(name) == kOld);
        CHECK(box.file_count() == 8);  // no temporary file left
    }
    // Without the limit the same commands replace the old files whole.
    REQUIRE(box.run(strahl("render s.scene -q -o old.png")).code == 0);
    CHECK(box.read("old.png").substr(1, 3) == "PNG");
    CHECK(box.file_count() == 8);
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

TEST_CASE("output: an empty file name is refused, not taken for the default", "[output]") {
    Sandbox box;
    box.write("s.scene", kScene);
    const std::pair<const char*, const char*> commands[] = {
        {"render s.scene -o ''", "--output"},  // not the default s.png
        {"volume s.scene --map ''", "--map"},  // not "no map"
        {"view s.scene --save-as ''", "--save-as"},
        {"view s.scene --screenshot ''", "--screenshot"},
    };
    for (const auto& [command, flag] : commands) {
        CAPTURE(command);
        Result r = box.run("env -u DISPLAY -u WAYLAND_DISPLAY " + strahl(command));
        CHECK(r.code == 2);
        CHECK_THAT(r.err, Catch::StartsWith(std::string("strahl: error: ") + flag +
                                            ": an empty name is not a file name\n"));
        CHECK(r.out.empty());
        CHECK(box.file_count() == 1);
    }
}

TEST_CASE("output: a symbolic link is written through, and an existing file keeps its mode",
          "[output]") {
    Sandbox box;
    box.write("s.scene", kScene);
    fs::create_directories(box.dir / "images");
    auto png = [&](const std::string& name) { return box.read(name).substr(1, 3) == "PNG"; };
    auto mode = [&](const std::string& name) {
        return fs::status(box.dir / name).permissions() & fs::perms::all;
    };
    // A chain of links, one of them relative to a folder, and one to a file not there yet.
    box.write("images/real.png", kOld);
    fs::permissions(box.dir / "images/real.png",
                    fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    fs::create_symlink("images/real.png", box.dir / "link.png");
    fs::create_symlink("../link.png", box.dir / "images/link2.png");
    fs::create_symlink("new.png", box.dir / "images/dangling.png");
    for (const char* command :
         {"render s.scene -q -o images/link2.png", "volume s.scene -q --map link.png",
          "render s.scene -q -o images/dangling.png"}) {
        CAPTURE(command);
        Result r = box.run(strahl(command));
        REQUIRE(r.code == 0);
        CHECK(fs::is_symlink(box.dir / "link.png"));
        CHECK(fs::is_symlink(box.dir / "images/link2.png"));
        CHECK(fs::is_symlink(box.dir / "images/dangling.png"));
        CHECK(png("images/real.png"));
        CHECK(mode("images/real.png") ==
              (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read));
    }
    CHECK(png("images/new.png"));
    // Nothing else, and no temporary file, in either folder.
    CHECK(box.file_count() == 3);  // the scene, link.png and images
    CHECK(std::distance(fs::directory_iterator(box.dir / "images"), fs::directory_iterator()) == 4);
    // A mode kept in full, and a new file made with the umask.
    box.write("wide.png", kOld);
    fs::permissions(box.dir / "wide.png", fs::perms::all);
    REQUIRE(box.run(strahl("render s.scene -q -o wide.png")).code == 0);
    CHECK(mode("wide.png") == fs::perms::all);
    REQUIRE(box.run("umask 027 && " + strahl("render s.scene -q -o fresh.tif")).code == 0);
    CHECK(mode("fresh.tif") ==
          (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read));
    box.write("old.tif", kOld);
    fs::permissions(box.dir / "old.tif", fs::perms::owner_read | fs::perms::owner_write);
    fs::create_symlink("old.tif", box.dir / "tif-link.tif");
    REQUIRE(box.run(strahl("render s.scene -q -o tif-link.tif")).code == 0);  // OIIO writes it
    CHECK(fs::is_symlink(box.dir / "tif-link.tif"));
    CHECK(box.read("old.tif") != kOld);
    CHECK(mode("old.tif") == (fs::perms::owner_read | fs::perms::owner_write));
}

TEST_CASE("output: a folder that takes no new file is refused before any work", "[output]") {
    Sandbox box;
    box.write("s.scene", kScene);
    fs::create_directories(box.dir / "locked");
    fs::create_directories(box.dir / "folder.png");
    fs::permissions(box.dir / "locked", fs::perms::owner_read | fs::perms::owner_exec |
                                            fs::perms::group_read | fs::perms::group_exec |
                                            fs::perms::others_read | fs::perms::others_exec);
    fs::create_symlink("locked/x.png", box.dir / "into-locked.png");
    // A folder's mode does not stop root (CI runs the tests as root), so there the commands run
    // as nobody; /proc/self refuses new files even to root.
    std::string as_user;
    if (::geteuid() == 0) {
        if (box.run("command -v setpriv").code != 0) {
            WARN("running as root without setpriv: the mode-555 folder is not tested");
        } else {
            as_user = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
        }
    }
    struct Case {
        std::string command, message;
    };
    std::vector<Case> cases = {
        {"render s.scene --spp 64 -o /proc/self/x.png",
         "cannot write '/proc/self/x.png': the folder '/proc/self' takes no new file ("},
        {"render s.scene -o folder.png", "cannot write 'folder.png': it is a folder"},
    };
    if (::geteuid() != 0 || !as_user.empty()) {
        cases.push_back({as_user + strahl("render s.scene --spp 64 -o locked/x.png"),
                         "cannot write 'locked/x.png': the folder 'locked' takes no new file "
                         "(Permission denied)"});
        cases.push_back({as_user + strahl("render s.scene --spp 64 -o into-locked.png"),
                         "cannot write 'into-locked.png': the folder 'locked' takes no new file "
                         "(Permission denied)"});
        cases.push_back({as_user + strahl("volume s.scene --map locked/map.png"),
                         "cannot write 'locked/map.png': the folder 'locked'"});
        cases.push_back({"env -u DISPLAY -u WAYLAND_DISPLAY " + as_user +
                             strahl("view s.scene --screenshot locked/shot.png"),
                         "cannot write 'locked/shot.png': the folder 'locked'"});
        cases.push_back({"env -u DISPLAY -u WAYLAND_DISPLAY " + as_user +
                             strahl("view s.scene --save-as locked/shot.png"),
                         "cannot write 'locked/shot.png': the folder 'locked'"});
    }
    for (const Case& c : cases) {
        std::string command =
            c.command.find(kStrahl) == std::string::npos ? strahl(c.command) : c.command;
        CAPTURE(command);
        Result r = box.run(command);
        CHECK(r.code == 2);
        CHECK_THAT(r.err, Catch::StartsWith("strahl: error: " + c.message));
        CHECK(r.out.empty());  // no summary line: nothing was rendered
        CHECK(fs::is_empty(box.dir / "locked"));
    }
    CHECK(box.file_count() == 4);  // the scene, the two folders and the link
    // The viewer's default --save-as is not checked: the window would open (without a display,
    // exit 1), and a save that fails is reported there.
    if (!as_user.empty() || ::geteuid() != 0) {
        Result view =
            box.run("env -u DISPLAY -u WAYLAND_DISPLAY " + as_user + strahl("view s.scene"));
        CHECK(view.code == 1);
    }
    fs::permissions(box.dir / "locked", fs::perms::owner_all);
}

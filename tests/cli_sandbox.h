// Running the strahl executable from tests: a scratch folder per test, the command's exit code
// and both output streams.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "read_text.h"

namespace cli_sandbox {

inline const std::string kStrahl = STRAHL_EXECUTABLE;

struct Result {
    int code = -1;
    std::string out, err;
};

struct Sandbox {
    std::filesystem::path dir;
    Sandbox() {
        static int counter = 0;
        dir = std::filesystem::temp_directory_path() /
              ("strahl-cli-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        std::filesystem::create_directories(dir);
    }
    ~Sandbox() { std::filesystem::remove_all(dir); }

    std::filesystem::path write(const std::string& name, const std::string& text) const {
        std::filesystem::path p = dir / name;
        std::ofstream(p) << text;
        return p;
    }
    /// Runs a shell command line inside the sandbox folder, capturing both streams.
    Result run(const std::string& command) const {
        std::string line = "cd '" + dir.string() + "' && " + command + " >stdout.txt 2>stderr.txt";
        int status = std::system(line.c_str());
        Result r;
        r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        r.out = read("stdout.txt");
        r.err = read("stderr.txt");
        std::filesystem::remove(dir / "stdout.txt");
        std::filesystem::remove(dir / "stderr.txt");
        return r;
    }
    std::string read(const std::string& name) const { return test_files::read_text(dir / name); }
    bool exists(const std::string& name) const { return std::filesystem::exists(dir / name); }
    size_t file_count() const {
        return static_cast<size_t>(std::distance(std::filesystem::directory_iterator(dir),
                                                 std::filesystem::directory_iterator()));
    }
};

inline std::string strahl(const std::string& args) {
    return "'" + kStrahl + "' " + args;
}

/// A small scene with work in every part of the image (a checkered floor, a mirror ball and a
/// glass ball, one light), its first line blank and its second the image statement `image`.
inline std::string mirror_and_glass_scene(const std::string& image) {
    return "\n" + image + "\n" + R"(perspective { eye 0 1 -4  look_at 0 0.5 0  fov 50 }
point_light { position 3 5 -3 }
material "mirror" { color 0.9 0.9 0.9 reflect 0.8 diffuse 0.1 }
material "glass" { color 1 1 1 diffuse 0 transparency 0.9 ior 1.5 }
plane { point 0 0 0 normal 0 1 0 material { checker { even 1 1 1 odd 0.1 0.1 0.1 size 0.5 } } }
sphere { center -0.6 0.5 0 radius 0.5 material "mirror" }
sphere { center 0.6 0.5 -0.5 radius 0.5 material "glass" }
)";
}

}  // namespace cli_sandbox

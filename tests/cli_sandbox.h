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

}  // namespace cli_sandbox

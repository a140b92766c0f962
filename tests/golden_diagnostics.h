// Shared by the golden-diagnostic tests of every input format: each DIR/NAME.expected holds the
// one-line message that loading DIR/NAME.EXT must fail with, paths shown relative to DIR.
#pragma once

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "read_text.h"
#include "scene/load.h"

namespace strahl::testing {

using test_files::read_text;

inline std::string without_trailing_newlines(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    return s;
}

/// The diagnostic for loading `file`, with its directory removed wherever it appears.
inline std::string diagnostic_for(const std::filesystem::path& file) {
    std::string prefix = file.parent_path().string() + "/";
    std::string message;
    try {
        load_scene(file.string());
        return "(loaded without error)";
    } catch (const InputError& e) {
        message = e.diagnostic();
    }
    for (size_t at = message.find(prefix); at != std::string::npos; at = message.find(prefix))
        message.erase(at, prefix.size());
    return message;
}

/// Checks every NAME.expected in `dir` against loading NAME + `extension` (".scene", ".nff");
/// returns how many there were. A file without a .expected is a helper that is only loaded
/// through another one (the second file of an include cycle).
inline size_t check_golden_diagnostics(const std::filesystem::path& dir,
                                       const std::string& extension) {
    std::vector<std::filesystem::path> expected_files;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.path().extension() == ".expected") expected_files.push_back(entry.path());
    std::sort(expected_files.begin(), expected_files.end());
    for (const std::filesystem::path& expected_file : expected_files) {
        std::filesystem::path file =
            std::filesystem::path(expected_file).replace_extension(extension);
        INFO("file: " << file.filename().string());
        REQUIRE(std::filesystem::exists(file));
        CHECK(diagnostic_for(file) == without_trailing_newlines(read_text(expected_file)));
    }
    return expected_files.size();
}

}  // namespace strahl::testing

// Golden diagnostics: every tests/data/bad/NAME.scene that has a NAME.expected must fail to load
// with exactly that one-line message. Paths in messages are shown relative to tests/data/bad/,
// so the expected files read "NAME.scene:3:5: error: ...". A .scene without a .expected is a
// helper (the second file of an include cycle) and is only loaded through another file.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scene/load.h"

using namespace strahl;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

std::string without_trailing_newlines(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    return s;
}

/// The diagnostic for loading `scene`, with the directory prefix removed wherever it appears.
std::string diagnostic_for(const fs::path& scene) {
    std::string prefix = scene.parent_path().string() + "/";
    std::string message;
    try {
        load_scene(scene.string());
        return "(loaded without error)";
    } catch (const InputError& e) {
        message = e.diagnostic();
    }
    for (size_t at = message.find(prefix); at != std::string::npos; at = message.find(prefix)) {
        message.erase(at, prefix.size());
    }
    return message;
}

}  // namespace

TEST_CASE("diagnostics: every bad scene gives its expected message", "[diagnostics]") {
    fs::path dir = fs::path(STRAHL_TEST_DATA_DIR) / "bad";
    std::vector<fs::path> expected_files;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() == ".expected") expected_files.push_back(entry.path());
    }
    std::sort(expected_files.begin(), expected_files.end());
    CHECK(expected_files.size() >= 30);

    for (const fs::path& expected_file : expected_files) {
        fs::path scene = fs::path(expected_file).replace_extension(".scene");
        INFO("scene: " << scene.filename().string());
        REQUIRE(fs::exists(scene));
        std::string expected = without_trailing_newlines(read_text(expected_file));
        CHECK(diagnostic_for(scene) == expected);
    }
}

TEST_CASE("diagnostics: a warning for an unused material and none for used ones", "[diagnostics]") {
    std::vector<std::string> warnings;
    load_scene_from_string(
        "perspective { eye 0 0 -5 look_at 0 0 0 }\n"
        "material \"used\" { }\n"
        "material \"spare\" { color 1 0 0 }\n"
        "sphere { center 0 0 0 radius 1 material \"used\" }\n",
        "w.scene", &warnings);
    REQUIRE(warnings.size() == 1);
    CHECK(warnings[0] == "w.scene:3:1: warning: material 'spare' is never used");
}

TEST_CASE("diagnostics: damaged scenes fail with an InputError and nothing else", "[diagnostics]") {
    // Delete each byte of a good scene in turn, or replace it by a character that often breaks
    // things. Every result must load or throw InputError with a position in the file.
    fs::path good = fs::path(STRAHL_TEST_DATA_DIR) / "good" / "everything.scene";
    std::string text = read_text(good);
    REQUIRE(!text.empty());
    const std::string replacements[] = {"", "}", "{", "\"", "x", "-", "0", std::string(1, '\0')};
    size_t failures = 0;
    for (size_t i = 0; i < text.size(); ++i) {
        for (const std::string& r : replacements) {
            std::string damaged = text.substr(0, i) + r + text.substr(i + 1);
            try {
                load_scene_from_string(damaged, good.string());
            } catch (const InputError& e) {
                ++failures;
                INFO("byte " << i << " replaced by '" << r << "': " << e.diagnostic());
                CHECK(e.loc().valid());
            }
        }
    }
    CHECK(failures > 0);
}

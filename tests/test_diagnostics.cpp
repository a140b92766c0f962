// Golden diagnostics: every tests/data/bad/NAME.scene that has a NAME.expected must fail to load
// with exactly that one-line message. Paths in messages are shown relative to tests/data/bad/,
// so the expected files read "NAME.scene:3:5: error: ...". A .scene without a .expected is a
// helper (the second file of an include cycle) and is only loaded through another file.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "golden_diagnostics.h"
#include "scene/load.h"

using namespace strahl;
namespace fs = std::filesystem;

using testing::read_text;

TEST_CASE("diagnostics: every bad scene gives its expected message", "[diagnostics]") {
    size_t checked =
        testing::check_golden_diagnostics(fs::path(STRAHL_TEST_DATA_DIR) / "bad", ".scene");
    CHECK(checked >= 30);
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

// The hand-in docs/abgabe.md is made from strahl's own output by tools/make-abgabe: its tables,
// transcripts and error messages must be what strahl prints now, its ray figures the SVG strahl
// draws now, well-formed, and every image it embeds must exist.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_sandbox.h"

using namespace cli_sandbox;
namespace fs = std::filesystem;

namespace {

const fs::path kRoot = STRAHL_SOURCE_DIR;

/// tools/make-abgabe (Debian's /usr/bin/python3, as the other tools) run with this build's
/// strahl, from the sandbox.
std::string make_abgabe(const std::string& args) {
    // Appended piece by piece: "'" + std::string trips GCC 12's -Wrestrict (a false alarm).
    std::string line = "'";
    line += (kRoot / "tools" / "make-abgabe").string();
    line += "' --strahl '";
    line += kStrahl;
    line += "' ";
    line += args;
    return line;
}

void require_tool(const Sandbox& box, const std::string& tool, const std::string& package) {
    Result which = box.run("command -v " + tool);
    INFO(tool << " is missing: install " << package << " (tools/install-deps.sh)");
    REQUIRE(which.code == 0);
}

/// The targets of the page's image links, "![...](target)", relative to docs/.
std::vector<std::string> image_links(const std::string& page) {
    std::vector<std::string> links;
    static const std::regex link(R"(!\[[^\]]*\]\(([^)\s]+)\))");
    for (auto it = std::sregex_iterator(page.begin(), page.end(), link);
         it != std::sregex_iterator(); ++it)
        links.push_back((*it)[1].str());
    return links;
}

}  // namespace

TEST_CASE("abgabe: every table, transcript and figure is what strahl prints now", "[docs]") {
    Sandbox box;
    require_tool(box, "/usr/bin/python3", "python3");
    Result r = box.run(make_abgabe("--check"));
    INFO(r.out << r.err);
    CHECK(r.code == 0);
    CHECK(r.err.empty());
}

TEST_CASE("abgabe: a number that strahl no longer prints is found", "[docs]") {
    Sandbox box;
    require_tool(box, "/usr/bin/python3", "python3");
    std::string page = test_files::read_text(kRoot / "docs" / "abgabe.md");
    // The category counts of the torus: change the last digit of the first count in the part
    // (its thousands grouped by a narrow no-break space, three bytes in UTF-8).
    const std::string marker = "<!-- abgabe:categories -->";
    size_t part = page.find(marker);
    REQUIRE(part != std::string::npos);
    std::smatch m;
    std::string rest = page.substr(part);
    REQUIRE(std::regex_search(rest, m, std::regex(R"(\| (\d[^ |]*) \|)")));
    size_t digit = part + static_cast<size_t>(m.position(1) + m.length(1)) - 1;
    page[digit] = page[digit] == '9' ? '0' : static_cast<char>(page[digit] + 1);
    box.write("abgabe.md", page);

    Result changed = box.run(make_abgabe("--check --only categories --doc abgabe.md"));
    INFO(changed.out << changed.err);
    CHECK(changed.code == 1);
    CHECK_THAT(changed.out, Catch::Contains("abgabe.md: categories"));
    // Made anew, the part is as strahl prints it again, and the rest of the page is untouched.
    REQUIRE(box.run(make_abgabe("--only categories --doc abgabe.md")).code == 0);
    CHECK(box.read("abgabe.md") == test_files::read_text(kRoot / "docs" / "abgabe.md"));
    CHECK(box.run(make_abgabe("--check --only categories --doc abgabe.md")).code == 0);

    // A part the page lacks, or one the script does not know, is an error, not a silent skip.
    box.write("short.md", "<!-- abgabe:categories -->\n<!-- /abgabe -->\n");
    Result lacking = box.run(make_abgabe("--check --only categories --doc short.md"));
    CHECK(lacking.code == 1);
    CHECK_THAT(lacking.err, Catch::Contains("the page has no marker for"));
    box.write("odd.md", page + "<!-- abgabe:nonsense -->\n<!-- /abgabe -->\n");
    Result odd = box.run(make_abgabe("--check --only categories --doc odd.md"));
    CHECK(odd.code == 1);
    CHECK_THAT(odd.err, Catch::Contains("a part 'nonsense' the script does not make"));
}

TEST_CASE("abgabe: its ray figures are well-formed SVG, and every image it shows exists",
          "[docs]") {
    Sandbox box;
    require_tool(box, "xmllint", "libxml2-utils");
    const std::string page = test_files::read_text(kRoot / "docs" / "abgabe.md");
    int figures = 0;
    for (const std::string& target : image_links(page)) {
        INFO(target);
        fs::path file = kRoot / "docs" / target;
        REQUIRE(fs::exists(file));
        if (file.extension() != ".svg") continue;
        ++figures;
        Result lint = box.run("xmllint --noout '" + file.string() + "'");
        INFO(lint.err);
        CHECK(lint.code == 0);
        std::string svg = test_files::read_text(file);
        CHECK_THAT(svg, Catch::StartsWith("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg "));
        CHECK_THAT(svg, Catch::Contains("strahl ray: "));
    }
    // The worked example, a touch, the torus (g) and the lens (c with h).
    CHECK(figures >= 4);
}

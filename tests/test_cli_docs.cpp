// The transcripts in docs/: every code block line "$ strahl ..." in a docs/*.md file, run from
// the project's root as written, must print exactly the lines that follow it in the block. A
// change that alters what a documented command prints fails here, so the worked examples the
// coursework refers to stay true (transcripts must therefore be of deterministic output); and
// the complete example of the scene format is the scene file the tests load.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "cli_sandbox.h"

using namespace cli_sandbox;
namespace fs = std::filesystem;

namespace {

/// A fenced code block of a Markdown page: the "## " heading of the section it is in, the line
/// number of its first row, and its rows.
struct CodeBlock {
    std::string section;
    int first_line = 0;
    std::vector<std::string> rows;
};

std::vector<CodeBlock> code_blocks(const fs::path& page) {
    std::vector<CodeBlock> blocks;
    std::ifstream in(page);
    std::string section;
    bool inside = false;
    int number = 0;
    for (std::string line; std::getline(in, line);) {
        ++number;
        if (line.rfind("```", 0) == 0) {
            inside = !inside;
            if (inside) blocks.push_back({section, number + 1, {}});
        } else if (inside) {
            blocks.back().rows.push_back(line);
        } else if (line.rfind("## ", 0) == 0) {
            section = line;
        }
    }
    return blocks;
}

struct Transcript {
    std::string where;    ///< file:line of the command
    std::string command;  ///< after "$ strahl "
    std::string output;   ///< the block's lines after it, each ending in a newline
};

std::vector<Transcript> transcripts_in(const fs::path& file) {
    std::vector<Transcript> found;
    for (const CodeBlock& block : code_blocks(file)) {
        Transcript* open = nullptr;
        for (size_t k = 0; k < block.rows.size(); ++k) {
            const std::string& row = block.rows[k];
            if (row.rfind("$ strahl ", 0) == 0) {
                found.push_back({file.filename().string() + ":" +
                                     std::to_string(block.first_line + static_cast<int>(k)),
                                 row.substr(9), ""});
                open = &found.back();
            } else if (open) {
                open->output += row + "\n";
            }
        }
    }
    return found;
}

}  // namespace

TEST_CASE("docs: every strahl transcript in docs/ prints what it shows", "[docs]") {
    const fs::path root = STRAHL_SOURCE_DIR;
    std::vector<Transcript> all;
    for (const auto& entry : fs::directory_iterator(root / "docs"))
        if (entry.path().extension() == ".md")
            for (Transcript& t : transcripts_in(entry.path())) all.push_back(std::move(t));
    // The coursework's worked example is one; a parser that finds none has gone wrong.
    REQUIRE_FALSE(all.empty());
    Sandbox box;
    for (const Transcript& t : all) {
        INFO(t.where << ": strahl " << t.command);
        // In a subshell, so that the sandbox keeps the captured streams.
        Result r = box.run("(cd '" + root.string() + "' && " + strahl(t.command) + ")");
        CHECK(r.code == 0);
        CHECK(r.out == t.output);
    }
}

TEST_CASE("docs: the complete example of scene-format.md is the scene the tests load", "[docs]") {
    const fs::path root = STRAHL_SOURCE_DIR;
    std::string example;
    for (const CodeBlock& block : code_blocks(root / "docs" / "scene-format.md"))
        if (block.section.rfind("## 6. A complete example", 0) == 0) {
            for (const std::string& row : block.rows) example += row + "\n";
            break;  // the section's first code block
        }
    std::ifstream file(root / "tests" / "data" / "good" / "everything.scene");
    std::string scene{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
    REQUIRE_FALSE(example.empty());
    CHECK(example == scene);
}

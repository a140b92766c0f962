// The parser: the syntax tree for good input, and the exact messages for syntax errors.
#include <catch2/catch.hpp>

#include "scene/parser.h"

using namespace strahl;

namespace {

std::string parse_error(std::string_view text) {
    try {
        parse_text(text, "t.scene");
    } catch (const InputError& e) {
        return e.diagnostic();
    }
    return "no error";
}

std::string where(const SourceLoc& loc) {
    return line_col(loc);
}

}  // namespace

TEST_CASE("parser: blocks, labels and parameters", "[parser]") {
    syntax::File f = parse_text(
        "include \"other.scene\"\n"
        "material \"glass\" { ior 1.5 checker { size 2 } }\n"
        "sphere { center 0 1 0 material \"glass\" }\n"
        "cylinder { open }\n",
        "t.scene");
    CHECK(f.name == "t.scene");
    REQUIRE(f.items.size() == 4);

    const auto& inc = std::get<syntax::Param>(f.items[0]);
    CHECK(inc.name == "include");
    REQUIRE(inc.values.size() == 1);
    CHECK(inc.values[0].kind == syntax::Value::Kind::string);
    CHECK(inc.values[0].text == "other.scene");
    CHECK(where(inc.values[0].loc) == "1:9");
    CHECK(inc.ended_by.kind == TokenKind::identifier);
    CHECK(inc.ended_by.text == "material");

    const auto& mat = std::get<syntax::Block>(f.items[1]);
    CHECK(mat.name == "material");
    CHECK(where(mat.loc) == "2:1");
    REQUIRE(mat.label);
    CHECK(mat.label->text == "glass");
    CHECK(where(mat.label->loc) == "2:10");
    REQUIRE(mat.items.size() == 2);
    const auto& ior = std::get<syntax::Param>(mat.items[0]);
    CHECK(ior.name == "ior");
    CHECK(ior.values.at(0).number == 1.5);
    CHECK(ior.values.at(0).text == "1.5");
    CHECK(ior.ended_by.text == "checker");
    const auto& checker = std::get<syntax::Block>(mat.items[1]);
    CHECK(checker.name == "checker");
    CHECK_FALSE(checker.label);
    CHECK(std::get<syntax::Param>(checker.items.at(0)).values.at(0).number == 2.0);
    CHECK(where(checker.end) == "2:45");
    CHECK(where(mat.end) == "2:47");

    // `material "glass"` not followed by '{' is a parameter with a string value.
    const auto& sphere = std::get<syntax::Block>(f.items[2]);
    REQUIRE(sphere.items.size() == 2);
    const auto& center = std::get<syntax::Param>(sphere.items[0]);
    CHECK(center.values.size() == 3);
    const auto& ref = std::get<syntax::Param>(sphere.items[1]);
    CHECK(ref.name == "material");
    CHECK(ref.values.at(0).text == "glass");
    CHECK(ref.ended_by.kind == TokenKind::close_brace);

    const auto& cyl = std::get<syntax::Block>(f.items[3]);
    const auto& open = std::get<syntax::Param>(cyl.items.at(0));
    CHECK(open.name == "open");
    CHECK(open.values.empty());
}

TEST_CASE("parser: mixed values and the token that ended them", "[parser]") {
    syntax::File f = parse_text("x 1 \"two\" 3\nradius nan", "t.scene");
    REQUIRE(f.items.size() == 3);
    const auto& x = std::get<syntax::Param>(f.items[0]);
    REQUIRE(x.values.size() == 3);
    CHECK(x.values[1].kind == syntax::Value::Kind::string);
    CHECK(x.values[2].number == 3.0);
    const auto& radius = std::get<syntax::Param>(f.items[1]);
    CHECK(radius.values.empty());
    CHECK(radius.ended_by.text == "nan");
    CHECK(where(radius.ended_by.loc) == "2:8");
    const auto& nan = std::get<syntax::Param>(f.items[2]);
    CHECK(nan.ended_by.kind == TokenKind::end);
}

TEST_CASE("parser: empty input and empty blocks", "[parser]") {
    CHECK(parse_text("", "t.scene").items.empty());
    CHECK(parse_text("# only a comment\n", "t.scene").items.empty());
    syntax::File f = parse_text("image {}", "t.scene");
    REQUIRE(f.items.size() == 1);
    CHECK(std::get<syntax::Block>(f.items[0]).items.empty());
}

TEST_CASE("parser: syntax errors", "[parser]") {
    CHECK(parse_error("\n\nsphere {\n  radius 1\n") ==
          "t.scene:5:1: error: expected '}' to close 'sphere' opened at 3:1, found end of file");
    CHECK(parse_error("material \"m\" { checker { size 1 }") ==
          "t.scene:1:34: error: expected '}' to close 'material' opened at 1:1, found end of "
          "file");
    CHECK(parse_error("sphere { }\n}") == "t.scene:2:1: error: unexpected '}'");
    CHECK(parse_error("3 sphere { }") ==
          "t.scene:1:1: error: expected a statement or parameter name, found number '3'");
    CHECK(parse_error("sphere { } 2") ==
          "t.scene:1:12: error: expected a statement or parameter name, found number '2'");
    CHECK(parse_error("sphere { \"x\" }") ==
          "t.scene:1:10: error: expected a statement or parameter name, found string \"x\"");
    CHECK(parse_error("{ }") ==
          "t.scene:1:1: error: expected a statement or parameter name, found '{'");
    CHECK(parse_error("sphere { radius 1 { } }") ==
          "t.scene:1:19: error: expected a statement or parameter name, found '{'");
}

TEST_CASE("parser: nesting depth is limited", "[parser]") {
    std::string deep;
    for (int i = 0; i < kMaxBlockNesting; ++i) deep += "a { ";
    for (int i = 0; i < kMaxBlockNesting; ++i) deep += "} ";
    CHECK(parse_text(deep, "t.scene").items.size() == 1);
    CHECK(parse_error("b { " + deep + "}") ==
          "t.scene:1:" + std::to_string(4 * kMaxBlockNesting + 1) +
              ": error: blocks are nested too deeply (more than 64 levels)");
}

TEST_CASE("parser: lexer errors come through", "[parser]") {
    CHECK(parse_error("sphere { radius 1.2.3 }") ==
          "t.scene:1:17: error: malformed number '1.2.3'");
}

// The lexer: token kinds, exact positions, the number/string/comment rules, and its errors.
#include <catch2/catch.hpp>

#include "scene/lexer.h"

using namespace strahl;

namespace {

std::string lex_error(std::string_view text) {
    try {
        lex(text, "t.scene");
    } catch (const InputError& e) {
        return e.diagnostic();
    }
    return "no error";
}

std::string where(const Token& t) {
    return std::to_string(t.loc.line) + ":" + std::to_string(t.loc.col);
}

}  // namespace

TEST_CASE("lexer: kinds and positions", "[lexer]") {
    auto tokens = lex("sphere \"ball\" {\n  radius 2\n\tcenter 0 -1.5 +3 }", "t.scene");
    REQUIRE(tokens.size() == 11);
    CHECK(tokens[0].kind == TokenKind::identifier);
    CHECK(tokens[0].text == "sphere");
    CHECK(where(tokens[0]) == "1:1");
    CHECK(tokens[1].kind == TokenKind::string);
    CHECK(tokens[1].text == "ball");
    CHECK(where(tokens[1]) == "1:8");
    CHECK(tokens[2].kind == TokenKind::open_brace);
    CHECK(where(tokens[2]) == "1:15");
    CHECK(tokens[3].text == "radius");
    CHECK(where(tokens[3]) == "2:3");
    CHECK(tokens[4].kind == TokenKind::number);
    CHECK(tokens[4].number == 2.0);
    CHECK(where(tokens[4]) == "2:10");
    // A tab counts as one column.
    CHECK(tokens[5].text == "center");
    CHECK(where(tokens[5]) == "3:2");
    CHECK(tokens[7].number == -1.5);
    CHECK(tokens[7].text == "-1.5");
    CHECK(tokens[8].number == 3.0);
    CHECK(tokens[8].text == "+3");
    CHECK(tokens[9].kind == TokenKind::close_brace);
    CHECK(where(tokens[9]) == "3:19");
    CHECK(tokens[10].kind == TokenKind::end);
    CHECK(where(tokens[10]) == "3:20");
    CHECK(tokens[10].loc.file == "t.scene");
}

TEST_CASE("lexer: the end token sits just after the last character", "[lexer]") {
    CHECK(where(lex("", "t.scene").at(0)) == "1:1");
    CHECK(where(lex("a\n", "t.scene").at(1)) == "2:1");
    CHECK(where(lex("a\n# note", "t.scene").at(1)) == "2:7");
}

TEST_CASE("lexer: number forms", "[lexer]") {
    auto tokens = lex("0 42 -1.5e3 .5 2. 1E-2 +0.25 -0 7e+1", "t.scene");
    std::vector<double> expected = {0, 42, -1500, 0.5, 2, 0.01, 0.25, -0.0, 70};
    REQUIRE(tokens.size() == expected.size() + 1);
    for (size_t i = 0; i < expected.size(); ++i) {
        INFO("token " << i << ": " << tokens[i].text);
        CHECK(tokens[i].kind == TokenKind::number);
        CHECK(tokens[i].number == expected[i]);
    }
}

TEST_CASE("lexer: malformed and out-of-range numbers", "[lexer]") {
    CHECK(lex_error("radius 1.2.3") == "t.scene:1:8: error: malformed number '1.2.3'");
    CHECK(lex_error("radius 3abc") == "t.scene:1:8: error: malformed number '3abc'");
    CHECK(lex_error("radius 1e") == "t.scene:1:8: error: malformed number '1e'");
    CHECK(lex_error("radius 1e+") == "t.scene:1:8: error: malformed number '1e+'");
    CHECK(lex_error("radius -") == "t.scene:1:8: error: malformed number '-'");
    CHECK(lex_error("radius .") == "t.scene:1:8: error: malformed number '.'");
    CHECK(lex_error("radius 1-2") == "t.scene:1:8: error: malformed number '1-2'");
    CHECK(lex_error("radius 0x10") == "t.scene:1:8: error: malformed number '0x10'");
    CHECK(lex_error("radius -inf") == "t.scene:1:8: error: malformed number '-inf'");
    CHECK(lex_error("radius 1e999") == "t.scene:1:8: error: number '1e999' is out of range");
    CHECK(lex_error("radius -1e999") == "t.scene:1:8: error: number '-1e999' is out of range");
    CHECK(lex_error("radius 1e-999") == "t.scene:1:8: error: number '1e-999' is out of range");
}

TEST_CASE("lexer: nan and inf are identifiers", "[lexer]") {
    auto tokens = lex("nan inf", "t.scene");
    CHECK(tokens[0].kind == TokenKind::identifier);
    CHECK(tokens[0].text == "nan");
    CHECK(tokens[1].kind == TokenKind::identifier);
}

TEST_CASE("lexer: identifiers", "[lexer]") {
    auto tokens = lex("_a look_at x9{", "t.scene");
    CHECK(tokens[0].text == "_a");
    CHECK(tokens[1].text == "look_at");
    CHECK(tokens[2].text == "x9");
    CHECK(tokens[3].kind == TokenKind::open_brace);
    CHECK(where(tokens[3]) == "1:14");
}

TEST_CASE("lexer: strings and escapes", "[lexer]") {
    auto tokens = lex(R"("a \"b\" \\c" "" "tab	é")", "t.scene");
    REQUIRE(tokens.size() == 4);
    CHECK(tokens[0].text == "a \"b\" \\c");
    CHECK(tokens[1].text.empty());
    CHECK(tokens[1].kind == TokenKind::string);
    CHECK(where(tokens[1]) == "1:15");
    CHECK(tokens[2].text == "tab\té");
}

TEST_CASE("lexer: string errors", "[lexer]") {
    std::string unterminated =
        "error: unterminated string (a string must end on the line where it starts)";
    CHECK(lex_error("include \"a.scene") == "t.scene:1:9: " + unterminated);
    CHECK(lex_error("x\n  \"abc\ndef\"") == "t.scene:2:3: " + unterminated);
    CHECK(lex_error("\"abc\r\n\"") == "t.scene:1:1: " + unterminated);
    CHECK(lex_error("\"abc\\") == "t.scene:1:1: " + unterminated);
    CHECK(lex_error(R"("a\nb")") ==
          R"(t.scene:1:3: error: unknown escape '\n' in string (only \" and \\ are allowed))");
    CHECK(lex_error(std::string("\"a\x01\"")) ==
          "t.scene:1:3: error: unexpected character '\\x01' in string");
}

TEST_CASE("lexer: comments", "[lexer]") {
    auto tokens = lex("# a comment { \"\n radius 1 # trailing @ $\n#last", "t.scene");
    REQUIRE(tokens.size() == 3);
    CHECK(tokens[0].text == "radius");
    CHECK(where(tokens[0]) == "2:2");
    CHECK(tokens[1].number == 1.0);
}

TEST_CASE("lexer: NUL bytes", "[lexer]") {
    // Inside a comment a NUL is harmless and does not end the text.
    std::string commented("# \0 here\nradius 1", 17);
    auto tokens = lex(commented, "t.scene");
    REQUIRE(tokens.size() == 3);
    CHECK(where(tokens[0]) == "2:1");
    // Anywhere else it is reported, not treated as the end of the text.
    CHECK(lex_error(std::string("radius \0 1", 10)) ==
          "t.scene:1:8: error: unexpected character '\\x00'");
}

TEST_CASE("lexer: unexpected characters", "[lexer]") {
    CHECK(lex_error("sphere @") == "t.scene:1:8: error: unexpected character '@'");
    CHECK(lex_error("a\n b ;") == "t.scene:2:4: error: unexpected character ';'");
    CHECK(lex_error("\x7f") == "t.scene:1:1: error: unexpected character '\\x7F'");
    CHECK(lex_error("\xc3\xa9") == "t.scene:1:1: error: unexpected character '\\xC3'");
    CHECK(lex_error("a\fb") == "t.scene:1:2: error: unexpected character '\\x0C'");
}

TEST_CASE("lexer: CRLF line ends and a byte order mark", "[lexer]") {
    auto tokens = lex("\xEF\xBB\xBFimage {\r\n  width 2\r\n}\r\n", "t.scene");
    REQUIRE(tokens.size() == 6);
    CHECK(where(tokens[0]) == "1:1");
    CHECK(where(tokens[2]) == "2:3");
    CHECK(where(tokens[4]) == "3:1");
}

TEST_CASE("lexer: describe tokens for messages", "[lexer]") {
    auto tokens = lex("x 3 \"s\" { }", "t.scene");
    CHECK(describe(tokens[0]) == "'x'");
    CHECK(describe(tokens[1]) == "number '3'");
    CHECK(describe(tokens[2]) == "string \"s\"");
    CHECK(describe(tokens[3]) == "'{'");
    CHECK(describe(tokens[4]) == "'}'");
    CHECK(describe(tokens[5]) == "end of file");
}

TEST_CASE("lexer: the token stream gives lex()'s tokens one at a time", "[lexer]") {
    const std::string text = "\xEF\xBB\xBFs 1 2.5 -3e2 # a comment\n  pp 3 \"x\" { }\n";
    const std::vector<Token> all = lex(text, "t.nff");
    TokenStream stream(text, "t.nff");
    for (const Token& expected : all) {
        CHECK(stream.peek().text == expected.text);
        Token t = stream.next();
        CHECK(t.kind == expected.kind);
        CHECK(t.text == expected.text);
        CHECK(t.number == expected.number);
        CHECK(where(t) == where(expected));
        CHECK(t.loc.file == "t.nff");
    }
    // Past the end, the end token again.
    for (int k = 0; k < 3; ++k) {
        Token t = stream.next();
        CHECK(t.kind == TokenKind::end);
        CHECK(where(t) == where(all.back()));
    }
}

TEST_CASE("lexer: the token stream reports a bad character when it reaches it", "[lexer]") {
    TokenStream stream("s 1 2\n3 ;", "t.nff");
    CHECK(stream.next().text == "s");
    CHECK(stream.next().text == "1");
    CHECK(stream.next().text == "2");
    // Taking "3" makes the stream read on to the ';'.
    try {
        stream.next();
        FAIL("no error at the ';'");
    } catch (const InputError& e) {
        CHECK(e.diagnostic() == "t.nff:2:3: error: unexpected character ';'");
    }
}

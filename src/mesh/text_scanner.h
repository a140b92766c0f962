// Token-by-token reading of the text mesh formats (ASCII STL and PLY, OFF, OBJ), keeping the
// line and column of every token so that each error points at the offending one.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/diag.h"

namespace strahl {

/// A run of bytes without white space. Empty at the end of the line or of the file; then
/// line and col give where the missing token should have been.
struct TextToken {
    std::string_view text;
    int line = 0;
    int col = 0;
    bool end_of_file = false;

    bool empty() const { return text.empty(); }
};

/// "'text'" (control and non-ASCII bytes escaped, long tokens cut), or "the end of the line"
/// / "the end of the file" for an empty token.
std::string describe(const TextToken& token);

/// An InputError at the token.
InputError token_error(const std::string& file, const TextToken& token, const std::string& message);

/// Tokens are separated by spaces, tabs, carriage returns and line feeds; with `hash_comments`
/// a '#' starts a comment that runs to the end of the line. Control bytes other than white
/// space (NUL, say) are an error wherever they stand: the file is binary, not text. A UTF-8
/// byte order mark at the start is skipped (columns still count it).
class TextScanner {
public:
    TextScanner(std::string_view text, std::string file, bool hash_comments, std::size_t start = 0,
                int start_line = 1);

    /// The next token, across line ends.
    TextToken next();
    /// The next token on the current line (empty if the line has no more).
    TextToken next_on_line();
    /// Skips what is left of the current line, whatever it holds, and its line feed.
    void skip_line();
    /// Byte offset of the next unread byte, and the line it is on.
    std::size_t offset() const { return pos_; }
    int line() const { return line_; }

    SourceLoc loc(const TextToken& t) const { return SourceLoc{file_, t.line, t.col}; }
    [[noreturn]] void fail(const TextToken& t, const std::string& message) const;

    /// A double (C syntax, also "nan" and "inf"); `what` names it when it is not one
    /// ("expected a coordinate, found 'x'").
    double number(const TextToken& t, std::string_view what) const;
    /// A number that is finite and within ±limits::kMaxCoordinate.
    double coordinate(const TextToken& t, std::string_view what = "coordinate") const;
    /// A whole number in decimal.
    std::int64_t integer(const TextToken& t, std::string_view what) const;

private:
    void skip_blanks(bool across_lines);
    void check_byte(std::size_t at) const;
    TextToken here(bool end_of_file) const;

    std::string_view text_;
    std::string file_;
    bool hash_comments_;
    std::size_t pos_;
    int line_;
    std::size_t line_start_;
};

/// Parses all of `s` as a double (a leading '+' allowed; "nan" and "inf" too): false if it is
/// not a number; `out_of_range` is set for numbers beyond a double's range.
bool parse_double(std::string_view s, double& out, bool& out_of_range);
/// Parses all of `s` as a decimal integer (a leading '+' allowed).
bool parse_integer(std::string_view s, std::int64_t& out, bool& out_of_range);

}  // namespace strahl

// The text scanner shared by the mesh readers: white space, comments, positions, numbers.
#include "mesh/text_scanner.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <system_error>

#include "mesh/mesh_limits.h"

namespace strahl {

namespace {

constexpr std::size_t kMaxShownToken = 40;

bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/// Bytes that cannot appear in a text file: every control character but white space.
bool is_binary(char c) {
    auto u = static_cast<unsigned char>(c);
    return (u < 0x20 && !is_space(c) && c != '\n') || u == 0x7f;
}

/// from_chars takes no '+'; one in front of a digit or a point is harmless.
std::string_view without_plus(std::string_view s) {
    if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
    return s;
}

}  // namespace

std::string describe(const TextToken& token) {
    if (token.empty()) return token.end_of_file ? "the end of the file" : "the end of the line";
    std::string out = "'";
    std::size_t shown = std::min(token.text.size(), kMaxShownToken);
    for (std::size_t i = 0; i < shown; ++i) {
        auto u = static_cast<unsigned char>(token.text[i]);
        if (u < 0x20 || u >= 0x7f)
            out += fmt::format("\\x{:02x}", u);
        else
            out += token.text[i];
    }
    if (shown < token.text.size()) out += "...";
    return out + "'";
}

InputError token_error(const std::string& file, const TextToken& token,
                       const std::string& message) {
    return InputError(SourceLoc{file, token.line, token.col}, message);
}

bool parse_double(std::string_view s, double& out, bool& out_of_range) {
    s = without_plus(s);
    out_of_range = false;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    if (end != s.data() + s.size() || s.empty()) return false;
    if (ec == std::errc::result_out_of_range) out_of_range = true;
    return ec == std::errc() || out_of_range;
}

bool parse_integer(std::string_view s, std::int64_t& out, bool& out_of_range) {
    s = without_plus(s);
    out_of_range = false;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    if (end != s.data() + s.size() || s.empty()) return false;
    if (ec == std::errc::result_out_of_range) out_of_range = true;
    return ec == std::errc() || out_of_range;
}

TextScanner::TextScanner(std::string_view text, std::string file, bool hash_comments,
                         std::size_t start, int start_line)
    : text_(text),
      file_(std::move(file)),
      hash_comments_(hash_comments),
      pos_(start),
      line_(start_line),
      line_start_(start) {
    // A UTF-8 byte order mark, as some Windows editors write, is not part of the text.
    if (start == 0 && text_.starts_with("\xEF\xBB\xBF")) pos_ = 3;
}

void TextScanner::check_byte(std::size_t at) const {
    if (!is_binary(text_[at])) return;
    TextToken t;
    t.line = line_;
    t.col = static_cast<int>(at - line_start_ + 1);
    fail(t, fmt::format("unexpected byte 0x{:02x} in a text file (is it binary?)",
                        static_cast<unsigned char>(text_[at])));
}

void TextScanner::skip_blanks(bool across_lines) {
    while (pos_ < text_.size()) {
        char c = text_[pos_];
        if (c == '\n') {
            if (!across_lines) return;
            ++pos_;
            ++line_;
            line_start_ = pos_;
        } else if (is_space(c)) {
            ++pos_;
        } else if (c == '#' && hash_comments_) {
            while (pos_ < text_.size() && text_[pos_] != '\n') check_byte(pos_++);
        } else {
            check_byte(pos_);
            return;
        }
    }
}

TextToken TextScanner::here(bool end_of_file) const {
    TextToken t;
    t.line = line_;
    t.col = static_cast<int>(pos_ - line_start_ + 1);
    t.end_of_file = end_of_file;
    return t;
}

TextToken TextScanner::next() {
    skip_blanks(true);
    TextToken t = here(pos_ >= text_.size());
    std::size_t start = pos_;
    while (pos_ < text_.size()) {
        char c = text_[pos_];
        if (c == '\n' || is_space(c) || (c == '#' && hash_comments_)) break;
        check_byte(pos_);
        ++pos_;
    }
    t.text = text_.substr(start, pos_ - start);
    return t;
}

TextToken TextScanner::next_on_line() {
    skip_blanks(false);
    if (pos_ >= text_.size() || text_[pos_] == '\n') return here(pos_ >= text_.size());
    return next();
}

void TextScanner::skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') check_byte(pos_++);
    if (pos_ < text_.size()) {
        ++pos_;
        ++line_;
        line_start_ = pos_;
    }
}

void TextScanner::fail(const TextToken& t, const std::string& message) const {
    throw token_error(file_, t, message);
}

double TextScanner::number(const TextToken& t, std::string_view what) const {
    double v = 0.0;
    bool out_of_range = false;
    if (!parse_double(t.text, v, out_of_range))
        fail(t, fmt::format("expected {}, found {}", what, describe(t)));
    if (out_of_range) fail(t, fmt::format("number {} is out of range", describe(t)));
    return v;
}

double TextScanner::coordinate(const TextToken& t, std::string_view what) const {
    double v = number(t, fmt::format("a {}", what));
    if (const char* problem = limits::coordinate_problem(v))
        fail(t, fmt::format("{} {} {}", what, describe(t), problem));
    return v;
}

std::int64_t TextScanner::integer(const TextToken& t, std::string_view what) const {
    std::int64_t v = 0;
    bool out_of_range = false;
    if (!parse_integer(t.text, v, out_of_range))
        fail(t, fmt::format("expected {}, found {}", what, describe(t)));
    if (out_of_range) fail(t, fmt::format("number {} is out of range", describe(t)));
    return v;
}

}  // namespace strahl

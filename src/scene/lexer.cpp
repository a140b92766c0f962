// The scene lexer. Rules (docs/scene-format.md, "Tokens"): identifiers [A-Za-z_][A-Za-z0-9_]*,
// numbers as in C without hex or inf/nan, double-quoted one-line strings, '#' comments.
#include "scene/lexer.h"

#include <charconv>
#include <system_error>

#include "core/decimal_number.h"

namespace strahl {

namespace {

// Character classes by hand rather than <cctype>: those depend on the C locale and take ints.
bool is_digit(char c) {
    return c >= '0' && c <= '9';
}
bool is_alpha(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}
bool is_ident_start(char c) {
    return is_alpha(c) || c == '_';
}
bool is_ident_char(char c) {
    return is_ident_start(c) || is_digit(c);
}
bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

/// A number is scanned as the longest run of these characters and then checked as a whole, so
/// "1.2.3", "3abc" and "1-2" are one malformed number rather than several surprising tokens.
bool is_number_char(char c) {
    return is_ident_char(c) || c == '.' || c == '+' || c == '-';
}
bool is_number_start(char c) {
    return is_digit(c) || c == '.' || c == '+' || c == '-';
}

}  // namespace

class TokenStream::Lexer {
public:
    Lexer(std::string_view text, const std::string& file) : text_(text), file_(file) {
        // A UTF-8 byte order mark (some Windows editors write one) is not part of the text.
        if (text_.substr(0, 3) == "\xEF\xBB\xBF") line_start_ = pos_ = 3;
    }

    /// The next token; after the last, the end token placed just after the last character.
    Token next() {
        skip_space_and_comments();
        if (pos_ >= text_.size()) return Token{TokenKind::end, "", 0.0, loc_at(pos_)};
        return next_token();
    }

private:
    std::string_view text_;
    FileName file_;
    size_t pos_ = 0;
    int line_ = 1;
    size_t line_start_ = 0;  ///< offset of the first byte of the current line

    SourceLoc loc_at(size_t offset) const {
        return SourceLoc{file_, line_, static_cast<int>(offset - line_start_) + 1};
    }

    void skip_space_and_comments() {
        while (pos_ < text_.size()) {
            char c = text_[pos_];
            if (c == '\n') {
                ++line_;
                line_start_ = ++pos_;
            } else if (is_space(c)) {
                ++pos_;
            } else if (c == '#') {
                // Anything may stand in a comment, NUL bytes included; it ends at the newline.
                while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
            } else {
                return;
            }
        }
    }

    Token next_token() {
        size_t start = pos_;
        char c = text_[pos_];
        if (c == '{' || c == '}') {
            ++pos_;
            return Token{c == '{' ? TokenKind::open_brace : TokenKind::close_brace,
                         std::string(1, c), 0.0, loc_at(start)};
        }
        if (is_ident_start(c)) {
            while (pos_ < text_.size() && is_ident_char(text_[pos_])) ++pos_;
            return Token{TokenKind::identifier, std::string(text_.substr(start, pos_ - start)), 0.0,
                         loc_at(start)};
        }
        if (is_number_start(c)) return number(start);
        if (c == '"') return string(start);
        throw InputError(loc_at(start), "unexpected character '" +
                                            printable_char(static_cast<unsigned char>(c)) + "'");
    }

    Token number(size_t start) {
        while (pos_ < text_.size() && is_number_char(text_[pos_])) ++pos_;
        std::string_view spelling = text_.substr(start, pos_ - start);
        SourceLoc loc = loc_at(start);
        if (!is_decimal_number(spelling)) {
            throw InputError(loc, "malformed number '" + std::string(spelling) + "'");
        }
        // from_chars takes no leading '+'.
        std::string_view digits = spelling[0] == '+' ? spelling.substr(1) : spelling;
        double value = 0.0;
        auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
        if (ec == std::errc::result_out_of_range) {
            throw InputError(loc, "number '" + std::string(spelling) + "' is out of range");
        }
        if (ec != std::errc() || end != digits.data() + digits.size()) {
            throw InputError(loc, "malformed number '" + std::string(spelling) + "'");
        }
        return Token{TokenKind::number, std::string(spelling), value, loc};
    }

    Token string(size_t start) {
        SourceLoc loc = loc_at(start);
        auto at_line_end = [&](size_t offset) {
            return offset >= text_.size() || text_[offset] == '\n' || text_[offset] == '\r';
        };
        std::string value;
        ++pos_;  // the opening quote
        while (true) {
            if (at_line_end(pos_)) {
                throw InputError(loc,
                                 "unterminated string (a string must end on the line where "
                                 "it starts)");
            }
            char c = text_[pos_];
            if (c == '"') {
                ++pos_;
                return Token{TokenKind::string, value, 0.0, loc};
            }
            if (c == '\\' && !at_line_end(pos_ + 1)) {
                char escaped = text_[pos_ + 1];
                if (escaped == '"' || escaped == '\\') {
                    value += escaped;
                    pos_ += 2;
                    continue;
                }
                throw InputError(loc_at(pos_),
                                 "unknown escape '\\" +
                                     printable_char(static_cast<unsigned char>(escaped)) +
                                     "' in string (only \\\" and \\\\ are allowed)");
            }
            auto byte = static_cast<unsigned char>(c);
            if ((byte < 0x20 && c != '\t') || byte == 0x7F) {
                throw InputError(loc_at(pos_),
                                 "unexpected character '" + printable_char(byte) + "' in string");
            }
            value += c;
            ++pos_;
        }
    }
};

std::vector<Token> lex(std::string_view text, const std::string& file) {
    TokenStream stream(text, file);
    std::vector<Token> tokens;
    do tokens.push_back(stream.next());
    while (tokens.back().kind != TokenKind::end);
    return tokens;
}

TokenStream::TokenStream(std::string_view text, const std::string& file)
    : lexer_(std::make_unique<Lexer>(text, file)), current_(lexer_->next()) {}

TokenStream::~TokenStream() = default;
TokenStream::TokenStream(TokenStream&&) noexcept = default;

Token TokenStream::next() {
    if (current_.kind == TokenKind::end) return current_;
    Token t = std::move(current_);
    current_ = lexer_->next();
    return t;
}

std::string printable_char(unsigned char c) {
    if (c > 0x20 && c < 0x7F) return std::string(1, static_cast<char>(c));
    const char* hex = "0123456789ABCDEF";
    return std::string("\\x") + hex[c >> 4] + hex[c & 0xF];
}

std::string describe(const Token& token) {
    switch (token.kind) {
        case TokenKind::identifier: return "'" + token.text + "'";
        case TokenKind::number: return "number '" + token.text + "'";
        case TokenKind::string: return "string \"" + token.text + "\"";
        case TokenKind::open_brace: return "'{'";
        case TokenKind::close_brace: return "'}'";
        case TokenKind::end: return "end of file";
    }
    return "?";
}

}  // namespace strahl

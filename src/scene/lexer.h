// The lexer: scene text in, tokens with positions out. It knows the spelling of identifiers,
// numbers, strings, braces and comments, and nothing about what they mean.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "scene/token.h"

namespace strahl {

/// Splits `text` into tokens, the last of which is always a TokenKind::end token placed just
/// after the last character. `file` goes into every token's SourceLoc. Throws InputError at the
/// first bad character, unterminated string or malformed number.
std::vector<Token> lex(std::string_view text, const std::string& file);

/// The same tokens one at a time, for a reader that looks one token ahead: an NFF database is
/// read without holding all its tokens (fresh memory costs a page fault per 4 KiB, and a
/// file's worth of tokens takes ten times its size). `text` must outlive the stream. The
/// InputError lex() would throw comes when the stream reaches the bad spot.
class TokenStream {
public:
    TokenStream(std::string_view text, const std::string& file);
    ~TokenStream();
    TokenStream(TokenStream&&) noexcept;

    /// The next token, not consumed.
    const Token& peek() const { return current_; }
    /// Consumes the next token; at the end, the end token again and again.
    Token next();

private:
    class Lexer;
    std::unique_ptr<Lexer> lexer_;
    Token current_;
};

/// A byte as shown in messages: itself if it is printable ASCII, otherwise \xNN.
std::string printable_char(unsigned char c);

}  // namespace strahl

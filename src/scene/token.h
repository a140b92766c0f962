// The tokens of the .scene format, as the lexer hands them to the parser. Every token carries
// its position, so any later stage can point at the exact spot in the file.
#pragma once

#include <cstdint>
#include <string>

#include "core/diag.h"

namespace strahl {

enum class TokenKind : std::uint8_t {
    identifier,   ///< [A-Za-z_][A-Za-z0-9_]*: statement and parameter names, also nan and inf
    number,       ///< a finite double; `text` keeps the spelling for messages
    string,       ///< "..."; `text` holds the contents with escapes resolved
    open_brace,   ///< {
    close_brace,  ///< }
    end,          ///< end of the file; always the last token
};

struct Token {
    TokenKind kind = TokenKind::end;
    std::string text;     ///< identifier or number as written, or the string's contents
    double number = 0.0;  ///< the value of a number token
    SourceLoc loc;
};

/// How a token is named in messages: "number '3'", "string \"glass\"", "'}'", "end of file".
std::string describe(const Token& token);

}  // namespace strahl

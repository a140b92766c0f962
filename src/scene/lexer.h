// The lexer: scene text in, tokens with positions out. It knows the spelling of identifiers,
// numbers, strings, braces and comments, and nothing about what they mean.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scene/token.h"

namespace strahl {

/// Splits `text` into tokens, the last of which is always a TokenKind::end token placed just
/// after the last character. `file` goes into every token's SourceLoc. Throws InputError at the
/// first bad character, unterminated string or malformed number.
std::vector<Token> lex(std::string_view text, const std::string& file);

/// A byte as shown in messages: itself if it is printable ASCII, otherwise \xNN.
std::string printable_char(unsigned char c);

}  // namespace strahl

// The parser: tokens in, syntax tree out. It knows only the grammar in scene/syntax.h, not which
// statements or parameters exist, so it needs no schema and never changes when one is added.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scene/syntax.h"
#include "scene/token.h"

namespace strahl {

/// Blocks nested deeper than this are an error; it keeps the recursive parser's stack small.
inline constexpr int kMaxBlockNesting = 64;

/// Builds the tree for one file from its tokens (which end with a TokenKind::end token).
/// Throws InputError at the first syntax error.
syntax::File parse(const std::vector<Token>& tokens, const std::string& file);

/// lex() followed by parse().
syntax::File parse_text(std::string_view text, const std::string& file);

}  // namespace strahl

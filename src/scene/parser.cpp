// Recursive-descent parser for the grammar in scene/syntax.h. One token of lookahead decides
// everything, except `IDENT STRING`, where the token after the string tells a labelled block
// (`material "glass" {`) from a parameter with a string value (`material "glass"`).
#include "scene/parser.h"

#include <algorithm>

#include "scene/lexer.h"

namespace strahl {

namespace {

class Parser {
public:
    explicit Parser(const std::vector<Token>& tokens) : tokens_(tokens) {}

    std::vector<syntax::Item> top_level() { return items(nullptr, 0); }

private:
    const std::vector<Token>& tokens_;
    size_t pos_ = 0;

    // The end token is never consumed, so peeking past the end stays on it.
    const Token& peek(size_t ahead = 0) const {
        return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)];
    }
    const Token& take() {
        const Token& t = peek();
        if (t.kind != TokenKind::end) ++pos_;
        return t;
    }

    /// Items up to the '}' that closes `open` (or to the end of the file when `open` is null).
    std::vector<syntax::Item> items(const syntax::Block* open, int depth) {
        std::vector<syntax::Item> result;
        while (true) {
            const Token& t = peek();
            switch (t.kind) {
                case TokenKind::identifier: result.push_back(item(depth)); break;
                case TokenKind::close_brace:
                    if (open) return result;
                    throw InputError(t.loc, "unexpected '}'");
                case TokenKind::end:
                    if (!open) return result;
                    throw InputError(t.loc, "expected '}' to close '" + open->name +
                                                "' opened at " + line_col(open->loc) +
                                                ", found end of file");
                default: {
                    std::string message =
                        "expected a statement or parameter name, found " + describe(t);
                    // At the top level, where every item is a statement, `sphere 5 {` parses
                    // as a parameter with a value: the label was meant.
                    const auto* param =
                        result.empty() ? nullptr : std::get_if<syntax::Param>(&result.back());
                    if (!open && t.kind == TokenKind::open_brace && param &&
                        param->values.size() == 1 &&
                        param->values[0].kind == syntax::Value::Kind::number)
                        message += " (a label is a string: " + param->name + " \"" +
                                   param->values[0].text + "\" { ... })";
                    throw InputError(t.loc, message);
                }
            }
        }
    }

    syntax::Item item(int depth) {
        const Token& name = take();
        bool labelled = peek().kind == TokenKind::string && peek(1).kind == TokenKind::open_brace;
        if (labelled || peek().kind == TokenKind::open_brace) return block(name, labelled, depth);

        syntax::Param param{name.text, name.loc, {}, {}};
        while (peek().kind == TokenKind::number || peek().kind == TokenKind::string) {
            const Token& v = take();
            auto kind = v.kind == TokenKind::number ? syntax::Value::Kind::number
                                                    : syntax::Value::Kind::string;
            param.values.push_back(syntax::Value{kind, v.number, v.text, v.loc});
        }
        param.ended_by = peek();
        return param;
    }

    syntax::Block block(const Token& name, bool labelled, int depth) {
        if (depth + 1 > kMaxBlockNesting) {
            throw InputError(name.loc, "blocks are nested too deeply (more than " +
                                           std::to_string(kMaxBlockNesting) + " levels)");
        }
        syntax::Block b;
        b.name = name.text;
        b.loc = name.loc;
        if (labelled) {
            const Token& label = take();
            b.label = syntax::Value{syntax::Value::Kind::string, 0.0, label.text, label.loc};
        }
        take();  // '{'
        b.items = items(&b, depth + 1);
        b.end = take().loc;  // '}'
        return b;
    }
};

}  // namespace

syntax::File parse(const std::vector<Token>& tokens, const std::string& file) {
    if (tokens.empty()) return syntax::File{file, {}};
    return syntax::File{file, Parser(tokens).top_level()};
}

syntax::File parse_text(std::string_view text, const std::string& file) {
    return parse(lex(text, file), file);
}

}  // namespace strahl

// The syntax tree of a .scene file: what the parser found, before anything is checked against
// the statements and parameters the format defines (that is the builder's job).
//
//     file  := item*
//     item  := IDENT [STRING] '{' item* '}'   a block, optionally labelled
//            | IDENT (NUMBER | STRING)*        a parameter
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "scene/token.h"

namespace strahl::syntax {

/// One value of a parameter: a number or a string.
struct Value {
    enum class Kind : std::uint8_t { number, string };
    Kind kind = Kind::number;
    double number = 0.0;
    std::string text;  ///< the number as written, or the string's contents
    SourceLoc loc;
};

/// `name value*`, e.g. `center 0 1 0` or `material "glass"` or the flag `open`.
struct Param {
    std::string name;
    SourceLoc loc;  ///< of the name
    std::vector<Value> values;
    /// The token that ended the value list. When a value is missing it tells the builder what
    /// stood there instead: `radius nan` ends at the identifier 'nan'.
    Token ended_by;
};

struct Block;
/// Items keep their order, because at the top level order matters (materials before use).
using Item = std::variant<Param, Block>;

/// `name ["label"] { item* }`, e.g. `material "glass" { ior 1.5 }`.
struct Block {
    std::string name;
    SourceLoc loc;  ///< of the name
    std::optional<Value> label;
    std::vector<Item> items;
    SourceLoc end;  ///< of the closing '}'
};

/// A whole file: its top-level items.
struct File {
    std::string name;
    std::vector<Item> items;
};

/// The name and position of an item, whichever kind it is.
inline const std::string& name_of(const Item& item) {
    return std::visit([](const auto& i) -> const std::string& { return i.name; }, item);
}
inline const SourceLoc& loc_of(const Item& item) {
    return std::visit([](const auto& i) -> const SourceLoc& { return i.loc; }, item);
}

}  // namespace strahl::syntax

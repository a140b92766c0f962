// The statements of the .scene format and the parameters each block accepts: the one table the
// builder checks blocks against. docs/scene-format.md documents the same table for people.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace strahl {

/// What a parameter takes after its name.
enum class Expect : std::uint8_t {
    number,        ///< one number
    whole_number,  ///< one number without a fraction (image sizes, counts)
    vec3,          ///< three numbers: x y z
    rgb,           ///< three numbers: r g b
    string,        ///< one string
    flag,          ///< nothing: `open`
    block,         ///< a nested block: `checker { ... }`
    material,      ///< a material name (string) or an inline `material { ... }` block
    points,        ///< three or more points, three numbers each: x y z x y z x y z ...
    rotation,      ///< four numbers: an axis x y z and an angle in degrees
    scale,         ///< one number (the same on every axis) or three (x y z)
};

struct ParamSpec {
    std::string_view name;
    Expect expect = Expect::number;
    bool required = false;
    /// May be given more than once: the transform steps, which apply in the order written.
    bool repeatable = false;
};

/// The parameters of one kind of block (sphere, material, checker, ...).
struct Schema {
    std::string_view name;
    std::vector<ParamSpec> params;
    /// Shape blocks stand inside it, besides its parameters (the CSG blocks).
    bool has_shapes = false;

    const ParamSpec* find(std::string_view param) const;
    std::vector<std::string_view> names() const;
};

/// The schema of a block kind; every name the builder asks for exists (std::logic_error if not).
const Schema& schema(std::string_view block);

/// Every top-level keyword: the block statements and `include`.
std::span<const std::string_view> statement_names();
bool is_statement(std::string_view name);

/// The statements that make a shape: the primitives and the CSG blocks.
std::span<const std::string_view> shape_names();
bool is_shape(std::string_view name);

/// Whether some block of the format has a parameter of this name.
bool is_parameter_anywhere(std::string_view name);

/// A note to add to the "unknown statement" error for a name that is not a statement but looks
/// meant as one: a transform step outside its shape.
std::optional<std::string> statement_note(std::string_view name);

/// How an expectation reads in messages: "a number", "3 numbers (x y z)", ...
std::string expects_phrase(Expect expect);

}  // namespace strahl

// The table of statements and parameters. Order matters only for messages: parameters are
// listed in this order in "its parameters: ..." hints, and ties between suggestions go to the
// earlier one.
#include "scene/schema.h"

#include <algorithm>
#include <stdexcept>

namespace strahl {

namespace {

/// A shape's parameters followed by the transform steps every shape block takes.
std::vector<ParamSpec> placed(std::vector<ParamSpec> params) {
    params.push_back({"translate", Expect::vec3, false, true});
    params.push_back({"rotate", Expect::rotation, false, true});
    params.push_back({"scale", Expect::scale, false, true});
    return params;
}

/// A CSG block: shape blocks inside, one material, and a transform for the whole.
Schema csg_schema(std::string_view name) {
    return {name, placed({{"material", Expect::material}}), true};
}

const std::vector<Schema>& all_schemas() {
    static const std::vector<Schema> schemas = {
        {"image",
         {{"width", Expect::whole_number},
          {"height", Expect::whole_number},
          {"samples", Expect::whole_number},
          {"max_depth", Expect::whole_number},
          {"background", Expect::rgb},
          {"cutoff", Expect::number}}},
        {"perspective",
         {{"eye", Expect::vec3, true},
          {"look_at", Expect::vec3, true},
          {"up", Expect::vec3},
          {"fov", Expect::number}}},
        {"orthographic",
         {{"eye", Expect::vec3, true},
          {"look_at", Expect::vec3, true},
          {"up", Expect::vec3},
          {"width", Expect::number}}},
        {"point_light",
         {{"position", Expect::vec3, true}, {"color", Expect::rgb}, {"intensity", Expect::number}}},
        {"directional_light",
         {{"direction", Expect::vec3, true},
          {"color", Expect::rgb},
          {"intensity", Expect::number}}},
        {"ambient_light", {{"color", Expect::rgb}, {"intensity", Expect::number}}},
        {"material",
         {{"color", Expect::rgb},
          {"ambient", Expect::number},
          {"diffuse", Expect::number},
          {"specular", Expect::number},
          {"shininess", Expect::number},
          {"reflect", Expect::number},
          {"transparency", Expect::number},
          {"ior", Expect::number},
          {"checker", Expect::block}}},
        {"checker", {{"even", Expect::rgb}, {"odd", Expect::rgb}, {"size", Expect::number}}},
        {"sphere", placed({{"center", Expect::vec3, true},
                           {"radius", Expect::number, true},
                           {"material", Expect::material}})},
        {"cylinder", placed({{"base", Expect::vec3, true},
                             {"top", Expect::vec3, true},
                             {"radius", Expect::number, true},
                             {"open", Expect::flag},
                             {"infinite", Expect::flag},
                             {"material", Expect::material}})},
        {"plane", placed({{"point", Expect::vec3, true},
                          {"normal", Expect::vec3, true},
                          {"material", Expect::material}})},
        {"mesh", placed({{"file", Expect::string, true},
                         {"smooth", Expect::number},
                         {"material", Expect::material}})},
        {"cone", placed({{"base", Expect::vec3, true},
                         {"base_radius", Expect::number, true},
                         {"top", Expect::vec3, true},
                         {"top_radius", Expect::number, true},
                         {"open", Expect::flag},
                         {"material", Expect::material}})},
        {"triangle", placed({{"a", Expect::vec3, true},
                             {"b", Expect::vec3, true},
                             {"c", Expect::vec3, true},
                             {"normal_a", Expect::vec3},
                             {"normal_b", Expect::vec3},
                             {"normal_c", Expect::vec3},
                             {"material", Expect::material}})},
        {"polygon", placed({{"vertices", Expect::points, true}, {"material", Expect::material}})},
        {"box", placed({{"min", Expect::vec3, true},
                        {"max", Expect::vec3, true},
                        {"material", Expect::material}})},
        {"torus", placed({{"center", Expect::vec3, true},
                          {"axis", Expect::vec3},
                          {"major", Expect::number, true},
                          {"minor", Expect::number, true},
                          {"material", Expect::material}})},
        csg_schema("union"),
        csg_schema("intersection"),
        csg_schema("difference"),
    };
    return schemas;
}

constexpr std::string_view kStatements[] = {
    "image",         "perspective",  "orthographic", "point_light", "directional_light",
    "ambient_light", "material",     "sphere",       "cylinder",    "cone",
    "plane",         "triangle",     "polygon",      "box",         "torus",
    "union",         "intersection", "difference",   "mesh",        "include",
};

constexpr std::string_view kShapes[] = {
    "sphere", "cylinder", "cone",  "plane",        "triangle",   "polygon",
    "box",    "torus",    "union", "intersection", "difference",
};

}  // namespace

const ParamSpec* Schema::find(std::string_view param) const {
    for (const ParamSpec& p : params) {
        if (p.name == param) return &p;
    }
    return nullptr;
}

std::vector<std::string_view> Schema::names() const {
    std::vector<std::string_view> result;
    for (const ParamSpec& p : params) result.push_back(p.name);
    return result;
}

const Schema& schema(std::string_view block) {
    for (const Schema& s : all_schemas()) {
        if (s.name == block) return s;
    }
    throw std::logic_error("no schema for block '" + std::string(block) + "'");
}

std::span<const std::string_view> statement_names() {
    return kStatements;
}

bool is_statement(std::string_view name) {
    return std::find(std::begin(kStatements), std::end(kStatements), name) != std::end(kStatements);
}

std::span<const std::string_view> shape_names() {
    return kShapes;
}

bool is_shape(std::string_view name) {
    return std::find(std::begin(kShapes), std::end(kShapes), name) != std::end(kShapes);
}

bool is_parameter_anywhere(std::string_view name) {
    for (const Schema& s : all_schemas()) {
        if (s.find(name)) return true;
    }
    return false;
}

std::optional<std::string> statement_note(std::string_view name) {
    if (name == "transform" || name == "translate" || name == "rotate" || name == "scale") {
        return "a transform goes inside the shape it moves: sphere { ... translate 0 1 0 }";
    }
    return std::nullopt;
}

std::string expects_phrase(Expect expect) {
    switch (expect) {
        case Expect::number: return "a number";
        case Expect::whole_number: return "a whole number";
        case Expect::vec3: return "3 numbers (x y z)";
        case Expect::rgb: return "3 numbers (r g b)";
        case Expect::string: return "a string";
        case Expect::flag: return "no values";
        case Expect::block: return "a block";
        case Expect::material: return "a material name in quotes or a material { ... } block";
        case Expect::points: return "3 or more points of 3 numbers each (x y z x y z x y z ...)";
        case Expect::rotation: return "4 numbers (axis x y z, then the angle in degrees)";
        case Expect::scale: return "1 number or 3 numbers (x y z)";
    }
    return "?";
}

}  // namespace strahl

// Checking blocks against schemas, and the messages for everything that can be wrong with a
// parameter: unknown, repeated, wrong kind, wrong count, out of range, unused.
#include "scene/block_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/limits.h"
#include "scene/suggest.h"

namespace strahl {

namespace {

std::string describe(const syntax::Value& v) {
    return v.kind == syntax::Value::Kind::number ? "number '" + v.text + "'"
                                                 : "string \"" + v.text + "\"";
}

std::string join(std::span<const std::string_view> names) {
    std::string result;
    for (std::string_view n : names) result += (result.empty() ? "" : ", ") + std::string(n);
    return result;
}

bool is_number(const syntax::Value& v) {
    return v.kind == syntax::Value::Kind::number;
}

size_t number_count(Expect expect) {
    if (expect == Expect::rotation) return 4;
    return expect == Expect::vec3 || expect == Expect::rgb ? 3 : 1;
}

/// The word that ended a too-short value list, if it cannot be the next parameter: then it was
/// most likely meant as the missing value (`radius nan`, `material glass`).
const Token* stray_word(const syntax::Param& param, std::span<const std::string_view> neighbours) {
    const Token& t = param.ended_by;
    if (t.kind != TokenKind::identifier) return nullptr;
    if (std::find(neighbours.begin(), neighbours.end(), t.text) != neighbours.end()) return nullptr;
    return &t;
}

void check_strings(const syntax::Param& p, Expect expect,
                   std::span<const std::string_view> neighbours) {
    std::string head = quote(p.name) + " expects " + expects_phrase(expect) + ", got ";
    if (p.values.empty()) {
        if (const Token* word = stray_word(p, neighbours)) {
            throw InputError(word->loc, head + quote(word->text) +
                                            " (names go in double quotes: \"" + word->text + "\")");
        }
        throw InputError(p.loc, head + "nothing");
    }
    if (is_number(p.values[0])) throw InputError(p.values[0].loc, head + describe(p.values[0]));
    if (p.values.size() > 1) {
        throw InputError(p.values[1].loc, head + "an extra " + describe(p.values[1]));
    }
}

void check_numbers(const syntax::Param& p, Expect expect,
                   std::span<const std::string_view> neighbours) {
    std::string head = quote(p.name) + " expects " + expects_phrase(expect) + ", got ";
    for (const syntax::Value& v : p.values) {
        if (!is_number(v)) throw InputError(v.loc, head + describe(v));
    }
    size_t got = p.values.size();
    if (expect == Expect::points) {
        if (got >= 9 && got % 3 == 0) return;
        throw InputError(p.loc, head + std::to_string(got) + " numbers" +
                                    (got % 3 == 0 ? "" : ", not a multiple of 3"));
    }
    size_t want = number_count(expect);
    if (got == want || (expect == Expect::scale && got == 3)) return;
    if (got < want) {
        if (const Token* word = stray_word(p, neighbours)) {
            std::string before = got == 0 ? "" : std::to_string(got) + " and then ";
            throw InputError(word->loc, head + before + quote(word->text));
        }
    }
    throw InputError(p.loc, head + (got == 0 ? "nothing" : std::to_string(got)));
}

}  // namespace

bool ValueRange::contains(double x) const {
    bool above = lo_open ? x > lo : x >= lo;
    bool below = hi_open ? x < hi : x <= hi;
    return above && below;
}

std::string ValueRange::describe() const {
    std::string low = (lo_open ? "greater than " : "at least ") + format_number(lo);
    std::string high = (hi_open ? "less than " : "at most ") + format_number(hi);
    if (std::isinf(hi)) return low;
    if (std::isinf(lo)) return high;
    if (!lo_open && !hi_open) return "between " + format_number(lo) + " and " + format_number(hi);
    return low + " and " + high;
}

ValueRange at_least(double lo) {
    return {lo, kInfinity, false, false};
}
ValueRange greater_than(double lo) {
    return {lo, kInfinity, true, false};
}
ValueRange between(double lo, double hi) {
    return {lo, hi, false, false};
}
ValueRange above_and_at_most(double lo, double hi) {
    return {lo, hi, true, false};
}

std::string quote(std::string_view s) {
    // Appending rather than "'" + std::string(s): that form trips a false -Wrestrict in GCC 12
    // at -O3 (GCC bug 105329).
    std::string result = "'";
    result.append(s).push_back('\'');
    return result;
}

std::optional<Vec3> unit(Vec3 v) {
    double m = max_abs_component(v);
    if (!(m > 0.0)) return std::nullopt;
    v /= m;
    return v / glm::length(v);
}

std::string format_number(double x) {
    if (x == std::floor(x) && std::abs(x) < 1e7) return std::to_string(static_cast<long long>(x));
    char buf[32];
    auto result = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, result.ptr);
}

void check_values(const syntax::Param& p, Expect expect,
                  std::span<const std::string_view> neighbours) {
    switch (expect) {
        case Expect::flag:
            if (!p.values.empty()) {
                throw InputError(p.values[0].loc,
                                 quote(p.name) + " takes no values, got " + describe(p.values[0]));
            }
            return;
        case Expect::block:
            throw InputError(p.loc, quote(p.name) + " expects a block: " + p.name + " { ... }");
        case Expect::string:
        case Expect::material: check_strings(p, expect, neighbours); return;
        case Expect::number:
        case Expect::whole_number:
        case Expect::vec3:
        case Expect::rgb:
        case Expect::points:
        case Expect::rotation:
        case Expect::scale: check_numbers(p, expect, neighbours); break;
    }
    // Every number of the format is a coordinate, a size or smaller; a bigger one is a typo and
    // would only lose precision or overflow later.
    for (const syntax::Value& v : p.values) {
        if (std::abs(v.number) > limits::kMaxCoordinate) {
            throw InputError(
                v.loc, "number '" + v.text + "' is too large (numbers must be " +
                           between(-limits::kMaxCoordinate, limits::kMaxCoordinate).describe() +
                           ")");
        }
    }
}

BlockReader::BlockReader(const syntax::Block& block, const Schema& schema)
    : block_(block), schema_(schema) {
    for (const syntax::Item& item : block.items) {
        const auto* b = std::get_if<syntax::Block>(&item);
        if (b && schema.has_shapes && is_shape(b->name)) {
            shapes_.push_back(b);
            continue;
        }
        check_item(item);
        entries_.push_back(Entry{&item, false});
    }
    for (const ParamSpec& spec : schema.params) {
        if (spec.required && !has(spec.name)) {
            throw InputError(block.loc, std::string(schema.name) + " is missing " +
                                            quote(spec.name) + ", which expects " +
                                            expects_phrase(spec.expect));
        }
    }
}

void BlockReader::check_item(const syntax::Item& item) const {
    const std::string& name = syntax::name_of(item);
    const ParamSpec* spec = schema_.find(name);
    if (!spec) unknown(item);
    for (size_t i = 0; i < entries_.size() && !spec->repeatable; ++i) {
        if (syntax::name_of(*entries_[i].item) == name) {
            throw InputError(syntax::loc_of(item), "parameter " + quote(name) +
                                                       " given twice; the first is at " +
                                                       line_col(syntax::loc_of(*entries_[i].item)));
        }
    }
    if (const auto* b = std::get_if<syntax::Block>(&item)) {
        if (spec->expect != Expect::block && spec->expect != Expect::material) {
            throw InputError(
                b->loc, quote(name) + " expects " + expects_phrase(spec->expect) + ", not a block");
        }
        return;
    }
    std::vector<std::string_view> neighbours = schema_.names();
    check_values(std::get<syntax::Param>(item), spec->expect, neighbours);
}

void BlockReader::unknown(const syntax::Item& item) const {
    const std::string& name = syntax::name_of(item);
    const SourceLoc& at = syntax::loc_of(item);
    std::vector<std::string_view> names = schema_.names();
    std::string block = std::string(schema_.name);
    std::string listing = " (its parameters: " + join(names) + ")";
    if (schema_.has_shapes && is_shape(name)) {
        throw InputError(at, quote(name) + " expects a block: " + name + " { ... }");
    }
    if (schema_.has_shapes)
        listing = " (it holds shape blocks; its parameters: " + join(names) + ")";
    // Surface properties on a shape are the commonest slip: say where they go instead.
    if (schema_.find("material") && schema("material").find(name)) {
        throw InputError(at, quote(name) + " is not a parameter of " + block +
                                 "; it belongs in a material: material { " + name + " ... }");
    }
    if (is_parameter_anywhere(name)) {
        throw InputError(at, quote(name) + " is not a parameter of " + block + listing);
    }
    if (schema_.has_shapes && std::holds_alternative<syntax::Block>(item) && !is_statement(name)) {
        // A block inside a CSG block is meant as a shape.
        std::string message = "unknown shape " + quote(name) + " in " + block;
        if (auto near = suggest(name, shape_names()))
            message += "; did you mean " + quote(*near) + "?";
        throw InputError(at, message);
    }
    if (auto near = suggest(name, names)) {
        throw InputError(at, "unknown parameter " + quote(name) + " in " + block +
                                 "; did you mean " + quote(*near) + "?");
    }
    if (is_statement(name)) {
        throw InputError(at, quote(name) + " is a statement and cannot stand inside " + block +
                                 "; close the " + block + " block with '}' first");
    }
    throw InputError(at, "unknown parameter " + quote(name) + " in " + block + listing);
}

std::optional<size_t> BlockReader::find(std::string_view name) const {
    for (size_t i = 0; i < entries_.size(); ++i) {
        if (syntax::name_of(*entries_[i].item) == name) return i;
    }
    return std::nullopt;
}

bool BlockReader::has(std::string_view name) const {
    return find(name).has_value();
}

SourceLoc BlockReader::loc(std::string_view name) const {
    std::optional<size_t> i = find(name);
    return i ? syntax::loc_of(*entries_[*i].item) : block_.loc;
}

const syntax::Item* BlockReader::item(std::string_view name) {
    std::optional<size_t> i = find(name);
    if (!i) return nullptr;
    entries_[*i].used = true;
    return entries_[*i].item;
}

const syntax::Param* BlockReader::param(std::string_view name) {
    const syntax::Item* i = item(name);
    return i ? std::get_if<syntax::Param>(i) : nullptr;
}

double BlockReader::number(std::string_view name, double fallback, const ValueRange& range) {
    const syntax::Param* p = param(name);
    if (!p) return fallback;
    const syntax::Value& v = p->values[0];
    if (!range.contains(v.number)) {
        throw InputError(v.loc, quote(name) + " must be " + range.describe() + ", got " + v.text);
    }
    return v.number;
}

int BlockReader::whole_number(std::string_view name, int fallback, int lo, int hi) {
    const syntax::Param* p = param(name);
    if (!p) return fallback;
    const syntax::Value& v = p->values[0];
    if (v.number != std::floor(v.number)) {
        throw InputError(v.loc, quote(name) + " must be a whole number, got " + v.text);
    }
    ValueRange range = between(lo, hi);
    if (!range.contains(v.number)) {
        throw InputError(v.loc, quote(name) + " must be " + range.describe() + ", got " + v.text);
    }
    return static_cast<int>(v.number);
}

Vec3 BlockReader::vec3(std::string_view name, const Vec3& fallback) {
    const syntax::Param* p = param(name);
    if (!p) return fallback;
    return Vec3{p->values[0].number, p->values[1].number, p->values[2].number};
}

Color BlockReader::color(std::string_view name, const Color& fallback) {
    const syntax::Param* p = param(name);
    if (!p) return fallback;
    for (const syntax::Value& v : p->values) {
        if (v.number < 0.0) {
            throw InputError(v.loc, quote(name) + " must not be negative, got " + v.text);
        }
    }
    return Color{p->values[0].number, p->values[1].number, p->values[2].number};
}

std::vector<Vec3> BlockReader::points(std::string_view name) {
    std::vector<Vec3> result;
    const syntax::Param* p = param(name);
    if (!p) return result;
    for (size_t k = 0; k + 2 < p->values.size(); k += 3)
        result.push_back({p->values[k].number, p->values[k + 1].number, p->values[k + 2].number});
    return result;
}

std::vector<const syntax::Param*> BlockReader::in_order(std::span<const std::string_view> names) {
    std::vector<const syntax::Param*> result;
    for (Entry& e : entries_) {
        const std::string& n = syntax::name_of(*e.item);
        if (std::find(names.begin(), names.end(), n) == names.end()) continue;
        e.used = true;
        result.push_back(&std::get<syntax::Param>(*e.item));
    }
    return result;
}

bool BlockReader::flag(std::string_view name) {
    return param(name) != nullptr;
}

void BlockReader::finish() const {
    for (const Entry& e : entries_) {
        if (!e.used) {
            throw InputError(
                syntax::loc_of(*e.item),
                quote(syntax::name_of(*e.item)) + " is not used in " + std::string(schema_.name));
        }
    }
}

}  // namespace strahl

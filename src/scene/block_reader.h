// Reads one block of the syntax tree against its schema, pbrt's ParameterDictionary in small:
// names, repeats and value counts are checked in file order when the reader is made; the getters
// hand out typed values with range checks and remember what was read, so finish() can reject a
// parameter that was given but would be silently ignored.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"
#include "scene/schema.h"
#include "scene/syntax.h"

namespace strahl {

/// An interval of allowed values, each end open or closed, that can describe itself in
/// messages ("between 0 and 1", "greater than 0 and at most 179").
struct ValueRange {
    double lo = -kInfinity;
    double hi = kInfinity;
    bool lo_open = false;
    bool hi_open = false;

    bool contains(double x) const;
    std::string describe() const;
};

ValueRange at_least(double lo);                      ///< [lo, inf)
ValueRange greater_than(double lo);                  ///< (lo, inf)
ValueRange between(double lo, double hi);            ///< [lo, hi]
ValueRange above_and_at_most(double lo, double hi);  ///< (lo, hi]

/// A name as messages quote it: 'radius'.
std::string quote(std::string_view s);

/// A number for messages: whole numbers as integers, the rest in the shortest form that reads
/// back exactly.
std::string format_number(double x);

/// The unit vector along v, or nothing for the zero vector. Scaling by the largest component
/// first keeps tiny and huge vectors from underflowing or overflowing in the length.
std::optional<Vec3> unit(Vec3 v);

/// Checks that a parameter's values are what `expect` asks for (count and kinds) and that every
/// number lies within ±limits::kMaxCoordinate. `neighbours` are the names allowed next to it; a
/// missing value followed by any other word is reported at that word ("'radius' expects a
/// number, got 'nan'"). Throws InputError.
void check_values(const syntax::Param& param, Expect expect,
                  std::span<const std::string_view> neighbours);

class BlockReader {
public:
    /// Checks every item of the block against the schema, in file order, then that every
    /// required parameter is there. Throws InputError at the first problem. Shape blocks inside
    /// a schema that has_shapes are not parameters: they are listed by shapes().
    BlockReader(const syntax::Block& block, const Schema& schema);

    const syntax::Block& block() const { return block_; }
    bool has(std::string_view name) const;
    /// Where the parameter was given, or the block itself if it was not.
    SourceLoc loc(std::string_view name) const;

    // The getters return `fallback` when the parameter is absent and mark it used otherwise.
    double number(std::string_view name, double fallback, const ValueRange& range = {});
    int whole_number(std::string_view name, int fallback, int lo, int hi);
    Vec3 vec3(std::string_view name, const Vec3& fallback = Vec3{0.0});
    Color color(std::string_view name, const Color& fallback);  ///< components must be >= 0
    bool flag(std::string_view name);
    /// The points of an Expect::points parameter (empty if absent).
    std::vector<Vec3> points(std::string_view name);
    /// The raw item (a Param or a Block), for parameters that take either; nullptr if absent.
    const syntax::Item* item(std::string_view name);
    /// Every parameter named in `names`, in file order: the repeatable ones, whose order counts.
    std::vector<const syntax::Param*> in_order(std::span<const std::string_view> names);
    /// The shape blocks inside, in file order.
    const std::vector<const syntax::Block*>& shapes() const { return shapes_; }

    /// Throws for the first parameter (in file order) that no getter asked for.
    void finish() const;

private:
    struct Entry {
        const syntax::Item* item = nullptr;
        bool used = false;
    };
    const syntax::Block& block_;
    const Schema& schema_;
    std::vector<Entry> entries_;  ///< one per parameter, in file order
    std::vector<const syntax::Block*> shapes_;

    std::optional<size_t> find(std::string_view name) const;
    const syntax::Param* param(std::string_view name);
    void check_item(const syntax::Item& item) const;
    [[noreturn]] void unknown(const syntax::Item& item) const;
};

}  // namespace strahl

// CSG (constructive solid geometry): the union, intersection or difference of solids, nested to
// any depth. Both queries come from the leaves' crossings of the whole line, merged in t order:
// the result enters or exits where the boolean of the leaves' inside states changes.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/bounds.h"
#include "core/range.h"
#include "core/ray.h"
#include "geometry/crossing.h"
#include "geometry/on_surface.h"
#include "geometry/shape_fwd.h"

namespace strahl {

enum class CsgOp : std::uint8_t {
    unite,      ///< inside any child
    intersect,  ///< inside every child
    subtract,   ///< inside the first child and none of the others
};

/// One operation over two or more children (one is allowed for union and intersection).
struct CsgNode {
    CsgOp op = CsgOp::unite;
    /// A child i >= 0 is CsgTree::leaves[i]; a child i < 0 is the node nodes[-1 - i].
    std::vector<std::int32_t> children;
};

struct CsgTree {
    std::vector<CsgNode> nodes;  ///< nodes[0] is the root; a node's child nodes come after it
    /// Solid primitives, plain or Transformed; never a Csg, transformed or not: nested CSG
    /// becomes nodes of this tree, so a leaf index names one surface.
    std::vector<Shape> leaves;
    /// Per leaf: subtracted an odd number of times on the way down from the root, so the
    /// result lies outside the leaf's surface and its outward normal points into the result.
    std::vector<bool> flipped;
    Bounds box;
};

/// A CSG solid. The tree is shared (copying the primitive is cheap) and never changes once made.
struct Csg {
    std::shared_ptr<const CsgTree> tree;
};

/// `op` over `children`: solids, plain or Transformed, or Csg, transformed or not (their trees
/// become nested nodes, a transform passed on to each of their leaves). Requires a child (two
/// for a difference), no bare surfaces, and at most kMaxCsgLeaves leaves in all (the scene
/// builder checks).
Csg make_csg(CsgOp op, const std::vector<Shape>& children);

inline constexpr int kMaxCsgLeaves = 32767;  ///< Hit::leaf is 16 bits

/// The first enter or exit of the result strictly inside `range`; touches are not hits.
std::optional<Hit> first_hit(const Csg& csg, const Ray& ray, Range range);
/// Where the result's state changes, each marked with the leaf (Crossing::leaf) and part whose
/// surface it is; leaf crossings at the same distance are taken together, so surfaces that
/// coincide leave no zero-length pieces. A leaf's touch is kept where it lies on the result's
/// boundary.
void crossings(const Csg& csg, const Ray& line, CrossingList& out);
/// The surface of leaf `leaf` at p; its normal turned round for a subtracted leaf, so it points
/// out of the result. Without a leaf (-1), the leaf whose surface lies nearest p.
OnSurface surface_at(const Csg& csg, const Vec3& p, Part part, int leaf);
/// Union: the children's boxes merged; intersection: their overlap; difference: the first's.
Bounds bounds(const Csg& csg);

/// The keyword in the scene format: "union", "intersection", "difference".
const char* to_string(CsgOp op);

}  // namespace strahl

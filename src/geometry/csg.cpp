// CSG trees: building them, and the walk along a line that answers both queries.
#include "geometry/csg.h"

#include <algorithm>
#include <cmath>

#include "core/numeric.h"
#include "geometry/shape.h"

namespace strahl {

namespace {

/// What a walk needs besides the tree: the leaves' crossings and which leaves it is inside.
/// One per thread, reused: first_hit has no caller-owned list to borrow, and an allocation per
/// ray would cost more than the walk itself. A walk never starts another (leaves are not CSG).
struct Scratch {
    CrossingList events;
    std::vector<std::uint8_t> inside;
};

Scratch& scratch() {
    thread_local Scratch s;
    return s;
}

/// Whether the point the leaves' states describe is inside node `node`. Short-circuits, so a
/// union stops at its first child that holds the point.
bool inside_node(const CsgTree& tree, std::int32_t node, const std::uint8_t* inside) {
    const CsgNode& n = tree.nodes[static_cast<size_t>(node)];
    auto holds = [&](std::int32_t child) {
        return child >= 0 ? inside[child] != 0 : inside_node(tree, -1 - child, inside);
    };
    switch (n.op) {
        case CsgOp::unite: return std::any_of(n.children.begin(), n.children.end(), holds);
        case CsgOp::intersect: return std::all_of(n.children.begin(), n.children.end(), holds);
        case CsgOp::subtract:
            return holds(n.children[0]) &&
                   std::none_of(n.children.begin() + 1, n.children.end(), holds);
    }
    return false;
}

Bounds node_bounds(const CsgTree& tree, std::int32_t node) {
    const CsgNode& n = tree.nodes[static_cast<size_t>(node)];
    auto child_box = [&](std::int32_t child) {
        return child >= 0 ? bounds(tree.leaves[static_cast<size_t>(child)])
                          : node_bounds(tree, -1 - child);
    };
    Bounds box = child_box(n.children[0]);
    if (n.op == CsgOp::subtract) return box;  // the others only take away
    for (size_t k = 1; k < n.children.size(); ++k) {
        Bounds b = child_box(n.children[k]);
        if (n.op == CsgOp::unite) {
            box.expand(b);
        } else {
            box.lo = glm::max(box.lo, b.lo);
            box.hi = glm::min(box.hi, b.hi);
        }
    }
    return box.empty() ? Bounds{} : box;
}

/// Sorts the leaves' crossings by t. Each leaf's own are in order already, and ties keep leaf
/// order (the sort is stable), so the walk does not depend on how the sort breaks them.
void sort_by_t(CrossingList& events) {
    stable_sort_crossings(events, [](const Crossing& a, const Crossing& b) { return a.t < b.t; });
}

/// Walks the whole line from -inf, where every leaf is outside, and calls emit(crossing) at
/// each place where the result's state changes or a leaf's touch lies on its boundary, in
/// increasing t; emit returns false to stop.
template <class Emit>
void walk(const CsgTree& tree, const Ray& line, Emit&& emit) {
    Scratch& s = scratch();
    s.events.clear();
    for (size_t i = 0; i < tree.leaves.size(); ++i) {
        size_t first = s.events.size();
        crossings(tree.leaves[i], line, s.events);
        for (size_t k = first; k < s.events.size(); ++k)
            s.events[k].element = static_cast<std::int32_t>(i);
    }
    sort_by_t(s.events);
    s.inside.assign(tree.leaves.size(), 0);
    std::uint8_t* inside = s.inside.data();

    const double len = glm::length(line.dir);
    auto same_place = [&](double a, double b) {
        if (a == b) return true;  // also both -inf or both +inf
        if (!std::isfinite(a) || !std::isfinite(b)) return false;
        // Each leaf's t carries rounding of the way travelled as well as of the point's size.
        return (b - a) * len <=
               kCoincidentRel * (1.0 + std::max(max_abs_component(line.at(b)), std::abs(b) * len));
    };

    const CrossingList& ev = s.events;
    bool state = false;
    for (size_t i = 0; i < ev.size();) {
        size_t end = i + 1;
        while (end < ev.size() && same_place(ev[end - 1].t, ev[end].t)) ++end;
        for (size_t k = i; k < end; ++k) {
            if (ev[k].kind != CrossingKind::touch)
                inside[ev[k].element] = ev[k].kind == CrossingKind::enter ? 1 : 0;
        }
        bool now = inside_node(tree, 0, inside);
        const Crossing* at = nullptr;
        if (now != state) {
            // The surface is that of a leaf whose own change moves the result the same way:
            // entering a leaf that is added, or leaving one that is subtracted.
            for (size_t k = i; k < end && !at; ++k) {
                const Crossing& c = ev[k];
                if (c.kind == CrossingKind::touch) continue;
                bool inwards =
                    (c.kind == CrossingKind::enter) != tree.flipped[static_cast<size_t>(c.element)];
                if (inwards == now) at = &c;
            }
            for (size_t k = i; k < end && !at; ++k)
                if (ev[k].kind != CrossingKind::touch) at = &ev[k];
            state = now;
        } else {
            // A touch is on the boundary if the leaf's state, changed for that one point, would
            // change the result's.
            for (size_t k = i; k < end && !at; ++k) {
                const Crossing& c = ev[k];
                if (c.kind != CrossingKind::touch) continue;
                inside[c.element] ^= 1;
                if (inside_node(tree, 0, inside) != state) at = &c;
                inside[c.element] ^= 1;
            }
        }
        i = end;
        if (!at) continue;
        Crossing out = *at;
        if (out.kind != CrossingKind::touch)
            out.kind = state ? CrossingKind::enter : CrossingKind::exit;
        if (!emit(out)) return;
    }
}

/// A nested tree to merge into another: a Csg child as it is, or a transformed one with its map
/// passed on to each leaf (a leaf index cannot reach through a Transformed).
const CsgTree* nested_tree(const Shape& child, std::shared_ptr<const CsgTree>& keep) {
    if (const auto* csg = std::get_if<Csg>(&child)) return csg->tree.get();
    const auto* placed = std::get_if<Transformed>(&child);
    const Csg* csg = placed ? std::get_if<Csg>(placed->shape.get()) : nullptr;
    if (!csg) return nullptr;
    auto moved = std::make_shared<CsgTree>(*csg->tree);
    Affine map = to_world(*placed);
    for (Shape& leaf : moved->leaves) leaf = transformed(leaf, map);
    keep = moved;
    return moved.get();
}

}  // namespace

Csg make_csg(CsgOp op, const std::vector<Shape>& children) {
    auto tree = std::make_shared<CsgTree>();
    tree->nodes.push_back(CsgNode{op, {}});
    std::vector<std::int32_t> refs;
    for (size_t k = 0; k < children.size(); ++k) {
        bool subtracted = op == CsgOp::subtract && k > 0;
        std::shared_ptr<const CsgTree> keep;
        const CsgTree* nested = nested_tree(children[k], keep);
        if (!nested) {
            refs.push_back(static_cast<std::int32_t>(tree->leaves.size()));
            tree->leaves.push_back(children[k]);
            tree->flipped.push_back(subtracted);
            continue;
        }
        // The nested tree's nodes and leaves move to the end of ours, its indices shifted.
        const CsgTree& sub = *nested;
        auto node_base = static_cast<std::int32_t>(tree->nodes.size());
        auto leaf_base = static_cast<std::int32_t>(tree->leaves.size());
        refs.push_back(-1 - node_base);
        for (CsgNode n : sub.nodes) {
            for (std::int32_t& c : n.children) c = c >= 0 ? c + leaf_base : c - node_base;
            tree->nodes.push_back(std::move(n));
        }
        for (size_t i = 0; i < sub.leaves.size(); ++i) {
            tree->leaves.push_back(sub.leaves[i]);
            tree->flipped.push_back(sub.flipped[i] != subtracted);
        }
    }
    tree->nodes[0].children = std::move(refs);
    tree->box = node_bounds(*tree, 0);
    return Csg{std::move(tree)};
}

std::optional<Hit> first_hit(const Csg& csg, const Ray& ray, Range range) {
    std::optional<Hit> hit;
    walk(*csg.tree, ray, [&](const Crossing& c) {
        if (c.t >= range.hi) return false;
        if (c.kind == CrossingKind::touch || !range.surrounds(c.t)) return true;
        hit = Hit{c.t, -1, c.part, c.element};
        return false;
    });
    return hit;
}

void crossings(const Csg& csg, const Ray& line, CrossingList& out) {
    walk(*csg.tree, line, [&](const Crossing& c) {
        out.push_back(c);
        return true;
    });
}

OnSurface surface_at(const Csg& csg, const Vec3& p, Part part, int leaf) {
    const CsgTree& tree = *csg.tree;
    if (leaf < 0 || static_cast<size_t>(leaf) >= tree.leaves.size()) {
        // No leaf given: the nearest surface, each leaf asked without a part.
        double best = kInfinity;
        for (size_t i = 0; i < tree.leaves.size(); ++i) {
            double d = glm::length(surface_at(tree.leaves[i], p, Part::surface, -1).point - p);
            if (d < best) best = d, leaf = static_cast<int>(i);
        }
        part = Part::surface;
    }
    OnSurface at = surface_at(tree.leaves[static_cast<size_t>(leaf)], p, part, -1);
    if (tree.flipped[static_cast<size_t>(leaf)]) at.normal = -at.normal;
    return at;
}

Bounds bounds(const Csg& csg) {
    return csg.tree->box;
}

const char* to_string(CsgOp op) {
    switch (op) {
        case CsgOp::unite: return "union";
        case CsgOp::intersect: return "intersection";
        case CsgOp::subtract: return "difference";
    }
    return "?";
}

}  // namespace strahl

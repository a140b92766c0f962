// Building the scene's BVH: the primitives' boxes (a long cylinder's pieces each with its own,
// intersect/pieces.h) into the tree of accel/bvh_tree.h, the shapes copied in leaf order.
#include "intersect/scene_bvh.h"

#include <algorithm>
#include <chrono>

#include "core/zeroed_pages.h"
#include "intersect/pieces.h"

namespace strahl {

namespace {

/// Marks the octs' children that are leaves of one sphere and copies the spheres beside them.
void fill_sphere_lanes(Bvh& bvh) {
    BigArray<OctSpheres> spheres(bvh.octs.size());
    bool any = false;
    for (size_t i = 0; i < bvh.octs.size(); ++i) {
        BvhOct& q = bvh.octs[i];
        OctSpheres& s = spheres[i];
        for (int c = 0; c < q.slots; ++c) {
            if (q.count[c] != 1) continue;
            const auto* sphere = std::get_if<Sphere>(&bvh.shapes[static_cast<size_t>(q.index[c])]);
            if (!sphere) continue;
            for (int a = 0; a < 3; ++a) s.center[a][c] = sphere->center[a];
            s.radius[c] = sphere->radius;
            q.sphere_lanes = static_cast<std::uint8_t>(q.sphere_lanes | 1u << c);
            any = true;
        }
    }
    if (any) bvh.oct_spheres = std::move(spheres);
}

}  // namespace

Bvh build_bvh(const Primitives& primitives, int threads, bool keep_nodes) {
    auto start = std::chrono::steady_clock::now();
    // Boxes are slots of the tree; a primitive in pieces has several, and then each box's
    // primitive and piece are noted (from the first primitive in pieces on).
    BigArray<Bounds> boxes;
    boxes.reserve(primitives.size());
    std::vector<std::int32_t> prim_of;
    std::vector<BvhPiece> piece_of;
    bool any_pieces = false;
    for (size_t i = 0; i < primitives.size(); ++i) {
        const Shape& shape = primitives[i].shape;
        if (!std::holds_alternative<Cylinder>(shape)) {
            boxes.push_back(bounds(shape));
            if (any_pieces) {
                prim_of.push_back(static_cast<std::int32_t>(i));
                piece_of.push_back({0, 1});
            }
            continue;
        }
        const std::vector<Bounds> pieces = piece_boxes(shape);
        if (pieces.size() > 1 && !any_pieces) {
            any_pieces = true;
            for (size_t k = 0; k < i; ++k) prim_of.push_back(static_cast<std::int32_t>(k));
            piece_of.assign(i, BvhPiece{0, 1});
        }
        for (size_t k = 0; k < pieces.size(); ++k) {
            boxes.push_back(pieces[k]);
            if (any_pieces) {
                prim_of.push_back(static_cast<std::int32_t>(i));
                piece_of.push_back(
                    {static_cast<std::uint8_t>(k), static_cast<std::uint8_t>(pieces.size())});
            }
        }
    }
    Bvh bvh;
    static_cast<BvhTree&>(bvh) =
        build_bvh(std::span<const Bounds>(boxes), kSceneTraversalCost, threads);
    boxes = {};
    if (any_pieces) {
        for (std::int32_t box : bvh.order) bvh.pieces.push_back(piece_of[static_cast<size_t>(box)]);
        for (std::int32_t& box : bvh.order) box = prim_of[static_cast<size_t>(box)];
        for (std::int32_t& box : bvh.unbounded) box = prim_of[static_cast<size_t>(box)];
    }
    collapse_to_octs(bvh);
    if (!keep_nodes) {
        bvh.nodes.resize(std::min<size_t>(bvh.nodes.size(), 1));
        bvh.nodes.shrink_to_fit();
    }
    bvh.shapes.reserve(bvh.order.size());
    for (std::int32_t i : bvh.order) bvh.shapes.push_back(primitives[static_cast<size_t>(i)].shape);
    fill_sphere_lanes(bvh);
    bvh.build_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // A mesh's own tree is built when the mesh is loaded; it is part of the build all the same.
    for (const Primitive& p : primitives)
        if (const auto* mesh = std::get_if<TriangleMesh>(&p.shape))
            bvh.build_seconds += mesh->geometry->bvh.build_seconds;
    return bvh;
}

}  // namespace strahl

// A primitive in pieces: a long, tilted cylinder goes into the scene's BVH as a few pieces along
// its axis, each with a box of its own, far tighter than the whole one's. A query meets a
// piece's primitive whole, so each piece would report the whole primitive's crossings; here
// the pieces are made (piece_boxes, for the build) and undone (in_piece and keep_own, for the
// queries that count crossings), so that every answer is the plain loop's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/bounds.h"
#include "core/ray.h"
#include "geometry/crossing.h"
#include "geometry/shape.h"
#include "intersect/scene_bvh.h"

namespace strahl {

/// The boxes the tree holds for a primitive: one, or a box for each piece (BvhPiece).
std::vector<Bounds> piece_boxes(const Shape& shape);

/// Whether the point at t along `ray` belongs to the piece of slot k: every point of the
/// primitive belongs to exactly one of its pieces (by its height along a cylinder's axis,
/// computed alike for every piece), and every point of a whole primitive to it.
bool in_piece(const Bvh& bvh, size_t k, const Ray& ray, double t);

/// Whether the crossing at t of the primitive from `slot` is that slot's to report. `slot` is
/// where in the BVH's order the primitive came from, -1 for one not from the tree (an
/// unbounded primitive, or no BVH), which owns all its crossings.
inline bool slot_owns(const Bvh* bvh, std::int32_t slot, const Ray& ray, double t) {
    return !bvh || slot < 0 || in_piece(*bvh, static_cast<size_t>(slot), ray, t);
}

/// Drops the crossings out[first..] that are not slot k's own (in_piece).
void drop_other_pieces(const Bvh& bvh, size_t k, const Ray& line, CrossingList& out, size_t first);

/// Drops the crossings from `first` on that the primitive from `slot` reported but another of
/// its pieces owns (slot_owns).
inline void keep_own(const Bvh* bvh, std::int32_t slot, const Ray& line, CrossingList& out,
                     size_t first) {
    if (!bvh || slot < 0 || bvh->pieces.empty() ||
        bvh->pieces[static_cast<size_t>(slot)].count == 1)
        return;
    drop_other_pieces(*bvh, static_cast<size_t>(slot), line, out, first);
}

}  // namespace strahl

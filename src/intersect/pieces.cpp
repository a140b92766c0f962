// Cutting a long cylinder into pieces for the scene's BVH, and keeping each crossing in one
// piece only.
#include "intersect/pieces.h"

#include <algorithm>
#include <cstddef>

namespace strahl {

namespace {

/// A finite cylinder goes into the tree in one piece per this many radii of its length (at
/// most kMaxPieces), if their boxes have less than kPieceAreaGain of the whole box's area: a
/// ray then tests the cylinder only where it passes near it, not anywhere in a box that a
/// tilted cylinder fills only along its diagonal. More pieces than a few add their boxes' tests
/// and gain little more area.
constexpr double kCylinderPieceLength = 6.0;
constexpr int kMaxPieces = 4;
constexpr double kPieceAreaGain = 0.75;
/// Neighbouring pieces' boxes overlap by this fraction of the cylinder's height.
constexpr double kPieceOverlapRel = 1e-6;

/// Where along a cylinder of height `height` piece k of n starts (k = n: where the last ends).
double piece_start(double height, int k, int n) {
    return height * k / n;
}

/// Into how many pieces a finite cylinder goes: one per six radii of length, at most four,
/// and only if the pieces' boxes have much less area than the whole box (a cylinder along a
/// world axis is tight already).
int cylinder_pieces(const Cylinder& c) {
    if (c.kind == CylinderKind::infinite) return 1;
    const int n =
        std::clamp(static_cast<int>(c.height / (kCylinderPieceLength * c.radius)), 1, kMaxPieces);
    if (n == 1) return 1;
    double whole = surface_area(bounds(c)), split = 0.0;
    for (int k = 0; k < n; ++k)
        split += surface_area(
            bounds_between(c, piece_start(c.height, k, n), piece_start(c.height, k + 1, n)));
    return split < kPieceAreaGain * whole ? n : 1;
}

}  // namespace

std::vector<Bounds> piece_boxes(const Shape& shape) {
    const auto* c = std::get_if<Cylinder>(&shape);
    const int n = c ? cylinder_pieces(*c) : 1;
    if (n == 1) return {bounds(shape)};
    // Neighbouring pieces overlap a little, so that rounding in where a piece ends can lose
    // no point of the surface.
    const double overlap = kPieceOverlapRel * c->height;
    std::vector<Bounds> boxes;
    for (int k = 0; k < n; ++k)
        boxes.push_back(
            bounds_between(*c, std::max(0.0, piece_start(c->height, k, n) - overlap),
                           std::min(c->height, piece_start(c->height, k + 1, n) + overlap)));
    return boxes;
}

bool in_piece(const Bvh& bvh, size_t k, const Ray& ray, double t) {
    if (bvh.pieces.empty() || bvh.pieces[k].count == 1) return true;
    const auto& c = std::get<Cylinder>(bvh.shapes[k]);
    const BvhPiece piece = bvh.pieces[k];
    const double h = glm::dot(ray.origin + t * ray.dir - c.base, c.axis);
    // The first and last pieces reach past the ends, so that every height has its piece.
    const int index = piece.index, count = piece.count;
    const double lo = index == 0 ? -kInfinity : piece_start(c.height, index, count);
    const double hi = index + 1 == count ? kInfinity : piece_start(c.height, index + 1, count);
    return lo <= h && h < hi;
}

void drop_other_pieces(const Bvh& bvh, size_t k, const Ray& line, CrossingList& out, size_t first) {
    out.erase(std::remove_if(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
                             [&](const Crossing& c) { return !in_piece(bvh, k, line, c.t); }),
              out.end());
}

}  // namespace strahl

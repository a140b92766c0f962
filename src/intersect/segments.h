// One line through the solids: its sorted crossings turned into the segments that lie inside
// (winding count or parity), and the coursework's categories of the pieces along it.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/crossing.h"

namespace strahl {

/// Which points count as inside. Winding: entries minus exits is positive, so overlapping
/// solids count once (their union). Parity: an odd number of boundaries has been crossed, so
/// an overlap counts as outside (the even-odd rule of 2D polygon filling).
enum class InsideRule { winding, parity };

/// A stretch of the line inside the solids, t_in < t_out.
struct Segment {
    double t_in = 0.0;
    double t_out = 0.0;
    int touches = 0;  ///< tangent touches strictly between t_in and t_out
};

/// The coursework's categories of the pieces of a ray, in the order they are reported.
enum class SegmentCategory {
    to_first_entry,       ///< the ray's origin to its first entry
    inside,               ///< entry to exit
    inside_with_touches,  ///< entry to exit, with a tangent touch between
    after_last_exit,      ///< the last exit to infinity
    touches_only,         ///< a ray that only grazes surfaces
    miss,                 ///< a ray that crosses nothing
};
inline constexpr int kSegmentCategories = 6;

/// "camera to first entry", "entry to exit", ...: the coursework's names.
const char* to_string(SegmentCategory c);

/// The coursework's categories, counted over rays: the piece from the ray's origin to the first
/// entry, each inside segment (plain, or with touches between its ends), the piece after the
/// last exit, and the rays that only touch or miss.
struct SegmentCounts {
    std::uint64_t to_first_entry = 0;
    std::uint64_t inside = 0;
    std::uint64_t inside_with_touches = 0;
    std::uint64_t after_last_exit = 0;
    std::uint64_t touches_only = 0;
    std::uint64_t miss = 0;

    SegmentCounts& operator+=(const SegmentCounts& o);
    std::uint64_t operator[](SegmentCategory c) const;
};

/// What one line did.
/// A stretch of the line with a non-zero winding number (entries minus exits so far).
struct WindingPiece {
    double t_in = 0.0;
    double t_out = 0.0;
    int winding = 0;
};

struct LineSegments {
    std::vector<Segment> inside;
    /// Winding rule only: the stretches with winding ≠ 0. Their winding-weighted length is
    /// what the divergence theorem measures for a mesh (an overlap counts twice); where it
    /// differs from the inside length, shells overlap or a surface is turned inside out.
    std::vector<WindingPiece> windings;
    /// Inside at the ray's origin (t = 0): the origin lies in a solid.
    bool origin_inside = false;
    /// The line is still inside at t = +inf: a surface that does not close (or an unbounded
    /// solid). Its last segment ends at +inf.
    bool open_end = false;
};

/// `sorted`: every crossing along the line, in increasing t (intersect/queries.h's
/// all_crossings). `surface_prim[i]` is true for primitives that are bare surfaces (triangles,
/// polygons): their crossings of one kind at one distance count once, since a line through an
/// edge shared by two triangles is reported by both. Touches never change the inside.
void inside_segments(const CrossingList& sorted, InsideRule rule,
                     const std::vector<bool>& surface_prim, LineSegments& out);

/// Adds this line's pieces to the category counts.
void count_categories(const CrossingList& sorted, const LineSegments& line, SegmentCounts& counts);

}  // namespace strahl

// What a piece of one explained ray is, in the coursework's lettered categories where the sheet
// has one and in plain words where it has none (a ray that starts inside, a surface that does
// not close). Letters a to f are also the volume report's six categories (intersect/segments.h),
// by the same names.
#pragma once

#include <string>

namespace strahl {

enum class PieceCategory {
    to_first_entry,       ///< a) the ray's start (the eye) to its first entry
    inside,               ///< b) entry to exit
    inside_with_touches,  ///< c) entry to exit, with a tangent touch between
    after_last_exit,      ///< d) the last exit to infinity
    touches_only,         ///< e) a ray that only grazes surfaces, never crossing one
    miss,                 ///< f) a ray that meets nothing
    between,              ///< g) outside, from an exit to the next entry
    /// The ray starts inside a solid: from its start to the first exit (no letter).
    inside_from_start,
    /// Inside and never leaving: an unbounded solid, or a surface that does not close and
    /// was crossed against its normal (no letter).
    inside_to_infinity,
    /// Crosses surfaces (not touches) and is never inside: a surface that does not close,
    /// crossed along its normal, or crossings that cancel out (no letter).
    surfaces_only,
};

/// The sheet's letter of a touch point itself (h): a point, not a piece.
inline constexpr char kTouchLetter = 'h';

/// "entry to exit", ...: the volume report's names where the meaning is the same.
const char* to_string(PieceCategory c);
/// 'a' to 'g', or 0 for the categories the sheet has no letter for.
char sheet_letter(PieceCategory c);
/// The pieces that lie inside the solids (b, c, and the two without a letter that are inside).
bool is_inside(PieceCategory c);
/// "b) entry to exit", or the plain name where there is no letter.
std::string labelled(PieceCategory c);

}  // namespace strahl

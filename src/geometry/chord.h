// The interval a line spends inside a convex solid, with the part of the surface at each end:
// capped cylinders and cones compute one and answer both queries from it.
#pragma once

#include <optional>

#include "core/range.h"
#include "geometry/crossing.h"

namespace strahl {

struct Chord {
    double t_in = -kInfinity;
    double t_out = kInfinity;
    Part part_in = Part::surface;
    Part part_out = Part::surface;
    bool touch = false;  ///< too short to be anything but a tangent (see kTouchRel)
};

/// The nearer end of the chord strictly inside `range`; a touch is no hit.
inline std::optional<Hit> chord_hit(const Chord& c, Range range) {
    if (c.touch) return std::nullopt;
    if (range.surrounds(c.t_in)) return Hit{c.t_in, -1, c.part_in};
    if (range.surrounds(c.t_out)) return Hit{c.t_out, -1, c.part_out};
    return std::nullopt;
}

/// The chord as an entry and an exit, or a touch at its middle.
inline void append_chord(const Chord& c, CrossingList& out) {
    if (c.touch) {
        out.push_back({0.5 * (c.t_in + c.t_out), CrossingKind::touch, c.part_in});
        return;
    }
    out.push_back({c.t_in, CrossingKind::enter, c.part_in});
    out.push_back({c.t_out, CrossingKind::exit, c.part_out});
}

}  // namespace strahl

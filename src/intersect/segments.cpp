// Crossings to inside segments, and the segment categories.
#include "intersect/segments.h"

#include <cmath>

#include "core/numeric.h"

namespace strahl {

SegmentCounts& SegmentCounts::operator+=(const SegmentCounts& o) {
    to_first_entry += o.to_first_entry;
    inside += o.inside;
    inside_with_touches += o.inside_with_touches;
    after_last_exit += o.after_last_exit;
    touches_only += o.touches_only;
    miss += o.miss;
    return *this;
}

const char* to_string(SegmentCategory c) {
    switch (c) {
        case SegmentCategory::to_first_entry: return "camera to first entry";
        case SegmentCategory::inside: return "entry to exit";
        case SegmentCategory::inside_with_touches: return "entry to exit with touches between";
        case SegmentCategory::after_last_exit: return "last exit to infinity";
        case SegmentCategory::touches_only: return "touches only";
        case SegmentCategory::miss: return "miss";
    }
    return "?";
}

std::uint64_t SegmentCounts::operator[](SegmentCategory c) const {
    switch (c) {
        case SegmentCategory::to_first_entry: return to_first_entry;
        case SegmentCategory::inside: return inside;
        case SegmentCategory::inside_with_touches: return inside_with_touches;
        case SegmentCategory::after_last_exit: return after_last_exit;
        case SegmentCategory::touches_only: return touches_only;
        case SegmentCategory::miss: return miss;
    }
    return 0;
}

void inside_segments(const CrossingList& sorted, InsideRule rule,
                     const std::vector<bool>& surface_prim, LineSegments& out) {
    out.inside.clear();
    out.windings.clear();
    out.origin_inside = false;
    out.open_end = false;
    int winding = 0;
    bool origin_checked = false;
    const Crossing* last_surface = nullptr;
    auto is_inside = [&](int w) { return rule == InsideRule::winding ? w > 0 : (w & 1) != 0; };

    for (const Crossing& c : sorted) {
        if (!origin_checked && c.t >= 0.0) {
            out.origin_inside = is_inside(winding);
            origin_checked = true;
        }
        if (c.kind == CrossingKind::touch) {
            if (!out.inside.empty() && is_inside(winding)) ++out.inside.back().touches;
            continue;
        }
        bool surface = c.prim >= 0 && static_cast<size_t>(c.prim) < surface_prim.size() &&
                       surface_prim[static_cast<size_t>(c.prim)];
        if (surface) {
            // The same boundary reported twice: by both triangles at a shared edge or vertex.
            if (last_surface && last_surface->kind == c.kind &&
                std::abs(c.t - last_surface->t) <= kSameCrossingRel * (1.0 + std::abs(c.t)))
                continue;
            last_surface = &c;
        }
        bool was_inside = is_inside(winding);
        if (rule == InsideRule::parity) {
            winding ^= 1;
        } else {
            if (!out.windings.empty() && out.windings.back().t_out == kInfinity)
                out.windings.back().t_out = c.t;
            winding += c.kind == CrossingKind::enter ? 1 : -1;
            if (winding != 0) out.windings.push_back({c.t, kInfinity, winding});
        }
        bool now_inside = is_inside(winding);
        if (!was_inside && now_inside) {
            out.inside.push_back({c.t, kInfinity, 0});
        } else if (was_inside && !now_inside) {
            out.inside.back().t_out = c.t;
            // A zero-length piece (a line through an edge of two solids that meet there) is
            // no segment.
            if (!(out.inside.back().t_out > out.inside.back().t_in)) out.inside.pop_back();
        }
    }
    if (!origin_checked) out.origin_inside = is_inside(winding);
    out.open_end = is_inside(winding);
}

void count_categories(const CrossingList& sorted, const LineSegments& line, SegmentCounts& counts) {
    if (sorted.empty()) {
        ++counts.miss;
        return;
    }
    if (line.inside.empty()) {
        ++counts.touches_only;
        return;
    }
    ++counts.to_first_entry;
    for (const Segment& s : line.inside) {
        if (s.touches > 0)
            ++counts.inside_with_touches;
        else
            ++counts.inside;
    }
    if (!line.open_end) ++counts.after_last_exit;
}

}  // namespace strahl

// Ray–box intersection by slabs: the line's interval between each pair of parallel faces,
// intersected over the three axes.
#include "geometry/box.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/numeric.h"
#include "geometry/chord.h"

namespace strahl {

namespace {

/// The chord through the box; false if the line misses it. A line through an edge or a corner
/// leaves a chord of (almost) no length, which is a touch.
bool box_chord(const Box& b, const Ray& ray, Chord& out) {
    const double len = glm::length(ray.dir);
    if (!(len > 0.0)) return false;
    Chord c;
    for (int axis = 0; axis < 3; ++axis) {
        double o = ray.origin[axis], d = ray.dir[axis];
        if (std::abs(d) <= kParallelRel * len) {
            // Along the faces of this axis: between them for ever or never.
            if (o < b.lo[axis] || o > b.hi[axis]) return false;
            continue;
        }
        double t_lo = (b.lo[axis] - o) / d, t_hi = (b.hi[axis] - o) / d;
        Part p_lo = box_face(axis, false), p_hi = box_face(axis, true);
        if (t_lo > t_hi) {
            std::swap(t_lo, t_hi);
            std::swap(p_lo, p_hi);
        }
        if (t_lo > c.t_in) c.t_in = t_lo, c.part_in = p_lo;
        if (t_hi < c.t_out) c.t_out = t_hi, c.part_out = p_hi;
    }
    if (c.t_in > c.t_out) return false;
    // The smallest side is the size: a thin slab seen face on must still be a chord.
    Vec3 e = b.hi - b.lo;
    c.touch = (c.t_out - c.t_in) * len <= kTouchRel * std::min({e.x, e.y, e.z});
    out = c;
    return true;
}

}  // namespace

Part box_face(int axis, bool high) {
    return static_cast<Part>(static_cast<int>(Part::face_x_lo) + 2 * axis + (high ? 1 : 0));
}

std::optional<Hit> first_hit(const Box& b, const Ray& ray, Range range) {
    Chord chord;
    if (!box_chord(b, ray, chord)) return std::nullopt;
    return chord_hit(chord, range);
}

void crossings(const Box& b, const Ray& line, CrossingList& out) {
    Chord chord;
    if (box_chord(b, line, chord)) append_chord(chord, out);
}

OnSurface surface_at(const Box& b, const Vec3& p, Part part) {
    OnSurface at;
    int axis = 0;
    bool high = false;
    int face = static_cast<int>(part) - static_cast<int>(Part::face_x_lo);
    if (face >= 0 && face < 6) {
        axis = face / 2;
        high = face % 2 == 1;
    } else {
        // No face given: the one nearest to p.
        double best = kInfinity;
        for (int k = 0; k < 3; ++k) {
            for (bool h : {false, true}) {
                double dist = std::abs(p[k] - (h ? b.hi[k] : b.lo[k]));
                if (dist < best) best = dist, axis = k, high = h;
            }
        }
    }
    at.point = glm::clamp(p, b.lo, b.hi);
    at.point[axis] = high ? b.hi[axis] : b.lo[axis];
    at.normal = Vec3{0.0};
    at.normal[axis] = high ? 1.0 : -1.0;
    return at;
}

Bounds bounds(const Box& b) {
    return {b.lo, b.hi};
}

}  // namespace strahl

// The interval of ray parameters a query may accept (RTIOW's `interval`).
#pragma once

#include "core/math.h"

namespace strahl {

struct Range {
    double lo = -kInfinity;
    double hi = kInfinity;

    /// Open interval test: a hit exactly at `lo` is not accepted, so a ray starting on a
    /// surface never reports that surface at t = 0.
    bool surrounds(double t) const { return lo < t && t < hi; }
    bool contains(double t) const { return lo <= t && t <= hi; }
    bool empty() const { return !(lo < hi); }

    static constexpr Range universe() { return {-kInfinity, kInfinity}; }
    static constexpr Range forward() { return {0.0, kInfinity}; }
};

}  // namespace strahl

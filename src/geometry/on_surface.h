// A point moved exactly onto a shape's surface and the outward unit normal there: what
// surface_at answers for a hit or a crossing, once, for the winner.
#pragma once

#include "core/math.h"

namespace strahl {

struct OnSurface {
    Vec3 point{0.0};
    Vec3 normal{0.0};
};

}  // namespace strahl

// A ray: origin plus t times direction. The direction need not be unit length, so t is
// measured in units of the given direction (the coursework's P1 + t (P2 - P1)).
#pragma once

#include "core/math.h"

namespace strahl {

struct Ray {
    Vec3 origin{0.0};
    Vec3 dir{0.0, 0.0, 1.0};

    Vec3 at(double t) const { return origin + t * dir; }
};

}  // namespace strahl

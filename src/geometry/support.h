// How far a shape reaches along a direction: its support function h(n) = max over its points of
// x·n. A convex region of half-spaces n·x <= d holds the shape exactly when h(n) <= d for each,
// so this is how volume mode tells whether a view holds a solid.
#pragma once

#include "core/math.h"
#include "geometry/shape_fwd.h"

namespace strahl {

struct Support {
    double reach = 0.0;  ///< max x·n over the shape's points (+inf for an unbounded shape)
    /// The shape reaches `reach` (a point of it lies there). Otherwise `reach` only bounds it
    /// from above (an intersection or difference: the bound of a part).
    bool exact = true;
};

/// The support of the shape along the unit direction n.
Support support(const Shape& shape, const Vec3& n);

}  // namespace strahl

// Closed-form volumes of the primitives that have one, to set beside the ray-cast estimate.
#pragma once

#include <optional>

#include "geometry/shape.h"

namespace strahl {

/// The exact volume of a solid primitive (a transformed one: the primitive's times |det| of the
/// map); none for surfaces, unbounded solids, CSG and shapes without a closed form.
std::optional<double> exact_volume(const Shape& shape);

/// Its centroid, where the volume has one.
std::optional<Vec3> exact_centroid(const Shape& shape);

}  // namespace strahl

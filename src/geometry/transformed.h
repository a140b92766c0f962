// Transformed: a shape placed by an affine map (moved, turned, scaled, sheared or mirrored).
// Rays go into the shape's own space unnormalised, o' = to_local(o) and d' = L·d, so t means the
// same in both spaces and the shape answers both queries unchanged; normals come back by the
// inverse transpose.
#pragma once

#include <memory>
#include <optional>

#include "core/affine.h"
#include "core/bounds.h"
#include "core/range.h"
#include "core/ray.h"
#include "geometry/crossing.h"
#include "geometry/on_surface.h"
#include "geometry/shape_fwd.h"

namespace strahl {

/// The shape's own tolerances (kTouchRel of its size, the parallel tests) act in its own
/// space. Under a strongly non-uniform scale a touch is therefore short relative to the local
/// size, which may be long or short in world units depending on the direction.
struct Transformed {
    /// World to the shape's space: every ray's way in. The way out, to_world(), is needed only
    /// for the winning hit; storing just this map keeps Transformed no bigger than a cone, so
    /// the Shape variant (which the BVH keeps in an array) does not grow.
    Affine to_local;
    /// A plain primitive or a whole Csg (one map per ray for all its leaves); never another
    /// Transformed: chains compose into one map.
    std::shared_ptr<const Shape> shape;
};

/// The shape moved by `to_world` (which must be invertible): a primitive or a Csg is wrapped,
/// and a Transformed composes the map with its own.
Shape transformed(const Shape& shape, const Affine& to_world);

/// The map from the shape's space to the world.
Affine to_world(const Transformed& t);

std::optional<Hit> first_hit(const Transformed& t, const Ray& ray, Range range);
void crossings(const Transformed& t, const Ray& line, CrossingList& out);
/// The shape's surface point mapped to the world, and its normal by the inverse transpose,
/// renormalised (outward under any invertible map, mirrors included). `leaf` is passed on to a
/// Csg inside.
OnSurface surface_at(const Transformed& t, const Vec3& p, Part part, int leaf);
/// The world box around the shape's box's eight corners; unbounded stays unbounded.
Bounds bounds(const Transformed& t);

}  // namespace strahl

// Reading shape blocks: the primitives, the CSG blocks that combine them, and the transform
// steps any shape block may carry. The builder adds the material and the label.
#pragma once

#include <optional>

#include "core/affine.h"
#include "geometry/shape.h"
#include "scene/block_reader.h"

namespace strahl {

/// The shape `r`'s block describes (a primitive or a CSG block, r.block().name tells which),
/// moved by its transform steps. Leaves `material` for the caller, and r.finish(). Throws
/// InputError at the first problem, in the block or in the shapes inside it.
Shape read_shape(BlockReader& r);

/// The block's transform steps (translate, rotate, scale) in the order written, composed into
/// one map; nothing if there are none.
std::optional<Affine> read_transform(BlockReader& r);

}  // namespace strahl

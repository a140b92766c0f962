// PLY, Greg Turk's polygon file format: a text header that lists elements and their typed
// properties, then the data in ASCII or binary of either byte order.
#pragma once

#include <string>
#include <string_view>

#include "mesh/mesh.h"

namespace strahl {

/// Reads the 'vertex' element's x y z (and nx ny nz when all three are there) and the 'face'
/// element's vertex_indices (or vertex_index) list; polygons become fans. Other elements and
/// properties are read past. Any scalar type may hold the numbers; the index list must have
/// integer count and item types.
Mesh read_ply(std::string_view bytes, const std::string& name);

}  // namespace strahl

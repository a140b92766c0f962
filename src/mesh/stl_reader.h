// STL in both encodings. Binary: an 80-byte header, a little-endian triangle count and 50 bytes
// per triangle. ASCII: "solid name", then "facet normal ... outer loop, three vertex lines,
// endloop endfacet" per triangle, then "endsolid name".
#pragma once

#include <string>
#include <string_view>

#include "mesh/mesh.h"

namespace strahl {

/// Reads either encoding. STL shares no vertices: every triangle brings its own three
/// positions (weld_vertices joins them), and facet normals are ignored (exporters get them
/// wrong too often; the winding says where outside is).
Mesh read_stl(std::string_view bytes, const std::string& name);

/// Whether `bytes` are binary STL: exactly 84 + 50·n bytes for the count n at byte 80. The
/// size decides, not the first word: many binary files begin with "solid" too.
bool is_binary_stl(std::string_view bytes);

}  // namespace strahl

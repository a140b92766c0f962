// Wavefront OBJ, through tinyobjloader after a check of strahl's own that gives every problem
// a line and a column (tinyobjloader reads bad numbers as 0 and drops bad faces with a warning).
#pragma once

#include <string>
#include <string_view>

#include "mesh/mesh.h"

namespace strahl {

/// Reads the 'v' positions (as tinyobjloader parses them: within an ulp or two of the
/// decimal value) and the 'f' faces (fans); lines, points, groups and materials are ignored.
/// Vertex normals are kept only when every face corner names one and each position always
/// comes with the same one.
Mesh read_obj(std::string_view bytes, const std::string& name);

}  // namespace strahl

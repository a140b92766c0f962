// Reading a triangle mesh from a file of any supported format (.obj .stl .ply .off), with
// every problem reported as an InputError at the offending token or byte.
#pragma once

#include <string>
#include <string_view>

#include "mesh/mesh.h"

namespace strahl {

/// Reads the mesh at `path`, choosing the reader by the extension (in any case). Throws
/// InputError for a missing, unreadable, empty or malformed file: text formats give
/// file:line:col of the offending token, binary formats the file and "byte N: ..." in the
/// message. Counts are checked against the file's size and limits::kMaxMeshTriangles before
/// anything is allocated.
Mesh read_mesh(const std::string& path);

/// The same for a file's bytes held in memory; `name`'s extension chooses the reader and
/// `name` is the file in diagnostics.
Mesh read_mesh_from_bytes(std::string_view bytes, const std::string& name);

}  // namespace strahl

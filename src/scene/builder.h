// The builder: syntax tree in, plain Scene out. It applies the schemas, defaults and ranges of
// docs/scene-format.md, resolves material names and follows includes. It reads no files itself:
// included files and meshes come through callbacks (scene/load.h passes the readers), so tests
// can build scenes without touching the disk.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "scene/syntax.h"

namespace strahl {

/// Reads, lexes and parses the file at `path` (already resolved against the including file's
/// directory). Throws InputError positioned at `include_loc` if the file cannot be read.
using IncludeReader =
    std::function<syntax::File(const std::string& path, const SourceLoc& include_loc)>;

/// Reads the mesh file at `path` (already resolved against the scene file's directory). Throws
/// InputError positioned at `file_loc`, the file name in the scene, if it cannot be opened.
using MeshReader = std::function<Mesh(const std::string& path, const SourceLoc& file_loc)>;

/// Builds the Scene described by `root`. Throws InputError at the first problem. Warnings
/// ("file:line:col: warning: ...") are appended to *warnings when it is not null. Meshes'
/// trees are built on `threads` workers (0: all cores).
Scene build_scene(const syntax::File& root, const IncludeReader& read_include,
                  const MeshReader& read_mesh_file, std::vector<std::string>* warnings = nullptr,
                  int threads = 1);

}  // namespace strahl

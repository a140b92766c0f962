// The builder: syntax tree in, plain Scene out. It applies the schemas, defaults and ranges of
// docs/scene-format.md, resolves material names and follows includes. It reads no files itself:
// included files come through a callback, so tests can build scenes without touching the disk.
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

/// Builds the Scene described by `root`. Throws InputError at the first problem. Warnings
/// ("file:line:col: warning: ...") are appended to *warnings when it is not null.
Scene build_scene(const syntax::File& root, const IncludeReader& read_include,
                  std::vector<std::string>* warnings = nullptr);

}  // namespace strahl

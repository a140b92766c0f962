// Loading a scene: the one entry point the rest of strahl uses. It picks the reader by file
// extension and runs lexer, parser and builder; callers get a finished, checked Scene.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scene/scene.h"

namespace strahl {

/// Reads a scene file, choosing the reader by extension: ".scene" (strahl's format) or ".nff"
/// (Eric Haines' Neutral File Format); any other extension is an InputError naming these. Throws
/// InputError (bad input: syntax, values, missing/unreadable file — the message for a missing file
/// is "cannot open scene file 'X': No such file or directory" with loc.file = the path and no
/// line). Warnings (e.g. a material never used) are appended to *warnings as full
/// "file:line:col: warning: ..." strings if warnings != nullptr. A scene without a camera is an
/// error unless `camera_required` is false (volume mode fits its own view). Meshes' trees are
/// built on `threads` workers (0: all cores), the same for any number.
Scene load_scene(const std::string& path, std::vector<std::string>* warnings = nullptr,
                 bool camera_required = true, int threads = 1);

/// The same for text in memory; `name` is the file name used in diagnostics and for resolving
/// includes relative to it. A name without an extension is read as a .scene file.
Scene load_scene_from_string(std::string_view text, const std::string& name,
                             std::vector<std::string>* warnings = nullptr,
                             bool camera_required = true);

}  // namespace strahl

// Reader for NFF, the Neutral File Format of Eric Haines' Standard Procedural Databases (SPD),
// rendered the way SPD's testing rules intend (docs/nff.md).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scene/scene.h"

namespace strahl {

/// Builds a Scene from NFF text. `name` is the file name used in diagnostics. Throws InputError
/// at the first problem, positioned file:line:col. Degenerate polygons (zero area, as some SPD
/// teapot patches are) are skipped with one summary warning appended to *warnings. A file
/// without a viewpoint `v` is an error unless `camera_required` is false (volume mode fits its
/// own view); then the scene has no camera (has_camera false).
Scene read_nff(std::string_view text, const std::string& name,
               std::vector<std::string>* warnings = nullptr, bool camera_required = true);

}  // namespace strahl

// The preview's current view as a camera statement of the scene format (docs/scene-format.md),
// ready to paste into the scene file in place of its camera.
#pragma once

#include <string>

#include "scene/scene.h"

namespace strahl {

/// `perspective { eye X Y Z  look_at X Y Z  up X Y Z  fov F }`, or the orthographic statement
/// with `width W`, numbers to six significant digits.
std::string camera_statement(const Camera& camera);

}  // namespace strahl

// The preview's mouse controls as changes of the scene's Camera: orbit around look_at, pan
// across the view, zoom towards look_at. The camera's up vector never changes, so the view
// pasted back into the scene (camera_statement.h) keeps the scene's idea of "up".
#pragma once

#include "scene/scene.h"

namespace strahl {

/// Turns the eye around look_at: `dx` across (about the up vector) and `dy` over the top,
/// both in window heights; a drag over the whole window height is half a turn. The eye stops
/// short of the up axis, where the view direction would become parallel to up.
void orbit(Camera& camera, double dx, double dy);

/// Moves eye and look_at together so the scene follows the cursor at look_at's distance: `dx`,
/// `dy` in window heights (y down); `aspect` is the image's width over its height.
void pan(Camera& camera, double dx, double dy, double aspect);

/// Wheel steps: positive moves the eye closer to look_at (perspective) or narrows the view
/// (orthographic), by the same factor per step.
void zoom(Camera& camera, double steps);

}  // namespace strahl

// Orbit, pan and zoom by rotating and scaling the eye's offset from look_at.
#include "preview/camera_controls.h"

#include <algorithm>
#include <cmath>

#include "scene/camera_rig.h"

namespace strahl {

namespace {

/// How close (radians) the view may come to the up axis: the builder rejects a camera whose
/// view is parallel to up, and near it a small drag would spin the picture.
constexpr double kMinPolarAngle = 0.01;
/// Each wheel step scales the distance (or orthographic width) by this.
constexpr double kZoomPerStep = 0.85;
/// Zoom limits, in scene units, well inside the scene format's coordinate range.
constexpr double kMinDistance = 1e-6;
constexpr double kMaxDistance = 1e9;

/// `v` turned by `angle` radians about the unit `axis` (Rodrigues' formula).
Vec3 rotate(const Vec3& v, const Vec3& axis, double angle) {
    double c = std::cos(angle), s = std::sin(angle);
    return v * c + glm::cross(axis, v) * s + axis * glm::dot(axis, v) * (1.0 - c);
}

}  // namespace

void orbit(Camera& camera, double dx, double dy) {
    Vec3 up = normalized(camera.up);
    Vec3 offset = camera.eye - camera.look_at;
    // Dragging right carries the scene right, so the eye goes left: against the camera's right
    // (forward × up, which is up × offset).
    offset = rotate(offset, up, -kPi * dx);
    // Dragging down tips the scene towards the viewer: the eye rises towards the up axis.
    double polar = std::acos(std::clamp(glm::dot(glm::normalize(offset), up), -1.0, 1.0));
    double target = std::clamp(polar - kPi * dy, kMinPolarAngle, kPi - kMinPolarAngle);
    Vec3 axis = glm::cross(offset, up);
    if (glm::length(axis) > 0.0) offset = rotate(offset, glm::normalize(axis), polar - target);
    camera.eye = camera.look_at + offset;
}

void pan(Camera& camera, double dx, double dy, double aspect) {
    CameraRig rig = make_camera_rig(camera, 1, 1);
    double distance = glm::length(camera.look_at - camera.eye);
    // The height of the view at look_at's distance: one window height of drag moves this far.
    double view_height = camera.projection == Projection::perspective
                             ? 2.0 * distance * std::tan(0.5 * radians(camera.fov))
                             : camera.view_width / aspect;
    Vec3 shift = (-dx * rig.right + dy * rig.up) * view_height;
    camera.eye += shift;
    camera.look_at += shift;
}

void zoom(Camera& camera, double steps) {
    double factor = std::pow(kZoomPerStep, steps);
    if (camera.projection == Projection::orthographic) {
        camera.view_width = std::clamp(camera.view_width * factor, kMinDistance, kMaxDistance);
        return;
    }
    Vec3 offset = camera.eye - camera.look_at;
    double distance = glm::length(offset);
    double target = std::clamp(distance * factor, kMinDistance, kMaxDistance);
    camera.eye = camera.look_at + offset * (target / distance);
}

}  // namespace strahl

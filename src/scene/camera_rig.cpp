// Building the camera frame and generating primary rays.
#include "scene/camera_rig.h"

#include <cmath>

namespace strahl {

CameraRig make_camera_rig(const Camera& camera, int width, int height) {
    CameraRig rig;
    rig.projection = camera.projection;
    rig.eye = camera.eye;
    rig.width = width;
    rig.height = height;
    // The scene builder judged up and the view direction as directions, whatever their length:
    // so are they taken here.
    rig.forward = normalized(camera.look_at - camera.eye);
    rig.right = normalized(glm::cross(rig.forward, normalized(camera.up)));
    rig.up = glm::cross(rig.right, rig.forward);
    double aspect = static_cast<double>(width) / static_cast<double>(height);
    if (camera.projection == Projection::perspective) {
        rig.half_height = std::tan(0.5 * radians(camera.fov));
        rig.half_width = rig.half_height * aspect;
    } else {
        rig.half_width = 0.5 * camera.view_width;
        rig.half_height = rig.half_width / aspect;
    }
    return rig;
}

Ray camera_ray(const CameraRig& rig, double px, double py) {
    // Screen coordinates in [-1, 1], y up.
    double sx = 2.0 * px / rig.width - 1.0;
    double sy = 1.0 - 2.0 * py / rig.height;
    Vec3 across = rig.right * (sx * rig.half_width) + rig.up * (sy * rig.half_height);
    if (rig.projection == Projection::perspective)
        return Ray{rig.eye, glm::normalize(rig.forward + across)};
    return Ray{rig.eye + across, rig.forward};
}

}  // namespace strahl

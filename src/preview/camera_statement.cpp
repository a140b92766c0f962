// Writing a camera statement.
#include "preview/camera_statement.h"

#include <fmt/core.h>

namespace strahl {

namespace {

/// Six significant digits are far finer than a mouse moves; "-0" would only puzzle a reader.
std::string number(double v) {
    return fmt::format("{:.6g}", v == 0.0 ? 0.0 : v);
}

std::string triple(const Vec3& v) {
    return number(v.x) + " " + number(v.y) + " " + number(v.z);
}

}  // namespace

std::string camera_statement(const Camera& camera) {
    bool perspective = camera.projection == Projection::perspective;
    return fmt::format("{} {{ eye {}  look_at {}  up {}  {} {} }}",
                       perspective ? "perspective" : "orthographic", triple(camera.eye),
                       triple(camera.look_at), triple(camera.up), perspective ? "fov" : "width",
                       number(perspective ? camera.fov : camera.view_width));
}

}  // namespace strahl

// Camera rays: the frame built from eye, look_at and up, the perspective field of view and
// aspect, and the parallel rays of the orthographic projection.
#include <catch2/catch.hpp>
#include <cmath>

#include "scene/camera_rig.h"

using namespace strahl;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double kExact = 1e-12;  // answers that are exact up to a few roundings

double distance(const Vec3& a, const Vec3& b) {
    return glm::length(a - b);
}

double angle_between(const Vec3& a, const Vec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

Camera perspective(double fov) {
    Camera cam;
    cam.projection = Projection::perspective;
    cam.eye = Vec3{1.0, 2.0, 3.0};
    cam.look_at = Vec3{4.0, 6.0, 3.0};  // forward = (3, 4, 0)/5
    cam.up = Vec3{0.0, 0.0, 1.0};
    cam.fov = fov;
    return cam;
}

}  // namespace

TEST_CASE("camera: the ray through the image centre is the view direction", "[camera]") {
    // An odd size, so the centre of the middle pixel is the centre of the image.
    CameraRig rig = make_camera_rig(perspective(50.0), 101, 51);
    Ray ray = camera_ray(rig, 50.5, 25.5);
    CHECK(ray.origin == Vec3{1.0, 2.0, 3.0});
    CHECK_THAT(distance(ray.dir, Vec3{0.6, 0.8, 0.0}), WithinAbs(0.0, kExact));
    CHECK_THAT(distance(rig.forward, Vec3{0.6, 0.8, 0.0}), WithinAbs(0.0, kExact));
}

TEST_CASE("camera: the field of view is vertical, the aspect widens it", "[camera]") {
    const double fov = 60.0;
    const int w = 200, h = 100;  // aspect 2
    CameraRig rig = make_camera_rig(perspective(fov), w, h);
    const double half = radians(fov / 2.0);

    SECTION("top and bottom edge centres are half the fov above and below") {
        Ray top = camera_ray(rig, w / 2.0, 0.0);
        Ray bottom = camera_ray(rig, w / 2.0, h);
        CHECK_THAT(angle_between(top.dir, rig.forward), WithinAbs(half, kExact));
        CHECK_THAT(angle_between(bottom.dir, rig.forward), WithinAbs(half, kExact));
        CHECK_THAT(angle_between(top.dir, bottom.dir), WithinAbs(radians(fov), kExact));
        CHECK(glm::dot(top.dir, rig.up) > 0.0);  // row 0 is the top of the image
    }
    SECTION("left and right edge centres span tan(fov/2) * aspect either side") {
        const double half_h = std::atan(std::tan(half) * 2.0);
        Ray left = camera_ray(rig, 0.0, h / 2.0);
        Ray right = camera_ray(rig, w, h / 2.0);
        CHECK_THAT(angle_between(left.dir, rig.forward), WithinAbs(half_h, kExact));
        CHECK_THAT(angle_between(right.dir, rig.forward), WithinAbs(half_h, kExact));
        CHECK(glm::dot(right.dir, rig.right) > 0.0);  // column w is the right of the image
    }
    SECTION("a corner ray has both slopes at once") {
        Ray corner = camera_ray(rig, 0.0, 0.0);  // top left
        double f = glm::dot(corner.dir, rig.forward);
        CHECK_THAT(glm::dot(corner.dir, rig.up) / f, WithinAbs(std::tan(half), kExact));
        CHECK_THAT(glm::dot(corner.dir, rig.right) / f, WithinAbs(-2.0 * std::tan(half), kExact));
    }
    SECTION("directions are unit length") {
        for (double px : {0.0, 13.5, 100.0, 200.0})
            for (double py : {0.0, 77.25, 100.0})
                CHECK_THAT(glm::length(camera_ray(rig, px, py).dir), WithinAbs(1.0, kExact));
    }
}

TEST_CASE("camera: right = forward x up, as camera.h documents", "[camera]") {
    // Looking down +z with +y up, the image's right is -x (as camera.h documents).
    Camera cam;
    cam.eye = Vec3{0.0, 0.0, -5.0};
    cam.look_at = Vec3{0.0};
    cam.up = Vec3{0.0, 1.0, 0.0};
    CameraRig rig = make_camera_rig(cam, 64, 48);
    CHECK(rig.forward == Vec3{0.0, 0.0, 1.0});
    CHECK(rig.right == Vec3{-1.0, 0.0, 0.0});
    CHECK(rig.up == Vec3{0.0, 1.0, 0.0});
    CHECK(rig.right == glm::cross(rig.forward, rig.up));

    // A point on the -x side of the scene appears in the right half of the image.
    Ray right_half = camera_ray(rig, 48.0, 24.0);
    CHECK(right_half.dir.x < 0.0);
    Ray upper_half = camera_ray(rig, 32.0, 12.0);
    CHECK(upper_half.dir.y > 0.0);
}

TEST_CASE("camera: up need not be unit or orthogonal to the view", "[camera]") {
    SECTION("a tilted, long up still gives +y up") {
        Camera cam;
        cam.eye = Vec3{0.0, 0.0, -5.0};
        cam.look_at = Vec3{0.0};
        cam.up = Vec3{0.0, 3.0, 1.0};
        CameraRig rig = make_camera_rig(cam, 64, 48);
        CHECK_THAT(distance(rig.up, Vec3{0.0, 1.0, 0.0}), WithinAbs(0.0, kExact));
        CHECK_THAT(distance(rig.right, Vec3{-1.0, 0.0, 0.0}), WithinAbs(0.0, kExact));
    }
    SECTION("a general camera gets an orthonormal frame with up towards camera.up") {
        Camera cam;
        cam.eye = Vec3{2.0, -1.0, 4.0};
        cam.look_at = Vec3{0.0, 1.0, 0.0};
        cam.up = Vec3{0.3, 5.0, -0.2};
        CameraRig rig = make_camera_rig(cam, 64, 48);
        CHECK_THAT(glm::length(rig.forward), WithinAbs(1.0, kExact));
        CHECK_THAT(glm::length(rig.right), WithinAbs(1.0, kExact));
        CHECK_THAT(glm::length(rig.up), WithinAbs(1.0, kExact));
        CHECK_THAT(glm::dot(rig.forward, rig.right), WithinAbs(0.0, kExact));
        CHECK_THAT(glm::dot(rig.forward, rig.up), WithinAbs(0.0, kExact));
        CHECK_THAT(glm::dot(rig.right, rig.up), WithinAbs(0.0, kExact));
        // rig.up is camera.up with its component along the view removed, then normalised.
        Vec3 expected_up = cam.up - glm::dot(cam.up, rig.forward) * rig.forward;
        CHECK_THAT(distance(rig.up, glm::normalize(expected_up)), WithinAbs(0.0, kExact));
    }
}

TEST_CASE("camera: orthographic rays are parallel and spread over the view", "[camera]") {
    Camera cam;
    cam.projection = Projection::orthographic;
    cam.eye = Vec3{0.0, 0.0, -5.0};
    cam.look_at = Vec3{0.0};
    cam.up = Vec3{0.0, 1.0, 0.0};
    cam.view_width = 8.0;
    const int w = 160, h = 80;  // aspect 2: the view is 8 wide and 4 high
    CameraRig rig = make_camera_rig(cam, w, h);

    for (double px : {0.0, 33.3, 80.0, 160.0})
        for (double py : {0.0, 41.0, 80.0}) {
            Ray ray = camera_ray(rig, px, py);
            CHECK(ray.dir == rig.forward);
            // All origins lie in the plane through the eye across the view.
            CHECK_THAT(glm::dot(ray.origin - cam.eye, rig.forward), WithinAbs(0.0, kExact));
        }
    Ray left = camera_ray(rig, 0.0, h / 2.0);
    Ray right = camera_ray(rig, w, h / 2.0);
    Ray top = camera_ray(rig, w / 2.0, 0.0);
    Ray bottom = camera_ray(rig, w / 2.0, h);
    CHECK_THAT(distance(left.origin, right.origin), WithinAbs(8.0, kExact));
    CHECK_THAT(distance(top.origin, bottom.origin), WithinAbs(4.0, kExact));
    CHECK_THAT(distance(camera_ray(rig, w / 2.0, h / 2.0).origin, cam.eye), WithinAbs(0.0, kExact));
    CHECK_THAT(distance(right.origin, Vec3{-4.0, 0.0, -5.0}), WithinAbs(0.0, kExact));
    CHECK_THAT(distance(top.origin, Vec3{0.0, 2.0, -5.0}), WithinAbs(0.0, kExact));
}

TEST_CASE("camera: up and the view direction are directions, of any length", "[camera]") {
    const CameraRig reference = make_camera_rig(perspective(50.0), 40, 30);
    // glm::normalize squares these to 0: 'up 0 0 1e-200' would give NaN rays, an empty image.
    for (double scale : {1e-200, 1e-300, 5e-324, 1e-150, 3.0, 1e12}) {
        CAPTURE(scale);
        Camera cam = perspective(50.0);
        cam.up *= scale;
        CameraRig rig = make_camera_rig(cam, 40, 30);
        CHECK_THAT(distance(rig.right, reference.right), WithinAbs(0.0, kExact));
        CHECK_THAT(distance(rig.up, reference.up), WithinAbs(0.0, kExact));
    }
    // An eye at the origin and a look_at 1e-200 from it: a direction like any other.
    for (double scale : {1e-200, 1e-300, 1e-150, 1e12}) {
        CAPTURE(scale);
        Camera cam = perspective(50.0);
        cam.eye = Vec3{0.0};
        cam.look_at = Vec3{3.0 * scale, 4.0 * scale, 0.0};
        CameraRig rig = make_camera_rig(cam, 40, 30);
        Ray ray = camera_ray(rig, 7.5, 3.5), expected = camera_ray(reference, 7.5, 3.5);
        CHECK_THAT(distance(rig.forward, reference.forward), WithinAbs(0.0, kExact));
        CHECK_THAT(distance(ray.dir, expected.dir), WithinAbs(0.0, kExact));
    }
}

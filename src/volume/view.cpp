// Fitting volume views around the solids, and the fixed direction set.
#include "volume/view.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <utility>

#include "core/numeric.h"
#include "geometry/support.h"
#include "scene/camera_rig.h"

namespace strahl {

namespace {

/// A right-handed frame around `forward`, `up` as close to +y as the direction allows.
void frame(const Vec3& forward, Vec3& right, Vec3& up) {
    Vec3 hint = std::abs(forward.y) < 0.9 ? Vec3{0.0, 1.0, 0.0} : Vec3{0.0, 0.0, 1.0};
    right = glm::normalize(glm::cross(forward, hint));
    up = glm::cross(right, forward);
}

}  // namespace

Vec3 default_view_direction() {
    double around = 40.0 * kPi / 180.0, down = 40.0 * kPi / 180.0;
    return glm::normalize(Vec3{std::cos(down) * std::sin(around), -std::sin(down),
                               std::cos(down) * std::cos(around)});
}

namespace {

/// Half the box's diagonal, never zero (a box around a point still gets a window).
double half_diagonal(const Bounds& b) {
    double r = 0.5 * glm::length(b.hi - b.lo);
    return r > 0.0 ? r : 1.0;
}

}  // namespace

/// A sphere around the shape where one is tighter than its box in some directions.
std::optional<std::pair<Vec3, double>> bounding_ball(const Shape& shape) {
    if (const auto* s = std::get_if<Sphere>(&shape)) return std::pair{s->center, s->radius};
    if (const auto* c = std::get_if<Cylinder>(&shape); c && c->kind != CylinderKind::infinite)
        return std::pair{0.5 * (c->base + c->top), std::hypot(0.5 * c->height, c->radius)};
    if (const auto* t = std::get_if<Torus>(&shape))
        return std::pair{t->center, t->major + t->minor};
    return std::nullopt;
}

Bounds solids_bounds(const Primitives& solids) {
    Bounds box;
    for (const Primitive& p : solids) box.expand(bounds(p.shape));
    return box;
}

VolumeView fit_parallel_view(const Primitives& solids, const Vec3& dir, double margin) {
    VolumeView v;
    v.projection = VolumeProjection::parallel;
    v.forward = glm::normalize(dir);
    frame(v.forward, v.right, v.up);
    // The window's extent along right and up: per solid the projection of its box, cut down
    // by that of its bounding sphere (both bound it), then the union over the solids. A mesh's
    // extent is exact: that of its vertices.
    Vec2 lo{kInfinity}, hi{-kInfinity};
    for (const Primitive& p : solids) {
        Vec2 plo{kInfinity}, phi{-kInfinity};
        if (const auto* mesh = std::get_if<TriangleMesh>(&p.shape)) {
            for (const auto& tri : mesh->geometry->corners)
                for (const Vec3& c : tri) {
                    Vec2 q{glm::dot(c, v.right), glm::dot(c, v.up)};
                    lo = glm::min(lo, q);
                    hi = glm::max(hi, q);
                }
            continue;
        }
        for (const Vec3& c : bounds(p.shape).corners()) {
            Vec2 q{glm::dot(c, v.right), glm::dot(c, v.up)};
            plo = glm::min(plo, q);
            phi = glm::max(phi, q);
        }
        if (auto ball = bounding_ball(p.shape)) {
            Vec2 q{glm::dot(ball->first, v.right), glm::dot(ball->first, v.up)};
            plo = glm::max(plo, q - ball->second);
            phi = glm::min(phi, q + ball->second);
        }
        lo = glm::min(lo, plo);
        hi = glm::max(hi, phi);
    }
    Bounds box = solids_bounds(solids);
    double r = half_diagonal(box);
    Vec2 mid = 0.5 * (lo + hi);
    Vec3 along = glm::dot(box.center(), v.forward) * v.forward;
    v.origin = mid.x * v.right + mid.y * v.up + along - 2.0 * r * v.forward;
    double floor = kFlatWindowRel * r;
    v.half_width = margin * std::max(0.5 * (hi.x - lo.x), floor);
    v.half_height = margin * std::max(0.5 * (hi.y - lo.y), floor);
    return v;
}

VolumeView fit_central_view(const Primitives& solids, const Vec3& dir, double distance,
                            double margin) {
    Bounds box = solids_bounds(solids);
    VolumeView v;
    v.projection = VolumeProjection::central;
    v.forward = glm::normalize(dir);
    frame(v.forward, v.right, v.up);
    double r = half_diagonal(box);
    v.origin = box.center() - distance * r * v.forward;
    // Every corner lies in front of the eye (distance > 1): project each onto the image plane.
    double hw = 0.0, hh = 0.0;
    for (const Vec3& p : box.corners()) {
        Vec3 q = p - v.origin;
        double depth = glm::dot(q, v.forward);
        hw = std::max(hw, std::abs(glm::dot(q, v.right)) / depth);
        hh = std::max(hh, std::abs(glm::dot(q, v.up)) / depth);
    }
    double floor = kFlatWindowRel / distance;
    v.half_width = margin * std::max(hw, floor);
    v.half_height = margin * std::max(hh, floor);
    return v;
}

VolumeView scene_camera_view(const Camera& camera, int width, int height) {
    CameraRig rig = make_camera_rig(camera, width, height);
    VolumeView v;
    v.projection = rig.projection == Projection::perspective ? VolumeProjection::central
                                                             : VolumeProjection::parallel;
    v.origin = rig.eye;
    v.forward = rig.forward;
    v.right = rig.right;
    v.up = rig.up;
    v.half_width = rig.half_width;
    v.half_height = rig.half_height;
    v.scene_camera = true;
    return v;
}

InView shape_in_view(const VolumeView& view, const Shape& shape) {
    // The view is the intersection of half-spaces n·x <= d: the four sides of the window (or of
    // the frustum, planes through the eye), and the camera's plane. The shape lies in it when
    // its support along each n is within d; beyond it, exactly, a point of it lies outside.
    const bool central = view.projection == VolumeProjection::central;
    struct Side {
        Vec3 n;
        double d;
    };
    std::vector<Side> sides;
    for (const auto& [axis, half] :
         {std::pair{view.right, view.half_width}, std::pair{view.up, view.half_height}})
        for (double sign : {1.0, -1.0}) {
            if (central) {
                // Through the eye, tilted out by the half angle's tangent.
                Vec3 n = glm::normalize(sign * axis - half * view.forward);
                sides.push_back({n, glm::dot(n, view.origin)});
            } else {
                sides.push_back({sign * axis, glm::dot(sign * axis, view.origin) + half});
            }
        }
    bool unknown = false;
    // The camera's plane first: a solid partly behind it is reported as that.
    Support back = support(shape, -view.forward);
    const double plane = -glm::dot(view.forward, view.origin);
    if (back.reach > plane || (central && back.reach == plane)) {
        if (back.exact) return InView::behind;
        unknown = true;
    }
    for (const Side& side : sides) {
        Support s = support(shape, side.n);
        if (s.reach <= side.d) continue;
        if (s.exact) return InView::beside;
        unknown = true;
    }
    return unknown ? InView::unknown : InView::inside;
}

std::vector<Camera> cameras_around(const Camera& camera, int k) {
    std::vector<Camera> cameras;
    if (k <= 0) return cameras;
    cameras.push_back(camera);
    const Vec3 from = camera.eye - camera.look_at;
    const double distance = glm::length(from);
    // A frame with the camera's own direction as its pole, so position 0 is the camera.
    const Vec3 pole = from / distance;
    Vec3 a, b;
    frame(pole, a, b);
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    for (int i = 1; i < k; ++i) {
        // Heights evenly over (-1, 1), turned by the golden angle: an even spread of points.
        double z = 1.0 - 2.0 * (static_cast<double>(i) + 0.5) / static_cast<double>(k);
        double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
        double phi = golden * static_cast<double>(i);
        Vec3 d = z * pole + rho * (std::cos(phi) * a + std::sin(phi) * b);
        Camera c = camera;
        c.eye = camera.look_at + distance * d;
        // The camera's up, unless the new direction runs close along it: then that of the
        // frame fitted views use.
        if (std::abs(glm::dot(glm::normalize(camera.up), d)) >= 0.9) {
            Vec3 right, up;
            frame(-d, right, up);
            c.up = up;
        }
        cameras.push_back(c);
    }
    return cameras;
}

std::vector<Vec3> fixed_view_directions(int k) {
    std::vector<Vec3> dirs;
    if (k <= 0) return dirs;
    dirs.push_back(default_view_direction());
    // The rest: a Fibonacci spiral over the hemisphere z > 0, turned so it does not repeat the
    // first direction.
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    for (int i = 1; i < k; ++i) {
        double z = 1.0 - (static_cast<double>(i) - 0.5) / static_cast<double>(k - 1);
        double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
        double phi = golden * static_cast<double>(i) + 0.3;
        dirs.push_back(glm::normalize(Vec3{rho * std::cos(phi), z, rho * std::sin(phi)}));
    }
    return dirs;
}

}  // namespace strahl

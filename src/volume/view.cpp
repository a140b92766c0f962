// Fitting volume views around the solids, and the fixed direction set.
#include "volume/view.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <utility>

#include "core/numeric.h"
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

Bounds solids_bounds(const std::vector<Primitive>& solids) {
    Bounds box;
    for (const Primitive& p : solids) box.expand(bounds(p.shape));
    return box;
}

VolumeView fit_parallel_view(const std::vector<Primitive>& solids, const Vec3& dir, double margin) {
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

VolumeView fit_central_view(const std::vector<Primitive>& solids, const Vec3& dir, double distance,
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

namespace {

/// The view's region in its own frame: a point at depth z (along forward) and lateral x, y is
/// in view when z is positive (central) or not negative (parallel) and |x|, |y| are within the
/// half extents (times z for central).
struct ViewRegion {
    const VolumeView& view;

    bool central() const { return view.projection == VolumeProjection::central; }
    double depth(const Vec3& p) const { return glm::dot(p - view.origin, view.forward); }
    bool in_front(const Vec3& p) const { return central() ? depth(p) > 0.0 : depth(p) >= 0.0; }
    bool beside(const Vec3& p) const {
        Vec3 q = p - view.origin;
        double scale = central() ? depth(p) : 1.0;
        return std::abs(glm::dot(q, view.right)) > view.half_width * scale ||
               std::abs(glm::dot(q, view.up)) > view.half_height * scale;
    }

    /// The ball lies wholly in view: in front by more than its radius, and at least its radius
    /// inside each side of the window or of the frustum.
    bool holds(const Vec3& c, double r) const {
        Vec3 q = c - view.origin;
        double z = glm::dot(q, view.forward);
        double x = std::abs(glm::dot(q, view.right)), y = std::abs(glm::dot(q, view.up));
        if (!central())
            return z - r >= 0.0 && x + r <= view.half_width && y + r <= view.half_height;
        // A side plane through the eye with inward normal (t·forward − side)/√(1 + t²).
        auto clear = [&](double lateral, double t) {
            return (t * z - lateral) / std::sqrt(1.0 + t * t) >= r;
        };
        return z - r > 0.0 && clear(x, view.half_width) && clear(y, view.half_height);
    }

    /// The points' verdict: behind if one is behind, beside if one is outside the sides.
    template <class Points>
    InView points(const Points& ps) const {
        bool side = false;
        for (const Vec3& p : ps) {
            if (!in_front(p)) return InView::behind;
            side = side || beside(p);
        }
        return side ? InView::beside : InView::inside;
    }
};

/// The verdict of the points and ball that bound the shape, when they do not lie on it: they
/// prove it inside, never outside.
InView bounded_by(const ViewRegion& region, const Shape& shape) {
    if (region.points(bounds(shape).corners()) == InView::inside) return InView::inside;
    if (auto ball = bounding_ball(shape); ball && region.holds(ball->first, ball->second))
        return InView::inside;
    return InView::unknown;
}

InView csg_in_view(const ViewRegion& region, const CsgTree& tree, std::int32_t node,
                   const Affine* to_world);

/// A CSG leaf or child, placed by `to_world` (the CSG's own transform) if given.
InView part_in_view(const ViewRegion& region, const CsgTree& tree, std::int32_t child,
                    const Affine* to_world) {
    if (child < 0) return csg_in_view(region, tree, -1 - child, to_world);
    const Shape& leaf = tree.leaves[static_cast<std::size_t>(child)];
    return to_world ? shape_in_view(region.view, transformed(leaf, *to_world))
                    : shape_in_view(region.view, leaf);
}

/// A union lies in view if all its children do, and out of it if one does; an intersection in
/// view if one child does; a difference if its first child does.
InView csg_in_view(const ViewRegion& region, const CsgTree& tree, std::int32_t node,
                   const Affine* to_world) {
    const CsgNode& n = tree.nodes[static_cast<std::size_t>(node)];
    if (n.op == CsgOp::subtract) {
        InView first = part_in_view(region, tree, n.children[0], to_world);
        return first == InView::inside ? first : InView::unknown;
    }
    bool all_inside = true;
    for (std::int32_t child : n.children) {
        InView v = part_in_view(region, tree, child, to_world);
        if (n.op == CsgOp::intersect && v == InView::inside) return v;
        if (n.op == CsgOp::unite && (v == InView::beside || v == InView::behind)) return v;
        all_inside = all_inside && v == InView::inside;
    }
    return n.op == CsgOp::unite && all_inside ? InView::inside : InView::unknown;
}

}  // namespace

InView shape_in_view(const VolumeView& view, const Shape& shape) {
    ViewRegion region{view};
    const auto* placed = std::get_if<Transformed>(&shape);
    const Shape& local = placed ? *placed->shape : shape;
    const Affine w = placed ? to_world(*placed) : Affine{};
    std::vector<Vec3> points;
    auto add = [&](const Vec3& p) { points.push_back(w.point(p)); };
    // Shapes that lie within their points' hull and reach every one of them: the points'
    // verdict is the shape's, either way (the region is convex).
    if (const auto* b = std::get_if<Box>(&local)) {
        for (const Vec3& c : Bounds{b->lo, b->hi}.corners()) add(c);
    } else if (const auto* t = std::get_if<Triangle>(&local)) {
        for (const Vec3& c : {t->v0, t->v1, t->v2}) add(c);
    } else if (const auto* poly = std::get_if<Polygon>(&local)) {
        for (const Vec3& c : poly->vertices) add(c);
    } else if (const auto* mesh = std::get_if<TriangleMesh>(&local)) {
        for (const auto& tri : mesh->geometry->corners)
            for (const Vec3& c : tri) add(c);
    } else if (const auto* sphere = std::get_if<Sphere>(&local); sphere && !placed) {
        // The ball is the sphere: in view, or a point of it lies outside.
        if (region.holds(sphere->center, sphere->radius)) return InView::inside;
        double front = region.depth(sphere->center) - sphere->radius;
        bool behind = front < 0.0 || (region.central() && front == 0.0);
        return behind ? InView::behind : InView::beside;
    } else if (const auto* csg = std::get_if<Csg>(&local)) {
        if (bounded_by(region, shape) == InView::inside) return InView::inside;
        return csg_in_view(region, *csg->tree, 0, placed ? &w : nullptr);
    } else {
        return bounded_by(region, shape);
    }
    return region.points(points);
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

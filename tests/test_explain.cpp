// The ray explainer's Probe: each surface's implicit equation F at the points where lines
// cross it is 0 to rounding, and off the surface F / |grad F| is the distance to it, outside
// positive, so the equation, its constants and its gradient all agree with the shape. The
// coursework's worked example gives exactly 0 in the cylinder's own coordinates.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/affine.h"
#include "explain/probe.h"
#include "geometry/shape.h"

using namespace strahl;

namespace {

/// Every crossing of each line with `shape`: F ≈ 0 there, and at the point moved a small step
/// along the outward normal, F / |grad F| is that step.
void check_probe(const Shape& shape, double size, const std::vector<Ray>& lines,
                 const char* equation) {
    int checked = 0;
    for (const Ray& line : lines) {
        CrossingList found;
        crossings(shape, line, found);
        for (const Crossing& c : found) {
            if (!std::isfinite(c.t)) continue;
            Vec3 p = line.at(c.t);
            Probe on = probe(shape, c.part, c.element, p);
            INFO(on.equation << " at t = " << c.t);
            REQUIRE(on.gradient > 0.0);
            CHECK(std::abs(on.value / on.gradient) <= 1e-9 * size);
            const auto [surface, normal] = surface_at(shape, p, c.part, c.element);
            const double step = 1e-4 * size;
            for (double sign : {1.0, -1.0}) {
                Probe off = probe(shape, c.part, c.element, surface + sign * step * normal);
                CHECK(off.value / off.gradient == Approx(sign * step).epsilon(1e-3));
            }
            ++checked;
        }
        if (equation && !found.empty())
            CHECK(probe(shape, found[0].part, found[0].element, line.at(found[0].t)).equation ==
                  equation);
    }
    CHECK(checked >= 2);
}

std::vector<Ray> lines_through(const Vec3& centre, double size) {
    return {Ray{centre + Vec3{-3 * size, 0.11 * size, 0.07 * size}, Vec3{1, 0.02, -0.01}},
            Ray{centre + Vec3{0.13 * size, -3 * size, 0.21 * size}, Vec3{0.05, 1, 0.1}},
            Ray{centre + Vec3{0.17 * size, 0.09 * size, -3 * size}, Vec3{-0.03, 0.04, 1}},
            Ray{centre + Vec3{-2 * size, -2 * size, -2 * size}, Vec3{1, 1.1, 0.9}}};
}

}  // namespace

TEST_CASE("probe: the exercise's cylinder gives F = 0 at I1 and I2", "[probe]") {
    Shape cylinder = make_cylinder(Vec3{0.0}, Vec3{0, 0, 1}, 17.0, CylinderKind::infinite);
    for (Vec3 point : {Vec3{15, 8, 7}, Vec3{-8, 15, 10}}) {
        Probe p = probe(cylinder, Part::surface, -1, point);
        CHECK(p.equation == "x^2 + y^2 - r^2");
        CHECK(p.constants == "r = 17");
        CHECK(p.local == point);  // the cylinder's frame is the world's
        CHECK(p.value == 0.0);
    }
    // A point a unit further out along x: 16² + 8² − 17² = 31.
    CHECK(probe(cylinder, Part::surface, -1, Vec3{16, 8, 7}).value == 31.0);
}

TEST_CASE("probe: F is 0 on every surface and the distance next to it", "[probe]") {
    SECTION("sphere") {
        check_probe(Sphere{Vec3{1, -2, 0.5}, 1.5}, 1.5, lines_through(Vec3{1, -2, 0.5}, 1.5),
                    "x^2 + y^2 + z^2 - r^2");
    }
    SECTION("cylinder, capped, its side and caps, on a slanted axis") {
        Shape c = make_cylinder(Vec3{0, 0, 0}, Vec3{1, 2, 2}, 0.8, CylinderKind::capped);
        check_probe(c, 1.0, lines_through(Vec3{0.5, 1, 1}, 1.0), nullptr);
        // Along the axis: both caps.
        check_probe(c, 1.0, {Ray{Vec3{-1, -2, -2}, Vec3{1, 2, 2}}}, "-z");
    }
    SECTION("cylinder, open and infinite") {
        check_probe(make_cylinder(Vec3{0, 0, 0}, Vec3{0, 3, 0}, 1.0, CylinderKind::open), 1.0,
                    lines_through(Vec3{0, 1.5, 0}, 1.0), "x^2 + y^2 - r^2");
        check_probe(make_cylinder(Vec3{2, 0, 0}, Vec3{2, 0, 1}, 2.0, CylinderKind::infinite), 2.0,
                    lines_through(Vec3{2, 0, 0}, 2.0), "x^2 + y^2 - r^2");
    }
    SECTION("cone, its side and caps") {
        Shape c = make_cone(Vec3{0, 0, 0}, 2.0, Vec3{0, 0, 2}, 0.5, true);
        check_probe(c, 2.0, lines_through(Vec3{0, 0, 1}, 1.0), nullptr);
        check_probe(c, 2.0, {Ray{Vec3{0.1, 0.2, -3}, Vec3{0, 0, 1}}}, "-z");
        check_probe(c, 2.0, {Ray{Vec3{-3, 0.1, 0.5}, Vec3{1, 0, 0}}}, "x^2 + y^2 - (r0 + s z)^2");
    }
    SECTION("torus, the quartic") {
        Shape t = Torus{Vec3{0, 1, 0}, glm::normalize(Vec3{0, 1, 1}), 2.0, 0.5};
        check_probe(t, 2.0, lines_through(Vec3{0, 1, 0}, 1.0), nullptr);
        check_probe(t, 2.0, {Ray{Vec3{-5, 1, 0}, Vec3{1, 0, 0}}},
                    "(x^2 + y^2 + z^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + y^2)");
    }
    SECTION("box, plane, triangle") {
        check_probe(Box{Vec3{-1, -0.5, 0}, Vec3{2, 1, 0.5}}, 1.0,
                    lines_through(Vec3{0.5, 0.2, 0.25}, 0.5), nullptr);
        check_probe(Plane{Vec3{0, 1, 0}, glm::normalize(Vec3{0.2, 1, 0.1})}, 1.0,
                    lines_through(Vec3{0, 1, 0}, 1.0), "n.(p - p0)");
        // A triangle has no inside: the step along its normal is still its distance.
        check_probe(
            Triangle{Vec3{-2, -2, 0.3}, Vec3{3, -2, 0.1}, Vec3{0, 3, 0.2}}, 1.0,
            {Ray{Vec3{0.1, 0.2, -2}, Vec3{0.01, 0.02, 1}}, Ray{Vec3{0.3, -0.5, 2}, Vec3{0, 0, -1}}},
            "n.(p - p0)");
    }
    SECTION("a transformed sphere, in its own space") {
        Shape s = transformed(Sphere{Vec3{0.0}, 1.0}, translation(Vec3{1, 2, 3}));
        check_probe(s, 1.0, lines_through(Vec3{1, 2, 3}, 1.0), "x^2 + y^2 + z^2 - r^2");
    }
    SECTION("CSG: the leaf a crossing lies on") {
        Shape d = make_csg(CsgOp::subtract, {Box{Vec3{-1.0}, Vec3{1.0}}, Sphere{Vec3{0.0}, 1.2}});
        int spheres = 0;
        for (const Ray& line : lines_through(Vec3{0.0}, 1.0)) {
            CrossingList found;
            crossings(d, line, found);
            for (const Crossing& c : found) {
                Probe p = probe(d, c.part, c.element, line.at(c.t));
                CHECK(std::abs(p.value / p.gradient) <= 1e-9);
                spheres += p.equation == "x^2 + y^2 + z^2 - r^2";
            }
        }
        CHECK(spheres > 0);
    }
}

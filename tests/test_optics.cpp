// Optics: mirror reflection, Snell refraction with total internal reflection, Schlick's
// Fresnel term, and the solid checker pattern.
#include <catch2/catch.hpp>
#include <cmath>

#include "render/optics.h"

using namespace strahl;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double kExact = 1e-12;        // answers that are exact up to a few roundings
constexpr double kNearCritical = 1e-9;  // relative step either side of the critical angle
constexpr double kGlass = 1.5;

const Vec3 kUp{0.0, 1.0, 0.0};

double distance(const Vec3& a, const Vec3& b) {
    return glm::length(a - b);
}

/// A unit direction arriving at a surface with normal +y, at `theta` from the normal, in the
/// vertical plane at `azimuth` round the normal (so the tests do not lie along an axis).
Vec3 incoming(double theta, double azimuth = 0.7) {
    return Vec3{std::sin(theta) * std::cos(azimuth), -std::cos(theta),
                std::sin(theta) * std::sin(azimuth)};
}

double sin_from_normal(const Vec3& d, const Vec3& n) {
    return glm::length(glm::cross(d, n));
}

}  // namespace

TEST_CASE("optics: reflect mirrors about the normal", "[optics]") {
    CHECK(reflect(Vec3{1.0, -1.0, 0.0}, kUp) == Vec3{1.0, 1.0, 0.0});
    // Either orientation of the normal gives the same mirror direction.
    CHECK(reflect(Vec3{1.0, -1.0, 0.0}, -kUp) == Vec3{1.0, 1.0, 0.0});
    CHECK(reflect(-kUp, kUp) == kUp);

    Vec3 n = glm::normalize(Vec3{1.0, 2.0, -2.0});
    Vec3 d = glm::normalize(Vec3{-3.0, -1.0, 0.5});
    Vec3 r = reflect(d, n);
    CHECK_THAT(glm::length(r), WithinAbs(1.0, kExact));
    CHECK_THAT(glm::dot(r, n), WithinAbs(-glm::dot(d, n), kExact));  // angle in = angle out
    CHECK_THAT(distance(reflect(r, n), d), WithinAbs(0.0, kExact));  // twice is the identity
    // The tangential part is kept.
    CHECK_THAT(distance(r - glm::dot(r, n) * n, d - glm::dot(d, n) * n), WithinAbs(0.0, kExact));
}

TEST_CASE("optics: refract obeys Snell's law", "[optics]") {
    // eta = n_incident / n_transmitted; below the critical angle sin θt = eta sin θi.
    for (double eta : {1.0 / kGlass, 1.0 / 1.33, 1.0, 1.33, kGlass}) {
        double max_theta = eta > 1.0 ? std::asin(1.0 / eta) * (1.0 - 1e-6) : radians(89.9);
        for (int i = 0; i <= 30; ++i) {
            double theta = max_theta * i / 30.0;
            CAPTURE(eta, theta);
            Vec3 d = incoming(theta);
            auto t = refract(d, kUp, eta);
            REQUIRE(t);
            CHECK_THAT(glm::length(*t), WithinAbs(1.0, kExact));
            CHECK(glm::dot(*t, kUp) < 0.0);  // it goes through, to the other side
            CHECK_THAT(sin_from_normal(*t, kUp), WithinAbs(eta * std::sin(theta), kExact));
            // It stays in the plane of incidence, bending towards or away from the normal.
            CHECK_THAT(glm::dot(*t, glm::cross(d, kUp)), WithinAbs(0.0, kExact));
        }
    }
}

TEST_CASE("optics: at normal incidence the ray goes straight through", "[optics]") {
    Vec3 n = glm::normalize(Vec3{1.0, -2.0, 2.0});
    for (double eta : {1.0 / kGlass, kGlass}) {
        auto t = refract(-n, n, eta);
        REQUIRE(t);
        CHECK_THAT(distance(*t, -n), WithinAbs(0.0, kExact));
    }
    // Equal indices do not bend the ray at any angle.
    Vec3 d = incoming(1.2);
    auto same = refract(d, kUp, 1.0);
    REQUIRE(same);
    CHECK_THAT(distance(*same, d), WithinAbs(0.0, kExact));
}

TEST_CASE("optics: total internal reflection starts exactly at the critical angle", "[optics]") {
    // From inside glass into air, eta = 1.5: the critical angle is asin(1/1.5) ≈ 41.8°.
    const double critical = std::asin(1.0 / kGlass);
    auto below = refract(incoming(critical * (1.0 - kNearCritical)), kUp, kGlass);
    REQUIRE(below);
    CHECK_THAT(glm::length(*below), WithinAbs(1.0, kExact));
    CHECK(std::abs(glm::dot(*below, kUp)) < 1e-3);  // just below it, the ray leaves grazing
    CHECK_FALSE(refract(incoming(critical * (1.0 + kNearCritical)), kUp, kGlass));
    for (double theta : {0.75, 1.0, 1.3, 1.5, kPi / 2.0}) {
        CAPTURE(theta);
        CHECK_FALSE(refract(incoming(theta), kUp, kGlass));
    }
}

TEST_CASE("optics: Schlick's reflectance", "[optics]") {
    const double r0 = std::pow((1.0 - kGlass) / (1.0 + kGlass), 2.0);
    const double critical = std::asin(1.0 / kGlass);

    SECTION("normal incidence gives R0 = ((n1 - n2)/(n1 + n2))^2, 0.04 for air to glass") {
        CHECK_THAT(r0, WithinAbs(0.04, kExact));
        CHECK_THAT(schlick_reflectance(1.0, 1.0, kGlass), WithinAbs(0.04, kExact));
        CHECK_THAT(schlick_reflectance(1.0, kGlass, 1.0), WithinAbs(0.04, kExact));
        CHECK_THAT(schlick_reflectance(1.0, 1.0, 1.33),
                   WithinAbs(std::pow(0.33 / 2.33, 2.0), kExact));
    }
    SECTION("between the ends it is R0 + (1 - R0)(1 - cos)^5") {
        for (double c : {0.1, 0.3, 0.5, 0.7, 0.9}) {
            CAPTURE(c);
            const double fifth = (1.0 - c) * (1.0 - c) * (1.0 - c) * (1.0 - c) * (1.0 - c);
            CHECK_THAT(schlick_reflectance(c, 1.0, kGlass),
                       WithinAbs(r0 + (1.0 - r0) * fifth, kExact));
        }
        // From inside it takes the transmitted angle: a sine of 0.6 in glass is 0.9 in air.
        const double cos_air = std::sqrt(1.0 - 0.81);
        CHECK_THAT(schlick_reflectance(0.8, kGlass, 1.0),
                   WithinAbs(r0 + (1.0 - r0) * std::pow(1.0 - cos_air, 5.0), kExact));
    }
    SECTION("grazing incidence reflects everything") {
        CHECK_THAT(schlick_reflectance(0.0, 1.0, kGlass), WithinAbs(1.0, kExact));
    }
    SECTION("beyond the critical angle from inside it is exactly 1") {
        for (double theta : {critical * (1.0 + kNearCritical), 0.8, 1.2, kPi / 2.0}) {
            CAPTURE(theta);
            CHECK(schlick_reflectance(std::cos(theta), kGlass, 1.0) == 1.0);
        }
        CHECK(schlick_reflectance(std::cos(critical * (1.0 - 1e-3)), kGlass, 1.0) < 1.0);
    }
    SECTION("from the denser side it uses the transmitted angle: both ways agree") {
        // Reflectance belongs to the interface, not the direction of travel: the pair of angles
        // related by Snell's law must give the same value from either side.
        for (int i = 0; i <= 90; ++i) {
            double theta_air = radians(i * 0.999);
            double theta_glass = std::asin(std::sin(theta_air) / kGlass);
            CAPTURE(theta_air);
            CHECK_THAT(schlick_reflectance(std::cos(theta_glass), kGlass, 1.0),
                       WithinAbs(schlick_reflectance(std::cos(theta_air), 1.0, kGlass), kExact));
        }
    }
    SECTION("it never falls as the angle grows") {
        int falls_outside = 0, falls_inside = 0, out_of_range = 0;
        double prev_out = 0.0, prev_in = 0.0;
        for (int i = 0; i <= 900; ++i) {
            double cos_theta = std::cos(radians(i * 0.1));
            double out = schlick_reflectance(cos_theta, 1.0, kGlass);
            double in = schlick_reflectance(cos_theta, kGlass, 1.0);
            if (out < prev_out) ++falls_outside;
            if (in < prev_in) ++falls_inside;
            prev_out = out;
            prev_in = in;
            for (double r : {out, in})
                if (r < r0 - kExact || r > 1.0) ++out_of_range;
        }
        CHECK(out_of_range == 0);  // between R0 and 1
        CHECK(falls_outside == 0);
        CHECK(falls_inside == 0);
    }
}

TEST_CASE("optics: surface_color without a checker is the plain colour", "[optics]") {
    Material m;
    m.color = Color{0.1, 0.2, 0.3};
    CHECK(surface_color(m, Vec3{0.5, -7.0, 3.0}, kUp) == m.color);
}

TEST_CASE("optics: the checker alternates across unit cells", "[optics]") {
    Material m;
    m.checker = Checker{Color{1.0, 0.0, 0.0}, Color{0.0, 0.0, 1.0}, 1.0};
    int wrong = 0;
    for (int x = -3; x <= 3; ++x)
        for (int y = -3; y <= 3; ++y)
            for (int z = -3; z <= 3; ++z) {
                // Cell centres: the colour flips with every step along any axis.
                Vec3 p{x + 0.5, y + 0.5, z + 0.5};
                bool even = (x + y + z) % 2 == 0;
                Color expected = even ? m.checker->even : m.checker->odd;
                if (surface_color(m, p, kUp) != expected) ++wrong;
            }
    CHECK(wrong == 0);

    SECTION("cells scale with the checker size") {
        m.checker->size = 2.0;
        CHECK(surface_color(m, Vec3{0.5, 0.5, 0.5}, kUp) == m.checker->even);
        CHECK(surface_color(m, Vec3{1.5, 0.5, 0.5}, kUp) == m.checker->even);
        CHECK(surface_color(m, Vec3{2.5, 0.5, 0.5}, kUp) == m.checker->odd);
        CHECK(surface_color(m, Vec3{-0.5, 0.5, 0.5}, kUp) == m.checker->odd);
    }
}

TEST_CASE("optics: a plane on a checker boundary gets one colour per square", "[optics]") {
    // The floor y = 0 with normal +y lies exactly on a boundary between two layers of cubes.
    // Hit points there carry rounding noise in y of either sign; the pattern must not.
    Material m;
    m.checker = Checker{Color{1.0}, Color{0.0}, 1.0};
    int noisy = 0, points = 0;
    for (int i = -20; i < 20; ++i)
        for (int k = -20; k < 20; ++k) {
            double x = 0.25 * i + 0.125;  // never on a boundary in x or z
            double z = 0.25 * k + 0.125;
            Color reference = surface_color(m, Vec3{x, 0.0, z}, kUp);
            // The layer below the floor decides: cell (floor x, -1, floor z).
            bool even = (static_cast<long long>(std::floor(x)) - 1 +
                         static_cast<long long>(std::floor(z))) %
                            2 ==
                        0;
            if (reference != (even ? m.checker->even : m.checker->odd)) ++noisy;
            for (double dy : {1e-15, -1e-15, 1e-12, -1e-12, 1e-9, -1e-9}) {
                ++points;
                if (surface_color(m, Vec3{x, dy, z}, kUp) != reference) ++noisy;
            }
        }
    CHECK(points == 40 * 40 * 6);
    CHECK(noisy == 0);

    SECTION("the same far from the origin") {
        int far_noisy = 0;
        for (double dy : {0.0, 1e-12, -1e-12, 1e-9, -1e-9}) {
            Vec3 a{1e5 + 0.5, 3.0 + dy, -1e5 + 0.5};
            if (surface_color(m, a, kUp) != surface_color(m, Vec3{1e5 + 0.5, 3.0, -1e5 + 0.5}, kUp))
                ++far_noisy;
        }
        CHECK(far_noisy == 0);
    }
}

TEST_CASE("optics: no change of index reflects nothing", "[optics]") {
    for (double c : {1.0, 0.5, 0.1, 0.0}) CHECK(schlick_reflectance(c, 1.0, 1.0) == 0.0);
    CHECK(schlick_reflectance(0.3, 1.5, 1.5) == 0.0);
}

TEST_CASE("optics: the checker works at the largest coordinates", "[optics]") {
    // Cell indices beyond the range of any integer type: the parity is computed in floating
    // point, so this is defined behaviour and still alternates.
    Material m;
    m.checker = Checker{Color{1.0}, Color{0.0}, 1e-7};
    Vec3 n{0.0, 1.0, 0.0};
    Color a = surface_color(m, Vec3{1e12, 0.5e-7, 0.5e-7}, n);
    Color b = surface_color(m, Vec3{1e12 + 2e-4, 0.5e-7, 0.5e-7}, n);
    CHECK((a == Color{1.0} || a == Color{0.0}));
    CHECK((b == Color{1.0} || b == Color{0.0}));
}

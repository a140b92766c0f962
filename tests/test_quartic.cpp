// The cubic and quartic solvers against polynomials built from known roots: distinct, double,
// complex pairs, roots spread over twelve orders of magnitude, and random ones.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "core/quartic.h"

using namespace strahl;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

constexpr double kSimpleRel = 1e-12;  // a well separated simple root, relative to its size
constexpr double kDoubleAbs = 1e-7;   // a double root is only good to about sqrt(eps)
constexpr double kRandomRel = 1e-9;   // random roots at least 1e-2 apart, relative to the scale

/// The coefficients of lead·(x - r0)(x - r1)... times x² + px + q for each complex pair, highest
/// power first.
std::vector<double> expand(double lead, const std::vector<double>& real,
                           const std::vector<std::pair<double, double>>& pairs = {}) {
    std::vector<double> c{lead};
    auto times = [&c](const std::vector<double>& factor) {
        std::vector<double> out(c.size() + factor.size() - 1, 0.0);
        for (size_t i = 0; i < c.size(); ++i)
            for (size_t j = 0; j < factor.size(); ++j) out[i + j] += c[i] * factor[j];
        c = out;
    };
    for (double r : real) times({1.0, -r});
    for (auto [p, q] : pairs) times({1.0, p, q});
    return c;
}

RealRoots quartic(const std::vector<double>& c) {
    REQUIRE(c.size() == 5);
    return solve_quartic(c[0], c[1], c[2], c[3], c[4]);
}

RealRoots cubic(const std::vector<double>& c) {
    REQUIRE(c.size() == 4);
    return solve_cubic(c[0], c[1], c[2], c[3]);
}

void check_roots(const RealRoots& got, std::vector<double> want, double rel, double abs = 0.0) {
    std::sort(want.begin(), want.end());
    REQUIRE(got.count == static_cast<int>(want.size()));
    for (size_t k = 0; k < want.size(); ++k) {
        CAPTURE(k, want[k]);
        CHECK_THAT(got.x[k], WithinRel(want[k], rel) || WithinAbs(want[k], abs));
    }
}

}  // namespace

TEST_CASE("cubic: three distinct roots, one root, a triple root", "[quartic]") {
    check_roots(cubic(expand(1.0, {1.0, 2.0, 3.0})), {1.0, 2.0, 3.0}, kSimpleRel);
    check_roots(cubic(expand(-2.5, {-4.0, 0.5, 7.0})), {-4.0, 0.5, 7.0}, kSimpleRel);
    // (x - 2)(x² + 1): one real root, by Cardano.
    check_roots(cubic(expand(1.0, {2.0}, {{0.0, 1.0}})), {2.0}, kSimpleRel);
    // x³ exactly, and roots far apart.
    check_roots(cubic({1.0, 0.0, 0.0, 0.0}), {0.0, 0.0, 0.0}, 0.0, 0.0);
    check_roots(cubic(expand(1.0, {-1e-3, 7.0, 1e5})), {-1e-3, 7.0, 1e5}, kSimpleRel);
}

TEST_CASE("quartic: four distinct roots", "[quartic]") {
    check_roots(quartic(expand(1.0, {1.0, 2.0, 3.0, 4.0})), {1.0, 2.0, 3.0, 4.0}, kSimpleRel);
    // Another leading coefficient, roots of both signs, the roots' centre away from 0.
    check_roots(quartic(expand(2.0, {-1.0, 0.5, 3.0, 7.0})), {-1.0, 0.5, 3.0, 7.0}, kSimpleRel);
    check_roots(quartic(expand(-0.125, {10.0, 10.5, 11.0, 13.0})), {10.0, 10.5, 11.0, 13.0},
                kSimpleRel);
    SECTION("biquadratic (no odd powers): x⁴ - 5x² + 4") {
        check_roots(quartic({1.0, 0.0, -5.0, 0.0, 4.0}), {-2.0, -1.0, 1.0, 2.0}, kSimpleRel);
    }
    SECTION("a root at zero") {
        check_roots(quartic(expand(1.0, {0.0, -1.0, 2.0, 5.0})), {-1.0, 0.0, 2.0, 5.0}, kSimpleRel,
                    1e-15);
    }
}

TEST_CASE("quartic: complex pairs are left out", "[quartic]") {
    // (x - 1)(x + 2)(x² + 1) and (x² + 1)(x² + 4).
    check_roots(quartic(expand(1.0, {1.0, -2.0}, {{0.0, 1.0}})), {-2.0, 1.0}, kSimpleRel);
    CHECK(quartic(expand(1.0, {}, {{0.0, 1.0}, {0.0, 4.0}})).count == 0);
    // A pair near the real roots: (x - 3)(x - 4)((x - 3.5)² + 0.01).
    check_roots(quartic(expand(1.0, {3.0, 4.0}, {{-7.0, 12.26}})), {3.0, 4.0}, kSimpleRel);
}

TEST_CASE("quartic: double roots come back twice", "[quartic]") {
    SECTION("two double roots: (x - 1)²(x - 3)²") {
        check_roots(quartic(expand(1.0, {1.0, 1.0, 3.0, 3.0})), {1.0, 1.0, 3.0, 3.0}, 0.0,
                    kDoubleAbs);
    }
    SECTION("a double root and a complex pair: (x - 2)²(x² + 1)") {
        check_roots(quartic(expand(1.0, {2.0, 2.0}, {{0.0, 1.0}})), {2.0, 2.0}, 0.0, kDoubleAbs);
    }
    SECTION("a double root between simple ones: (x + 1)(x - 1)²(x - 5)") {
        check_roots(quartic(expand(1.0, {-1.0, 1.0, 1.0, 5.0})), {-1.0, 1.0, 1.0, 5.0}, 0.0,
                    kDoubleAbs);
    }
    SECTION("the torus case: (s² - R²)², a line tangent to the top of the tube") {
        const double big_r = 3.0;
        check_roots(quartic({1.0, 0.0, -2.0 * big_r * big_r, 0.0, std::pow(big_r, 4)}),
                    {-big_r, -big_r, big_r, big_r}, 0.0, kDoubleAbs);
    }
    SECTION("double roots that are not exactly representable: (x - 0.1)²(x - 0.7)²") {
        check_roots(quartic(expand(1.0, {0.1, 0.1, 0.7, 0.7})), {0.1, 0.1, 0.7, 0.7}, 0.0,
                    kDoubleAbs);
    }
    SECTION("a quadruple root: an even count, all near it") {
        RealRoots r = quartic(expand(1.0, {1.5, 1.5, 1.5, 1.5}));
        CHECK(r.count % 2 == 0);
        for (int k = 0; k < r.count; ++k)
            CHECK_THAT(r.x[static_cast<size_t>(k)], WithinAbs(1.5, 1e-3));
    }
}

TEST_CASE("quartic: roots spread over many orders of magnitude", "[quartic]") {
    // Why: the torus quartic mixes the tube's size with the distance to it; scaling and Newton
    // polishing must keep the small roots' digits next to the large ones.
    check_roots(quartic(expand(1.0, {1e-3, 1.0, 1e3, 1e6})), {1e-3, 1.0, 1e3, 1e6}, 1e-10);
    check_roots(quartic(expand(1.0, {-1e-6, 1e-2, 1e2, 1e4})), {-1e-6, 1e-2, 1e2, 1e4}, 1e-10);
    // Roots of size 1e60 (coefficients up to 1e240) and 1e-60: scaling keeps them finite.
    check_roots(quartic(expand(1.0, {-2e60, 1e60, 3e60, 5e60})), {-2e60, 1e60, 3e60, 5e60},
                kSimpleRel);
    check_roots(quartic(expand(1.0, {-2e-60, 1e-60, 3e-60, 5e-60})), {-2e-60, 1e-60, 3e-60, 5e-60},
                kSimpleRel);
}

TEST_CASE("quartic: random roots are found", "[quartic]") {
    std::mt19937_64 rng(0x9a871c);
    std::uniform_real_distribution<double> u(-10.0, 10.0);
    int four = 0, two = 0;
    for (int i = 0; i < 5000; ++i) {
        CAPTURE(i);
        double lead = (i % 2 == 0 ? 1.0 : -1.0) * std::exp2(u(rng));
        std::vector<double> real{u(rng), u(rng)};
        std::vector<std::pair<double, double>> pairs;
        if (i % 3 == 0) {
            // A complex pair re ± i·im with im >= 0.1: x² - 2re·x + re² + im².
            double re = u(rng), im = 0.1 + std::abs(u(rng));
            pairs.push_back({-2.0 * re, re * re + im * im});
        } else {
            real.push_back(u(rng));
            real.push_back(u(rng));
        }
        std::sort(real.begin(), real.end());
        bool separated = true;
        for (size_t k = 1; k < real.size(); ++k) separated &= real[k] - real[k - 1] > 1e-2;
        if (!separated) continue;
        double scale = 1.0;
        for (double r : real) scale = std::max(scale, std::abs(r));
        RealRoots got = quartic(expand(lead, real, pairs));
        REQUIRE(got.count == static_cast<int>(real.size()));
        for (size_t k = 0; k < real.size(); ++k) {
            CAPTURE(k, real[k]);
            CHECK_THAT(got.x[k], WithinAbs(real[k], kRandomRel * scale));
        }
        (real.size() == 4 ? four : two) += 1;
    }
    CHECK(four > 1000);  // guard: both kinds were tried often
    CHECK(two > 1000);
}

TEST_CASE("quartic: random coefficients give an even count of true roots", "[quartic]") {
    // The promise is relative to the size of the largest root (see kQuarticDoubleRel): every
    // root returned is a root up to rounding at that size, and the count is always even.
    std::mt19937_64 rng(0x40a7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int found = 0;
    for (int i = 0; i < 20000; ++i) {
        CAPTURE(i);
        std::vector<double> c;
        for (int k = 0; k < 5; ++k) c.push_back(u(rng) * std::exp2(8.0 * u(rng)));
        RealRoots r = quartic(c);
        CHECK(r.count % 2 == 0);
        found += r.count;
        double scale = 0.0;
        for (int k = 1; k < 5; ++k)
            scale = std::max(scale, std::pow(std::abs(c[static_cast<size_t>(k)] / c[0]), 1.0 / k));
        for (int k = 0; k < r.count; ++k) {
            double x = r.x[static_cast<size_t>(k)];
            if (k > 0) CHECK(r.x[static_cast<size_t>(k - 1)] <= x);
            double p = 0.0, terms = 0.0;
            for (size_t j = 0; j < 5; ++j) {
                p = p * x + c[j];
                terms = terms * scale + std::abs(c[j]);
            }
            CHECK(std::abs(p) <= 1e-12 * terms);
        }
    }
    CHECK(found > 20000);  // guard: most of them have real roots
}

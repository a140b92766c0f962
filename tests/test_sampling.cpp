// The supersampling pattern: centred grids for square counts, an evenly spread golden-ratio
// lattice for the rest; always the count asked for, inside the pixel, and the same every time.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/limits.h"
#include "render/sampling.h"

using namespace strahl;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double kExact = 1e-15;  // grid centres are (i + 0.5)/k, a division or two
// No two of n samples are closer than this / sqrt(n) (an n-point grid has 1 / sqrt(n)).
constexpr double kMinSpacing = 0.5;

bool in_unit_square(const Vec2& p) {
    return p.x >= 0.0 && p.x < 1.0 && p.y >= 0.0 && p.y < 1.0;
}

double min_distance(const std::vector<Vec2>& s) {
    double best = kInfinity;
    for (size_t i = 0; i < s.size(); ++i)
        for (size_t j = i + 1; j < s.size(); ++j) best = std::min(best, glm::length(s[i] - s[j]));
    return best;
}

/// Samples in each quadrant of the pixel: [x < 1/2, x >= 1/2] × [y < 1/2, y >= 1/2].
std::array<int, 4> quadrant_counts(const std::vector<Vec2>& s) {
    std::array<int, 4> q{};
    for (const Vec2& p : s) ++q[(p.x >= 0.5 ? 1u : 0u) + (p.y >= 0.5 ? 2u : 0u)];
    return q;
}

bool is_square(int n) {
    int k = static_cast<int>(std::lround(std::sqrt(static_cast<double>(n))));
    return k * k == n;
}

}  // namespace

TEST_CASE("sampling: one sample is the pixel centre", "[sampling]") {
    std::vector<Vec2> s = pixel_samples(1);
    REQUIRE(s.size() == 1);
    CHECK(s[0] == Vec2{0.5, 0.5});
}

TEST_CASE("sampling: no samples for a count below one", "[sampling]") {
    CHECK(pixel_samples(0).empty());
    CHECK(pixel_samples(-3).empty());
}

TEST_CASE("sampling: square counts are the centres of a k-by-k grid", "[sampling]") {
    for (int k : {2, 3, 4, 7, 32}) {
        CAPTURE(k);
        std::vector<Vec2> s = pixel_samples(k * k);
        REQUIRE(s.size() == static_cast<size_t>(k * k));
        // One sample per cell, exactly at the cell's centre.
        std::vector<int> per_cell(static_cast<size_t>(k * k), 0);
        int outside = 0, off_centre = 0;
        for (const Vec2& p : s) {
            int i = static_cast<int>(std::floor(p.x * k));
            int j = static_cast<int>(std::floor(p.y * k));
            if (i < 0 || i >= k || j < 0 || j >= k) {
                ++outside;
                continue;
            }
            ++per_cell[static_cast<size_t>(j * k + i)];
            Vec2 centre{(i + 0.5) / k, (j + 0.5) / k};
            if (glm::length(p - centre) > kExact) ++off_centre;
        }
        CHECK(outside == 0);
        CHECK(off_centre == 0);
        CHECK(std::all_of(per_cell.begin(), per_cell.end(), [](int c) { return c == 1; }));
    }
    SECTION("four samples, spelled out") {
        std::vector<Vec2> s = pixel_samples(4);
        REQUIRE(s.size() == 4);
        CHECK(s[0] == Vec2{0.25, 0.25});
        CHECK(s[1] == Vec2{0.75, 0.25});
        CHECK(s[2] == Vec2{0.25, 0.75});
        CHECK(s[3] == Vec2{0.75, 0.75});
    }
}

TEST_CASE("sampling: other counts give that many well-spread samples", "[sampling]") {
    for (int n : {2, 3, 5, 8, 12}) {
        CAPTURE(n);
        std::vector<Vec2> s = pixel_samples(n);
        REQUIRE(s.size() == static_cast<size_t>(n));
        CHECK(std::all_of(s.begin(), s.end(), in_unit_square));
        CHECK(min_distance(s) >= kMinSpacing / std::sqrt(n));
        // The same points every time: renders are reproducible.
        CHECK(pixel_samples(n) == s);
        if (n >= 8) {
            for (int c : quadrant_counts(s)) CHECK(c >= n / 4);
        }
    }
}

TEST_CASE("sampling: every count up to the limit is inside the pixel and spread", "[sampling]") {
    // A low-discrepancy sequence leaves each quadrant at most about log2(n)/2 samples away
    // from n/4; plain random points would be sqrt(n)/4 away.
    int bad_count = 0, outside = 0, crowded = 0, lopsided = 0;
    for (int n = 1; n <= limits::kMaxSamples; ++n) {
        std::vector<Vec2> s = pixel_samples(n);
        if (s.size() != static_cast<size_t>(n)) ++bad_count;
        if (!std::all_of(s.begin(), s.end(), in_unit_square)) ++outside;
        if (n <= 256 && n > 1 && min_distance(s) < kMinSpacing / std::sqrt(n)) ++crowded;
        if (n >= 8 && !is_square(n)) {
            for (int c : quadrant_counts(s))
                if (std::abs(c - n / 4.0) > std::log2(n) / 2.0) ++lopsided;
        }
    }
    CHECK(bad_count == 0);
    CHECK(outside == 0);
    CHECK(crowded == 0);
    CHECK(lopsided == 0);
}

TEST_CASE("sampling: every pattern is centred on the pixel centre", "[sampling]") {
    // Otherwise an image at 2 or 3 samples would sit a quarter pixel off one at 1 or 4.
    for (int n = 1; n <= limits::kMaxSamples; ++n) {
        CAPTURE(n);
        Vec2 mean{0.0};
        for (const Vec2& p : pixel_samples(n)) mean += p;
        mean /= static_cast<double>(n);
        CHECK(mean.x == Approx(0.5).margin(1e-12));
        CHECK(mean.y == Approx(0.5).margin(1e-12));
    }
}

// Ray–torus intersection: the four crossings along the equatorial plane, the hole, tangents
// (double roots) as touches, normals against the implicit function's gradient, bounds, and
// random lines against a brute-force scan of the implicit function with bisection.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "geometry/shape.h"
#include "random_geometry.h"

using namespace strahl;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double kExact = 1e-12;    // answers that are exact up to a few roundings
constexpr double kRootRel = 1e-13;  // a root against the brute-force one, × (size + distance)
constexpr int kScanSteps = 20000;   // samples of the implicit function along a line
constexpr double kClearCos = 0.05;  // crossings steeper than this are judged by the scan

// An oblique torus away from the origin, so no test passes because of symmetry.
const Vec3 kAxis = glm::normalize(Vec3{1.0, 2.0, -2.0});
const Torus kTorus{Vec3{1.0, -2.0, 3.0}, kAxis, 2.0, 0.5};

CrossingList crossings_of(const Torus& t, const Ray& line) {
    CrossingList out;
    crossings(t, line, out);
    return out;
}

/// A unit vector across the axis.
Vec3 across(const Vec3& axis) {
    Vec3 other = std::abs(axis.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    return glm::normalize(glm::cross(axis, other));
}

/// (|p|² + R² - r²)² - 4R²·|p⊥|², p from the centre: negative inside.
double implicit(const Torus& t, const Vec3& world) {
    Vec3 p = world - t.center;
    double h = glm::dot(p, t.axis);
    Vec3 perp = p - h * t.axis;
    double k = glm::dot(p, p) + t.major * t.major - t.minor * t.minor;
    return k * k - 4.0 * t.major * t.major * glm::dot(perp, perp);
}

/// Its gradient: 4(|p|² + R² - r²)·p - 8R²·p⊥.
Vec3 gradient(const Torus& t, const Vec3& world) {
    Vec3 p = world - t.center;
    Vec3 perp = p - glm::dot(p, t.axis) * t.axis;
    double k = glm::dot(p, p) + t.major * t.major - t.minor * t.minor;
    return 4.0 * k * p - 8.0 * t.major * t.major * perp;
}

/// Distance to the surface, negative inside: from the tube's middle circle, less r.
double signed_distance(const Torus& t, const Vec3& world) {
    Vec3 p = world - t.center;
    double h = glm::dot(p, t.axis);
    double rho = glm::length(p - h * t.axis);
    return std::hypot(rho - t.major, h) - t.minor;
}

/// The point of the surface at angle u around the axis and v around the tube, and its normal.
void parametric(const Torus& t, double u, double v, Vec3& point, Vec3& normal) {
    Vec3 e1 = across(t.axis);
    Vec3 e2 = glm::cross(t.axis, e1);
    Vec3 radial = std::cos(u) * e1 + std::sin(u) * e2;
    normal = std::cos(v) * radial + std::sin(v) * t.axis;
    point = t.center + t.major * radial + t.minor * normal;
}

using strahl::testing::random_unit;
using strahl::testing::uniform;

Torus random_torus(std::mt19937_64& rng, double thinnest = 0.1) {
    double major = uniform(rng, 0.5, 2.0);
    double minor = major * uniform(rng, thinnest, 0.9);
    Vec3 c{uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2)};
    return Torus{c, random_unit(rng), major, minor};
}

/// The roots of the implicit function along the line by brute force: samples across the
/// bounding sphere, bisection in every interval where the sign changes. Returns false when the
/// samples cannot tell how many roots there are: the line passes the surface too closely
/// without a sign change, or crosses it too obliquely.
bool scan_roots(const Torus& tor, const Ray& line, std::vector<double>& roots) {
    roots.clear();
    const double len = glm::length(line.dir);
    const double t_mid = glm::dot(tor.center - line.origin, line.dir) / (len * len);
    const double outer = tor.major + tor.minor;
    Vec3 nearest = line.at(t_mid) - tor.center;
    double miss2 = outer * outer - glm::dot(nearest, nearest);
    if (miss2 < 0.0) return true;
    const double half = (std::sqrt(miss2) + 1e-3 * outer) / len;
    const double t0 = t_mid - half, dt = 2.0 * half / kScanSteps;
    std::vector<double> sd(static_cast<size_t>(kScanSteps) + 1);
    for (size_t i = 0; i < sd.size(); ++i)
        sd[i] = signed_distance(tor, line.at(t0 + static_cast<double>(i) * dt));
    auto changes = [&](size_t i) {
        return i + 1 < sd.size() && (sd[i] < 0.0) != (sd[i + 1] < 0.0);
    };
    // Between samples a step apart the signed distance lies above the straight line between
    // them less its bend, at most K·step²/8 with K the curvature bound 2/r + 10/R (r < 0.9R).
    const double step = dt * len;
    const double bend = (2.0 / tor.minor + 10.0 / tor.major) * step * step / 8.0;
    for (size_t i = 0; i + 1 < sd.size(); ++i) {
        if (!changes(i)) {
            // An end shared with a sign change is near that root; three roots within two steps
            // would make that crossing oblique, which is caught below.
            double a = i > 0 && changes(i - 1) ? kInfinity : std::abs(sd[i]);
            double b = changes(i + 1) ? kInfinity : std::abs(sd[i + 1]);
            if (std::min(a, b) <= std::min(step, bend)) return false;
            continue;
        }
        double a = t0 + static_cast<double>(i) * dt, b = a + dt;
        const bool a_inside = implicit(tor, line.at(a)) < 0.0;
        for (int k = 0; k < 200; ++k) {
            double m = 0.5 * (a + b);
            if (m <= a || m >= b) break;
            ((implicit(tor, line.at(m)) < 0.0) == a_inside ? a : b) = m;
        }
        double root = 0.5 * (a + b);
        Vec3 n = glm::normalize(gradient(tor, line.at(root)));
        if (std::abs(glm::dot(n, line.dir)) < kClearCos * len) return false;
        roots.push_back(root);
    }
    return true;
}

/// A line from `distance` away through the torus's bounding box; for odd `i` one close to the
/// equatorial plane, so it often passes through both sides of the ring.
Ray random_line(const Torus& tor, double distance, int i, std::mt19937_64& rng) {
    double reach = tor.major + tor.minor;
    Vec3 target =
        tor.center + reach * Vec3{uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)};
    Vec3 d = random_unit(rng);
    if (i % 2 == 1) {
        d -= glm::dot(d, tor.axis) * tor.axis;
        d = glm::normalize(d + 0.2 * uniform(rng, -1, 1) * tor.axis);
        target -= (glm::dot(target - tor.center, tor.axis) * uniform(rng, 0.8, 1.0)) * tor.axis;
    }
    return Ray{target - distance * d, uniform(rng, 0.1, 10.0) * d};
}

}  // namespace

TEST_CASE("torus: a solid named 'torus'", "[torus]") {
    CHECK(is_solid(Shape{kTorus}));
    CHECK(std::string(shape_name(Shape{kTorus})) == "torus");
}

TEST_CASE("torus: a line in the equatorial plane through the centre crosses four times",
          "[torus]") {
    // At centre ± (R + r) and centre ± (R - r): in, out through the hole, in, out.
    const double big = kTorus.major + kTorus.minor, small = kTorus.major - kTorus.minor;
    for (double speed : {1.0, 2.0, 1e-3, 1e3}) {
        CAPTURE(speed);
        Vec3 u = across(kTorus.axis);
        Ray line{kTorus.center - 10.0 * u, speed * u};
        CrossingList x = crossings_of(kTorus, line);
        REQUIRE(x.size() == 4);
        const double want[] = {10.0 - big, 10.0 - small, 10.0 + small, 10.0 + big};
        const CrossingKind kinds[] = {CrossingKind::enter, CrossingKind::exit, CrossingKind::enter,
                                      CrossingKind::exit};
        for (size_t k = 0; k < 4; ++k) {
            CAPTURE(k);
            CHECK_THAT(x[k].t * speed, WithinAbs(want[k], kExact * 10.0));
            CHECK(x[k].kind == kinds[k]);
            CHECK(x[k].part == Part::surface);
        }
        auto hit = first_hit(kTorus, line, Range::forward());
        REQUIRE(hit);
        CHECK(hit->t == x[0].t);
        // From the centre, the first hit is the inner side of the tube.
        auto inner = first_hit(kTorus, Ray{kTorus.center, speed * u}, Range::forward());
        REQUIRE(inner);
        CHECK_THAT(inner->t * speed, WithinAbs(small, kExact * 10.0));
    }
}

TEST_CASE("torus: a ray through the hole misses", "[torus]") {
    Ray along_axis{kTorus.center - 5.0 * kTorus.axis, kTorus.axis};
    CHECK_FALSE(first_hit(kTorus, along_axis, Range::universe()));
    CHECK(crossings_of(kTorus, along_axis).empty());
    // Obliquely through the hole, within the inner radius everywhere it passes the ring.
    Vec3 u = across(kTorus.axis);
    Ray oblique{kTorus.center - 5.0 * kTorus.axis - 0.5 * u, 10.0 * kTorus.axis + u};
    CHECK(crossings_of(kTorus, oblique).empty());
    SECTION("parallel to the axis through the middle of the tube: in at h = -r, out at +r") {
        Ray through_tube{kTorus.center + kTorus.major * u - 5.0 * kTorus.axis, kTorus.axis};
        CrossingList x = crossings_of(kTorus, through_tube);
        REQUIRE(x.size() == 2);
        CHECK_THAT(x[0].t, WithinAbs(5.0 - kTorus.minor, kExact * 10.0));
        CHECK_THAT(x[1].t, WithinAbs(5.0 + kTorus.minor, kExact * 10.0));
    }
}

TEST_CASE("torus: tangent lines are touches and no hits", "[torus]") {
    Vec3 u = across(kTorus.axis);
    SECTION("across the top of the tube: a double root on each side") {
        Ray line{kTorus.center + kTorus.minor * kTorus.axis - 5.0 * u, u};
        CHECK_FALSE(first_hit(kTorus, line, Range::universe()));
        CrossingList x = crossings_of(kTorus, line);
        REQUIRE(x.size() == 2);
        CHECK(x[0].kind == CrossingKind::touch);
        CHECK(x[1].kind == CrossingKind::touch);
        CHECK_THAT(x[0].t, WithinAbs(5.0 - kTorus.major, 1e-6));
        CHECK_THAT(x[1].t, WithinAbs(5.0 + kTorus.major, 1e-6));
    }
    SECTION("along the outer equator's tangent: one touch") {
        Vec3 v = glm::cross(kTorus.axis, u);
        Ray line{kTorus.center + (kTorus.major + kTorus.minor) * u - 5.0 * v, v};
        CHECK_FALSE(first_hit(kTorus, line, Range::universe()));
        CrossingList x = crossings_of(kTorus, line);
        REQUIRE(x.size() == 1);
        CHECK(x[0].kind == CrossingKind::touch);
        CHECK_THAT(x[0].t, WithinAbs(5.0, 1e-6));
    }
    SECTION("along the inner equator's tangent: inside, touching the hole, inside again") {
        Vec3 v = glm::cross(kTorus.axis, u);
        Ray line{kTorus.center + (kTorus.major - kTorus.minor) * u - 5.0 * v, v};
        CrossingList x = crossings_of(kTorus, line);
        REQUIRE(x.size() == 3);
        CHECK(x[0].kind == CrossingKind::enter);
        CHECK(x[1].kind == CrossingKind::touch);
        CHECK(x[2].kind == CrossingKind::exit);
        CHECK_THAT(x[1].t, WithinAbs(5.0, 1e-6));
        auto hit = first_hit(kTorus, line, Range{x[0].t, kInfinity});
        REQUIRE(hit);
        CHECK(hit->t == x[2].t);  // the touch is not a hit
    }
}

TEST_CASE("torus: the range is an open interval", "[torus]") {
    Vec3 u = across(kTorus.axis);
    Ray line{kTorus.center - 10.0 * u, u};
    CrossingList x = crossings_of(kTorus, line);
    REQUIRE(x.size() == 4);
    CHECK_FALSE(first_hit(kTorus, line, Range{x[0].t, x[1].t}));
    auto second = first_hit(kTorus, line, Range{x[0].t, x[2].t + 1.0});
    REQUIRE(second);
    CHECK(second->t == x[1].t);
    auto third = first_hit(kTorus, line, Range{x[1].t, kInfinity});
    REQUIRE(third);
    CHECK(third->t == x[2].t);
    CHECK_FALSE(first_hit(kTorus, line, Range{0.0, x[0].t}));
    CHECK_FALSE(first_hit(kTorus, line, Range{x[3].t, kInfinity}));
}

TEST_CASE("torus: surface_at gives the gradient's direction on the surface", "[torus]") {
    std::mt19937_64 rng(0x70a5);
    for (int i = 0; i < 1000; ++i) {
        CAPTURE(i);
        double u = uniform(rng, 0.0, 2.0 * kPi), v = uniform(rng, 0.0, 2.0 * kPi);
        Vec3 p, n;
        parametric(kTorus, u, v, p, n);
        // A point a little off the surface, as a hit point with rounding would be.
        Vec3 off = p + 1e-9 * random_unit(rng);
        Vec3 point, normal;
        const OnSurface on = surface_at(kTorus, off, Part::surface);
        point = on.point, normal = on.normal;
        CHECK_THAT(glm::length(normal), WithinAbs(1.0, kExact));
        CHECK(glm::length(normal - n) < 1e-8);
        CHECK(glm::length(point - p) < 1e-8);
        CHECK(glm::length(normal - glm::normalize(gradient(kTorus, point))) < 1e-12);
        CHECK(std::abs(signed_distance(kTorus, point)) < kExact);
    }
}

TEST_CASE("torus: bounds contain the surface and are tight", "[torus]") {
    Bounds b = bounds(Shape{kTorus});
    Bounds sampled;
    int outside = 0;
    const int n = 400;
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            Vec3 p, normal;
            parametric(kTorus, 2.0 * kPi * i / n, 2.0 * kPi * j / n, p, normal);
            outside += glm::all(glm::lessThanEqual(b.lo - kExact, p)) &&
                               glm::all(glm::lessThanEqual(p, b.hi + kExact))
                           ? 0
                           : 1;
            sampled.expand(p);
        }
    }
    CHECK(outside == 0);
    for (int k = 0; k < 3; ++k) {
        CAPTURE(k);
        CHECK_THAT(b.lo[k], WithinAbs(sampled.lo[k], 1e-3));
        CHECK_THAT(b.hi[k], WithinAbs(sampled.hi[k], 1e-3));
    }
}

TEST_CASE("torus: crossings of random lines pair up and agree with first_hit", "[torus]") {
    // Why: volume mode sums enter-exit spans, so the crossings must alternate, starting with an
    // entry, and the spans must be inside the solid.
    std::mt19937_64 rng(0x70a6);
    int fours = 0, touches = 0;
    for (int i = 0; i < 20000; ++i) {
        CAPTURE(i);
        Torus tor = random_torus(rng);
        Ray line = random_line(tor, 6.0, i, rng);
        CrossingList x = crossings_of(tor, line);
        REQUIRE(x.size() <= 4);
        bool inside = false;
        std::vector<const Crossing*> sides;
        for (size_t k = 0; k < x.size(); ++k) {
            if (k > 0) CHECK(x[k - 1].t <= x[k].t);
            if (x[k].kind == CrossingKind::touch) {
                ++touches;
                continue;
            }
            CHECK(x[k].kind == (inside ? CrossingKind::exit : CrossingKind::enter));
            inside = !inside;
            sides.push_back(&x[k]);
        }
        CHECK_FALSE(inside);
        fours += sides.size() == 4 ? 1 : 0;
        // Inside in the middle of each span, outside in the middle of each gap.
        for (size_t k = 0; k + 1 < sides.size(); ++k) {
            double mid = 0.5 * (sides[k]->t + sides[k + 1]->t);
            double len = (sides[k + 1]->t - sides[k]->t) * glm::length(line.dir);
            if (len < 1e-6) continue;
            CHECK((implicit(tor, line.at(mid)) < 0.0) == (k % 2 == 0));
        }
        // first_hit is the first non-touch crossing inside the range, for several ranges.
        for (double lo : {-kInfinity, 0.0, uniform(rng, 0.0, 2.0)}) {
            Range range{lo, kInfinity};
            const Crossing* want = nullptr;
            for (const Crossing* c : sides)
                if (!want && range.surrounds(c->t)) want = c;
            auto hit = first_hit(tor, line, range);
            REQUIRE(hit.has_value() == (want != nullptr));
            if (hit) CHECK(hit->t == want->t);
        }
    }
    CHECK(fours > 2000);  // guard: lines through both sides of the ring are common
}

TEST_CASE("torus: roots agree with a brute-force scan of the implicit function", "[torus]") {
    std::mt19937_64 rng(0x70a7);
    int compared = 0, with_roots = 0;
    std::vector<double> want;
    for (int i = 0; i < 3000; ++i) {
        CAPTURE(i);
        // Thin tori too: a tube 1/50 of the ring's radius.
        Torus tor = random_torus(rng, i % 3 == 0 ? 0.02 : 0.1);
        // Some lines start far away, where the quartic's coefficients would be huge.
        double distance = i % 4 == 0 ? 1e3 : 6.0;
        Ray line = random_line(tor, distance, i, rng);
        if (!scan_roots(tor, line, want)) continue;
        ++compared;
        with_roots += want.empty() ? 0 : 1;
        CrossingList x = crossings_of(tor, line);
        REQUIRE(x.size() == want.size());
        // The origin's rounding grows with its distance; the roots are otherwise exact to ~1e-14.
        double tol = kRootRel * (tor.major + tor.minor + distance) / glm::length(line.dir);
        for (size_t k = 0; k < x.size(); ++k) {
            CAPTURE(k);
            CHECK(x[k].kind != CrossingKind::touch);
            CHECK_THAT(x[k].t, WithinAbs(want[k], tol));
        }
    }
    CHECK(compared > 2500);  // guard: few lines are too near a tangent to judge
    CHECK(with_roots > 1500);
}

TEST_CASE("torus: a line from a million units away is still precise", "[torus]") {
    // The quartic is formed from the line's point nearest the centre, so its roots are about
    // the torus's size and keep their digits.
    const double far = 1e6;
    Vec3 u = across(kTorus.axis);
    Ray line{kTorus.center - far * u, u};
    CrossingList x = crossings_of(kTorus, line);
    REQUIRE(x.size() == 4);
    CHECK_THAT(x[1].t - x[0].t, WithinAbs(2.0 * kTorus.minor, 1e-9));
    CHECK_THAT(x[2].t - x[1].t, WithinAbs(2.0 * (kTorus.major - kTorus.minor), 1e-9));
    CHECK_THAT(x[0].t, WithinAbs(far - kTorus.major - kTorus.minor, 1e-9));
}

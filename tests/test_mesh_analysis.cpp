// Mesh analysis: welding, edge topology (open, non-manifold and inconsistent edges, shells),
// divergence volumes and centroids of the generated meshes against their exact or analytic
// values.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/diag.h"
#include "encode_mesh.h"
#include "generate_mesh.h"
#include "mesh/mesh_analysis.h"
#include "mesh/read_mesh.h"
#include "mesh/weld.h"

using namespace strahl;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

constexpr double kExact = 1e-12;  // volumes that are exact up to a few roundings

/// `b`'s triangles appended to `a`'s, renumbered.
Mesh combined(Mesh a, const Mesh& b) {
    auto offset = static_cast<std::int32_t>(a.positions.size());
    a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
    for (auto t : b.triangles) a.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    return a;
}

/// The mesh as an STL file would give it back: three vertices of its own per triangle.
Mesh unshared(const Mesh& m) {
    return read_mesh_from_bytes(encode_stl_ascii(m), "unshared.stl");
}

/// Twice the signed area of a closed polygon in the xy plane (the shoelace formula).
double double_area(const std::vector<Vec3>& poly) {
    double sum = 0.0;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec3& a = poly[i];
        const Vec3& b = poly[(i + 1) % poly.size()];
        sum += a.x * b.y - b.x * a.y;
    }
    return sum;
}

Vec3 star_point(int k, int points, double outer, double inner, double turn) {
    double angle = k * kPi / points + turn;
    double r = k % 2 == 0 ? outer : inner;
    return Vec3{r * std::cos(angle), r * std::sin(angle), 0.0};
}

/// The twisted solid's volume by the prismatoid formula, computed here independently: every
/// slice has the star (area A) at both ends, and its middle cross-section runs through the
/// midpoints of the slice's side edges, the verticals and the diagonals alike.
double twisted_solid_volume(int points, double outer, double inner, double height, double twist,
                            int layers) {
    double turn = twist / layers;
    std::vector<Vec3> star, middle;
    for (int k = 0; k < 2 * points; ++k) {
        Vec3 a = star_point(k, points, outer, inner, 0.0);
        star.push_back(a);
        middle.push_back(0.5 * (a + star_point(k, points, outer, inner, turn)));
        middle.push_back(0.5 * (a + star_point(k + 1, points, outer, inner, turn)));
    }
    double area = 0.5 * double_area(star), mid = 0.5 * double_area(middle);
    return height / 6.0 * (2.0 * area + 4.0 * mid);
}

}  // namespace

// ---- Welding.

TEST_CASE("mesh analysis: welding an STL cube leaves its 8 corners", "[mesh]") {
    Mesh cube = unshared(make_cube_mesh(Vec3{0.0}, Vec3{1.0}));
    REQUIRE(cube.positions.size() == 36);
    MeshTopology before = analyse_topology(cube);  // welds a copy for itself
    CHECK(before.vertices == 8);
    CHECK(before.welded == 28);
    CHECK(weld_vertices(cube) == 28);
    CHECK(cube.positions.size() == 8);
    CHECK(weld_vertices(cube) == 0);
    MeshTopology t = analyse_topology(cube);
    CHECK(t.vertices == 8);
    CHECK(t.welded == 0);
    CHECK(t.triangles == 12);
    CHECK(t.edges == 18);
    CHECK(t.open_edges == 0);
    CHECK(t.non_manifold_edges == 0);
    CHECK(t.inconsistent_edges == 0);
    CHECK(t.degenerate_triangles == 0);
    CHECK(t.shells == 1);
    CHECK(t.closed);
    CHECK(t.watertight());
    CHECK_THAT(divergence_volume(cube), WithinAbs(1.0, kExact));
}

TEST_CASE("mesh analysis: welding joins 0 and -0, keeps normals and near misses apart", "[mesh]") {
    Mesh m;
    m.positions = {Vec3{0.0, 1.0, 2.0}, Vec3{-0.0, 1.0, 2.0}, Vec3{0.0, 1.0, 2.0 + 1e-15},
                   Vec3{0.0, 1.0, 2.0}};
    m.normals = {Vec3{1.0, 0.0, 0.0}, Vec3{2.0, 0.0, 0.0}, Vec3{3.0, 0.0, 0.0},
                 Vec3{4.0, 0.0, 0.0}};
    m.triangles = {{0, 1, 2}, {3, 2, 1}};
    CHECK(weld_vertices(m) == 2);
    REQUIRE(m.positions.size() == 2);
    CHECK(m.normals == std::vector<Vec3>{Vec3{1.0, 0.0, 0.0}, Vec3{3.0, 0.0, 0.0}});
    CHECK(m.triangles[0] == std::array<std::int32_t, 3>{0, 0, 1});
    CHECK(m.triangles[1] == std::array<std::int32_t, 3>{0, 1, 0});
}

// ---- Topology.

TEST_CASE("mesh analysis: an open box has the four edges of its missing face open", "[mesh]") {
    Mesh box = make_cube_mesh(Vec3{0.0}, Vec3{1.0});
    box.triangles.erase(box.triangles.begin(), box.triangles.begin() + 2);  // the bottom
    MeshTopology t = analyse_topology(unshared(box));
    CHECK(t.open_edges == 4);
    CHECK(t.edges == 17);
    CHECK(t.shells == 1);
    CHECK_FALSE(t.closed);
    CHECK(t.consistent);
}

TEST_CASE("mesh analysis: a cube with one flipped triangle is inconsistent", "[mesh]") {
    Mesh cube = make_cube_mesh(Vec3{0.0}, Vec3{1.0});
    std::swap(cube.triangles[5][1], cube.triangles[5][2]);
    MeshTopology t = analyse_topology(unshared(cube));
    CHECK(t.inconsistent_edges == 3);
    CHECK_FALSE(t.consistent);
    CHECK(t.closed);
    CHECK_FALSE(t.watertight());
    CHECK(t.open_edges == 0);
}

TEST_CASE("mesh analysis: two overlapping cubes are two closed shells of volume 2", "[mesh]") {
    Mesh two = combined(make_cube_mesh(Vec3{0.0}, Vec3{1.0}), make_cube_mesh(Vec3{0.5}, Vec3{1.5}));
    Mesh stl = unshared(two);
    MeshTopology t = analyse_topology(stl);
    CHECK(t.shells == 2);
    CHECK(t.closed);
    CHECK(t.consistent);
    CHECK(t.vertices == 16);
    CHECK_THAT(divergence_volume(stl), WithinAbs(2.0, kExact));
    CHECK(t.bounds.lo == Vec3{0.0});
    CHECK(t.bounds.hi == Vec3{1.5});
}

TEST_CASE("mesh analysis: cubes sharing an edge make it non-manifold", "[mesh]") {
    Mesh two = combined(make_cube_mesh(Vec3{0.0}, Vec3{1.0}),
                        make_cube_mesh(Vec3{1.0, 1.0, 0.0}, Vec3{2.0, 2.0, 1.0}));
    MeshTopology t = analyse_topology(unshared(two));
    CHECK(t.vertices == 14);
    CHECK(t.non_manifold_edges == 1);
    CHECK(t.open_edges == 0);
    CHECK_FALSE(t.closed);
    CHECK(t.shells == 1);  // joined through the shared edge
}

TEST_CASE("mesh analysis: degenerate triangles are counted", "[mesh]") {
    Mesh m = make_cube_mesh(Vec3{0.0}, Vec3{1.0});
    m.positions.push_back(Vec3{0.5, 0.0, 0.0});  // on the edge from vertex 0 to vertex 1
    m.triangles.push_back({0, 8, 1});            // collinear: zero area, but three edges
    m.triangles.push_back({2, 2, 3});            // a repeated corner: no edges at all
    MeshTopology t = analyse_topology(m);
    CHECK(t.degenerate_triangles == 2);
    CHECK(t.open_edges == 2);          // 0–8 and 8–1
    CHECK(t.non_manifold_edges == 1);  // 0–1, now used three times
}

TEST_CASE("mesh analysis: an empty mesh is not closed", "[mesh]") {
    MeshTopology t = analyse_topology(Mesh{});
    CHECK(t.triangles == 0);
    CHECK(t.shells == 0);
    CHECK_FALSE(t.closed);
    CHECK(t.bounds.empty());
    CHECK(divergence_volume(Mesh{}) == 0.0);
    CHECK_FALSE(divergence_centroid(Mesh{}).has_value());
}

// ---- Generated meshes and their volumes.

TEST_CASE("mesh analysis: icospheres approach the sphere's volume from below", "[mesh]") {
    const double radius = 1.7;
    const double sphere = 4.0 / 3.0 * kPi * radius * radius * radius;
    double previous = 0.0;
    for (int s = 0; s <= 6; ++s) {
        Mesh m = make_icosphere(s, radius);
        INFO("subdivisions " << s);
        CHECK(m.triangles.size() == static_cast<std::size_t>(20 * std::pow(4, s)));
        MeshTopology t = analyse_topology(m);
        CHECK(t.watertight());
        CHECK(t.shells == 1);
        CHECK(t.welded == 0);
        CHECK(t.vertices == m.triangles.size() / 2 + 2);  // Euler: V − E + F = 2
        double v = divergence_volume(m);
        CHECK(v < sphere);
        CHECK(v > previous);
        previous = v;
        for (const Vec3& p : m.positions) REQUIRE_THAT(glm::length(p), WithinRel(radius, 1e-14));
    }
    CHECK(make_icosphere(4, 1.0).triangles.size() == 5120);
    CHECK(make_icosphere(6, 1.0).triangles.size() == 81920);
    // The deficit shrinks by about 4 per level, like the squared edge length.
    CHECK_THAT(previous, WithinRel(sphere, 1e-3));
    auto centroid = divergence_centroid(make_icosphere(3, radius));
    REQUIRE(centroid);
    CHECK(glm::length(*centroid) < 1e-12);
}

TEST_CASE("mesh analysis: torus meshes have their exact polyhedral volume", "[mesh]") {
    const double major = 3.0, minor = 1.2;
    const double torus = 2.0 * kPi * kPi * major * minor * minor;
    for (auto [segments, sides] : {std::pair{3, 3}, {12, 8}, {48, 24}, {400, 200}}) {
        INFO(segments << " x " << sides);
        Mesh m = make_torus_mesh(major, minor, segments, sides);
        CHECK(m.triangles.size() == static_cast<std::size_t>(2 * segments * sides));
        MeshTopology t = analyse_topology(m);
        CHECK(t.watertight());
        CHECK(t.shells == 1);
        double exact = segments * std::sin(2.0 * kPi / segments) * (sides / 2.0) *
                       std::sin(2.0 * kPi / sides) * major * minor * minor;
        double v = divergence_volume(m);
        CHECK_THAT(v, WithinRel(exact, kExact));
        CHECK(v < torus);
    }
    CHECK_THAT(divergence_volume(make_torus_mesh(major, minor, 400, 200)), WithinRel(torus, 1e-3));
}

TEST_CASE("mesh analysis: the twisted star is a closed non-convex solid of known volume",
          "[mesh]") {
    const int points = 5, layers = 16;
    const double outer = 2.0, inner = 0.8, height = 3.0, twist = 1.2;
    const double area = points * outer * inner * std::sin(kPi / points);
    Mesh m = make_twisted_solid(points, outer, inner, height, twist, layers);
    MeshTopology t = analyse_topology(m);
    CHECK(t.watertight());
    CHECK(t.shells == 1);
    CHECK(t.degenerate_triangles == 0);
    CHECK(m.triangles.size() == static_cast<std::size_t>(4 * points * (layers + 1)));
    CHECK_THAT(
        divergence_volume(m),
        WithinRel(twisted_solid_volume(points, outer, inner, height, twist, layers), kExact));
    // Welded after a trip through STL, it is the same solid.
    Mesh stl = read_mesh_from_bytes(encode_stl_binary(m), "star.stl");
    MeshTopology ts = analyse_topology(stl);
    CHECK(ts.vertices == m.positions.size());
    CHECK(ts.watertight());

    // Not convex: the midpoint of two neighbouring tips lies outside the star.
    Vec3 tip0 = star_point(0, points, outer, inner, 0.0);
    Vec3 tip1 = star_point(2, points, outer, inner, 0.0);
    CHECK(glm::length(0.5 * (tip0 + tip1)) > inner);

    // Untwisted it is a prism; twisted, it approaches the prism's volume as the layers grow.
    CHECK_THAT(divergence_volume(make_twisted_solid(points, outer, inner, height, 0.0, 3)),
               WithinRel(area * height, kExact));
    double coarse = divergence_volume(make_twisted_solid(points, outer, inner, height, twist, 8));
    double fine = divergence_volume(make_twisted_solid(points, outer, inner, height, twist, 4096));
    CHECK(std::abs(fine - area * height) < std::abs(coarse - area * height));
    // The side quads fold along their diagonals by about the turn per layer, so the volume
    // converges like 1/layers (1.7e-3 at 256 layers).
    CHECK_THAT(fine, WithinRel(area * height, 2e-4));

    // By symmetry the centroid is on the axis, half-way up.
    auto c = divergence_centroid(m);
    REQUIRE(c);
    CHECK_THAT(c->x, WithinAbs(0.0, kExact));
    CHECK_THAT(c->y, WithinAbs(0.0, kExact));
    CHECK_THAT(c->z, WithinRel(0.5 * height, kExact));
}

TEST_CASE("mesh analysis: volume and centroid keep their digits far from the origin", "[mesh]") {
    Vec3 lo{1e7, -2e7, 3e7};
    Mesh cube = make_cube_mesh(lo, lo + Vec3{1.0, 2.0, 0.5});
    CHECK_THAT(divergence_volume(cube), WithinRel(1.0, 1e-12));
    auto c = divergence_centroid(cube);
    REQUIRE(c);
    CHECK(glm::length(*c - (lo + Vec3{0.5, 1.0, 0.25})) < 1e-8);  // a few ulps of 3e7
    // Inside out, the volume is negative.
    for (auto& t : cube.triangles) std::swap(t[1], t[2]);
    CHECK_THAT(divergence_volume(cube), WithinRel(-1.0, 1e-12));
}

TEST_CASE("mesh analysis: generators refuse bad parameters", "[mesh]") {
    CHECK_THROWS_AS(make_icosphere(11, 1.0), InputError);
    CHECK_THROWS_AS(make_icosphere(2, 0.0), InputError);
    CHECK_THROWS_AS(make_cube_mesh(Vec3{1.0}, Vec3{0.0}), InputError);
    CHECK_THROWS_AS(make_torus_mesh(1.0, 2.0, 8, 8), InputError);
    CHECK_THROWS_AS(make_torus_mesh(2.0, 1.0, 2, 8), InputError);
    CHECK_THROWS_AS(make_twisted_solid(5, 2.0, 1.0, 1.0, 10.0, 2), InputError);
}

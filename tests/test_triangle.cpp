// Ray–triangle intersection (watertight, Woop–Benthin–Wald): hits from both sides, crossings
// by side, edge-on rays, shading normals, and closed meshes (a cube, an icosphere) that rays
// aimed exactly at shared edges and vertices must not leak through.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "accel/bvh_traversal.h"
#include "geometry/shape.h"
#include "simd_limit.h"

using namespace strahl;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double kExact = 1e-12;    // answers that are exact up to a few roundings
constexpr double kSameT = 1e-9;     // crossings of one mesh this close in t are one event
constexpr double kChordMin = 1e-7;  // a mesh chord shorter than this is a graze, not a chord

// Right triangle in the plane z = 0, counter-clockwise seen from +z: the normal is +z.
const Triangle kTri{Vec3{0.0}, Vec3{2.0, 0.0, 0.0}, Vec3{0.0, 2.0, 0.0}};

CrossingList crossings_of(const Triangle& tri, const Ray& line) {
    CrossingList out;
    crossings(tri, line, out);
    return out;
}

double distance(const Vec3& a, const Vec3& b) {
    return glm::length(a - b);
}

Vec3 face_normal(const Triangle& t) {
    return glm::normalize(glm::cross(t.v1 - t.v0, t.v2 - t.v0));
}

// ---- Closed meshes with outward, counter-clockwise winding.

struct Mesh {
    std::vector<Vec3> vertices;
    std::vector<std::array<int, 3>> faces;

    Triangle triangle(size_t f) const {
        const auto& i = faces[f];
        return Triangle{vertices[static_cast<size_t>(i[0])], vertices[static_cast<size_t>(i[1])],
                        vertices[static_cast<size_t>(i[2])]};
    }
    /// The same triangles as one TriangleMesh shape, with its own BVH.
    TriangleMesh shape() const {
        std::vector<std::array<Vec3, 3>> corners;
        for (size_t f = 0; f < faces.size(); ++f) {
            Triangle t = triangle(f);
            corners.push_back({t.v0, t.v1, t.v2});
        }
        return make_triangle_mesh(corners, {});
    }
    /// Every edge once, as a pair of vertex indices (smaller first).
    std::vector<std::pair<int, int>> edges() const {
        std::vector<std::pair<int, int>> e;
        for (const auto& f : faces)
            for (int k = 0; k < 3; ++k)
                e.emplace_back(
                    std::min(f[static_cast<size_t>(k)], f[static_cast<size_t>((k + 1) % 3)]),
                    std::max(f[static_cast<size_t>(k)], f[static_cast<size_t>((k + 1) % 3)]));
        std::sort(e.begin(), e.end());
        e.erase(std::unique(e.begin(), e.end()), e.end());
        return e;
    }
};

/// The unit cube [0, 1]³ as 12 triangles, two per face, outward counter-clockwise.
Mesh unit_cube() {
    Mesh m;
    for (int i = 0; i < 8; ++i) m.vertices.push_back(Vec3{i & 1, (i >> 1) & 1, (i >> 2) & 1});
    // Vertex index = x + 2y + 4z. Each face as a quad, counter-clockwise seen from outside.
    const int quads[6][4] = {
        {0, 2, 3, 1},  // z = 0, normal -z
        {4, 5, 7, 6},  // z = 1, normal +z
        {0, 1, 5, 4},  // y = 0, normal -y
        {2, 6, 7, 3},  // y = 1, normal +y
        {0, 4, 6, 2},  // x = 0, normal -x
        {1, 3, 7, 5},  // x = 1, normal +x
    };
    for (const auto& q : quads) {
        m.faces.push_back({q[0], q[1], q[2]});
        m.faces.push_back({q[0], q[2], q[3]});
    }
    return m;
}

/// An icosahedron subdivided `levels` times, vertices on the unit sphere. Shared vertices are
/// made once and reused, so neighbouring triangles have bit-identical corners.
Mesh icosphere(int levels) {
    const double phi = 0.5 * (1.0 + std::sqrt(5.0));
    Mesh m;
    for (double s1 : {-1.0, 1.0})
        for (double s2 : {-1.0, 1.0}) {
            m.vertices.push_back(glm::normalize(Vec3{0.0, s1, s2 * phi}));
            m.vertices.push_back(glm::normalize(Vec3{s1, s2 * phi, 0.0}));
            m.vertices.push_back(glm::normalize(Vec3{s2 * phi, 0.0, s1}));
        }
    // The 20 faces: every triple of mutually nearest vertices (edge length 2/|(1, phi)|).
    const double edge2 = 4.0 / (1.0 + phi * phi);
    auto adjacent = [&](int a, int b) {
        Vec3 d = m.vertices[static_cast<size_t>(a)] - m.vertices[static_cast<size_t>(b)];
        return std::abs(glm::dot(d, d) - edge2) < 1e-9;
    };
    for (int a = 0; a < 12; ++a)
        for (int b = a + 1; b < 12; ++b)
            for (int c = b + 1; c < 12; ++c)
                if (adjacent(a, b) && adjacent(b, c) && adjacent(a, c)) {
                    const Vec3& va = m.vertices[static_cast<size_t>(a)];
                    const Vec3& vb = m.vertices[static_cast<size_t>(b)];
                    const Vec3& vc = m.vertices[static_cast<size_t>(c)];
                    // Outward: the right-hand normal points away from the centre.
                    if (glm::dot(glm::cross(vb - va, vc - va), va) > 0.0)
                        m.faces.push_back({a, b, c});
                    else
                        m.faces.push_back({a, c, b});
                }
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<int, int>, int> midpoints;
        auto midpoint = [&](int a, int b) {
            auto key = std::make_pair(std::min(a, b), std::max(a, b));
            auto it = midpoints.find(key);
            if (it != midpoints.end()) return it->second;
            m.vertices.push_back(glm::normalize(m.vertices[static_cast<size_t>(key.first)] +
                                                m.vertices[static_cast<size_t>(key.second)]));
            int index = static_cast<int>(m.vertices.size()) - 1;
            midpoints.emplace(key, index);
            return index;
        };
        std::vector<std::array<int, 3>> finer;
        for (const auto& f : m.faces) {
            int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
            finer.push_back({f[0], ab, ca});
            finer.push_back({ab, f[1], bc});
            finer.push_back({ca, bc, f[2]});
            finer.push_back({ab, bc, ca});
        }
        m.faces = std::move(finer);
    }
    return m;
}

CrossingList mesh_crossings(const Mesh& m, const Ray& line) {
    CrossingList out;
    for (size_t f = 0; f < m.faces.size(); ++f) crossings(m.triangle(f), line, out);
    std::sort(out.begin(), out.end(),
              [](const Crossing& a, const Crossing& b) { return a.t < b.t; });
    return out;
}

/// The mesh's crossings with coincident ones merged: crossings within kSameT of each other
/// are one event, which enters if all of them enter, exits if all exit, and is a touch (the
/// line stays on the side it was) if both kinds are among them.
CrossingList merged(const CrossingList& raw) {
    CrossingList out;
    for (size_t i = 0; i < raw.size();) {
        size_t j = i;
        bool any_enter = false, any_exit = false;
        for (; j < raw.size() && raw[j].t - raw[i].t <= kSameT * (1.0 + std::abs(raw[i].t)); ++j) {
            any_enter |= raw[j].kind == CrossingKind::enter;
            any_exit |= raw[j].kind == CrossingKind::exit;
        }
        CrossingKind kind = any_enter && any_exit ? CrossingKind::touch
                            : any_enter           ? CrossingKind::enter
                                                  : CrossingKind::exit;
        out.push_back({raw[i].t, kind, Part::surface, -1});
        i = j;
    }
    return out;
}

/// The chord of the convex mesh along the line, clipped against every face plane
/// (Cyrus–Beck); empty when t_in > t_out.
std::pair<double, double> convex_chord(const Mesh& m, const Ray& line) {
    double t_in = -kInfinity, t_out = kInfinity;
    for (size_t f = 0; f < m.faces.size(); ++f) {
        Triangle t = m.triangle(f);
        Vec3 n = face_normal(t);
        double dn = glm::dot(line.dir, n);
        double dist = glm::dot(t.v0 - line.origin, n);
        if (dn < 0.0) t_in = std::max(t_in, dist / dn);
        if (dn > 0.0) t_out = std::min(t_out, dist / dn);
    }
    return {t_in, t_out};
}

struct MeshTally {
    int lines = 0, interior = 0, grazing = 0, unjudged = 0;
    int double_reports = 0;  // lines with more raw crossings than merged events
    int failures = 0;
    std::string first_failure;
};

/// Checks one line against the closed convex mesh: after merging coincident crossings, an
/// interior line enters once and exits once, where the face planes say; a grazing line
/// changes sides nowhere. Either way the enters and exits alternate and balance.
void check_line(const Mesh& m, const TriangleMesh& shape, const Ray& line, MeshTally& tally) {
    ++tally.lines;
    CrossingList raw = mesh_crossings(m, line);
    CrossingList ev = merged(raw);
    if (raw.size() > ev.size()) ++tally.double_reports;
    auto fail = [&](const char* what) {
        ++tally.failures;
        if (tally.first_failure.empty()) {
            std::ostringstream os;
            os.precision(17);
            os << what << ": line (" << line.origin.x << ", " << line.origin.y << ", "
               << line.origin.z << ") + t (" << line.dir.x << ", " << line.dir.y << ", "
               << line.dir.z << "), " << raw.size() << " raw crossings";
            tally.first_failure = os.str();
        }
    };
    std::vector<CrossingKind> sides;
    for (const Crossing& c : ev)
        if (c.kind != CrossingKind::touch) sides.push_back(c.kind);
    for (size_t i = 0; i < sides.size(); ++i)
        if (sides[i] != (i % 2 == 0 ? CrossingKind::enter : CrossingKind::exit))
            return fail("enters and exits do not alternate");
    if (sides.size() % 2 != 0) return fail("odd number of side changes");

    auto [t_in, t_out] = convex_chord(m, line);
    double len = (t_out - t_in) * glm::length(line.dir);
    if (len > kChordMin) {
        ++tally.interior;
        int enters = 0, exits = 0;
        for (const Crossing& c : raw) {
            enters += c.kind == CrossingKind::enter;
            exits += c.kind == CrossingKind::exit;
        }
        if (enters < 1 || exits < 1) return fail("an interior line slipped through");
        if (sides.size() != 2) return fail("an interior line changes sides other than twice");
        const Crossing* in = nullptr;
        const Crossing* out = nullptr;
        for (const Crossing& c : ev) {
            if (c.kind == CrossingKind::enter) in = &c;
            if (c.kind == CrossingKind::exit) out = &c;
        }
        if (std::abs(in->t - t_in) > kSameT || std::abs(out->t - t_out) > kSameT)
            return fail("the chord is not where the face planes put it");
        // The mesh shape answers both queries the same way: its crossings are merged already,
        // and its nearest hit from outside is the entry.
        CrossingList own;
        crossings(shape, line, own);
        if (own.size() != 2 || own[0].kind != CrossingKind::enter ||
            own[1].kind != CrossingKind::exit || std::abs(own[0].t - t_in) > kSameT ||
            std::abs(own[1].t - t_out) > kSameT)
            return fail("the mesh shape's crossings are not one entry and one exit");
        auto hit = first_hit(shape, line, Range::forward());
        if (!hit || std::abs(hit->t - t_in) > kSameT)
            return fail("the mesh shape's nearest hit is not the entry");
    } else if (len < 0.01 * kChordMin) {
        ++tally.grazing;
        if (!sides.empty()) return fail("a grazing line changes sides");
        // The shape merges within its own, tighter tolerance: a graze may stay an entry and
        // an exit a hair apart, but it must balance and hold (next to) nothing inside.
        CrossingList own;
        crossings(shape, line, own);
        double inside = 0.0, entered = 0.0;
        int depth = 0;
        for (const Crossing& c : own) {
            if (c.kind == CrossingKind::touch) continue;
            if (c.kind == CrossingKind::enter && depth++ == 0) entered = c.t;
            if (c.kind == CrossingKind::exit && --depth == 0) inside += c.t - entered;
            if (depth < 0) return fail("the mesh shape exits a graze it never entered");
        }
        if (depth != 0) return fail("a grazing line enters the mesh shape and stays");
        if (inside * glm::length(line.dir) > kChordMin)
            return fail("a grazing line has a chord in the mesh shape");
    } else {
        ++tally.unjudged;
    }
}

Vec3 random_unit(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (;;) {
        Vec3 v{u(rng), u(rng), u(rng)};
        double l2 = glm::dot(v, v);
        if (l2 <= 1.0 && l2 > 1e-6) return glm::normalize(v);
    }
}

/// Lines through points on every edge (ends excluded) and through every vertex of the mesh.
MeshTally shoot_at_edges_and_vertices(const Mesh& m, std::uint64_t seed, int directions) {
    std::mt19937_64 rng(seed);
    MeshTally tally;
    const TriangleMesh shape = m.shape();
    for (auto [a, b] : m.edges()) {
        const Vec3& va = m.vertices[static_cast<size_t>(a)];
        const Vec3& vb = m.vertices[static_cast<size_t>(b)];
        for (double s : {0.5, 0.25, 1.0 / 3.0, 0.9}) {
            Vec3 p = va + s * (vb - va);
            for (int k = 0; k < directions; ++k) {
                Vec3 d = random_unit(rng);
                check_line(m, shape, Ray{p - 3.0 * d, d}, tally);
            }
        }
    }
    for (const Vec3& v : m.vertices)
        for (int k = 0; k < 2 * directions; ++k) {
            Vec3 d = random_unit(rng);
            check_line(m, shape, Ray{v - 3.0 * d, d}, tally);
        }
    return tally;
}

}  // namespace

TEST_CASE("triangle: a ray from either side hits at the plane's distance", "[triangle]") {
    SECTION("from the front (against the normal): an entering crossing") {
        Ray ray{Vec3{0.5, 0.5, 3.0}, Vec3{0.0, 0.0, -1.0}};
        auto hit = first_hit(kTri, ray, Range::forward());
        REQUIRE(hit);
        CHECK(hit->part == Part::surface);
        CHECK_THAT(hit->t, WithinAbs(3.0, kExact));
        CrossingList x = crossings_of(kTri, ray);
        REQUIRE(x.size() == 1);
        CHECK(x[0].kind == CrossingKind::enter);
        CHECK_THAT(x[0].t, WithinAbs(3.0, kExact));
    }
    SECTION("from the back: the same surface, an exiting crossing") {
        Ray ray{Vec3{0.5, 0.5, -3.0}, Vec3{0.0, 0.0, 2.0}};
        auto hit = first_hit(kTri, ray, Range::forward());
        REQUIRE(hit);
        CHECK_THAT(hit->t, WithinAbs(1.5, kExact));  // t in units of the length-2 direction
        CrossingList x = crossings_of(kTri, ray);
        REQUIRE(x.size() == 1);
        CHECK(x[0].kind == CrossingKind::exit);
    }
    SECTION("reversing the vertex order swaps the sides") {
        Triangle flipped{kTri.v0, kTri.v2, kTri.v1};
        Ray ray{Vec3{0.5, 0.5, 3.0}, Vec3{0.0, 0.0, -1.0}};
        CrossingList x = crossings_of(flipped, ray);
        REQUIRE(x.size() == 1);
        CHECK(x[0].kind == CrossingKind::exit);
        CHECK_THAT(x[0].t, WithinAbs(3.0, kExact));
    }
    SECTION("crossings cover the whole line, behind the origin too") {
        Ray ray{Vec3{0.5, 0.5, -3.0}, Vec3{0.0, 0.0, -1.0}};
        CHECK_FALSE(first_hit(kTri, ray, Range::forward()));
        CrossingList x = crossings_of(kTri, ray);
        REQUIRE(x.size() == 1);
        CHECK_THAT(x[0].t, WithinAbs(-3.0, kExact));
        CHECK(x[0].kind == CrossingKind::enter);  // the line runs along -z: from the front
    }
}

TEST_CASE("triangle: rays beside it miss", "[triangle]") {
    // Just outside each edge: x < 0, y < 0, and beyond the hypotenuse x + y = 2.
    for (Vec3 p : {Vec3{-0.01, 0.5, 0.0}, Vec3{0.5, -0.01, 0.0}, Vec3{1.01, 1.0, 0.0},
                   Vec3{3.0, 3.0, 0.0}}) {
        CAPTURE(p.x, p.y);
        Ray ray{p + Vec3{0.0, 0.0, 2.0}, Vec3{0.0, 0.0, -1.0}};
        CHECK_FALSE(first_hit(kTri, ray, Range::universe()));
        CHECK(crossings_of(kTri, ray).empty());
    }
    SECTION("just inside each edge it hits") {
        for (Vec3 p : {Vec3{0.01, 0.5, 0.0}, Vec3{0.5, 0.01, 0.0}, Vec3{0.99, 1.0, 0.0}}) {
            CAPTURE(p.x, p.y);
            Ray ray{p + Vec3{0.0, 0.0, 2.0}, Vec3{0.0, 0.0, -1.0}};
            CHECK(first_hit(kTri, ray, Range::universe()));
        }
    }
}

TEST_CASE("triangle: t agrees with the barycentric point aimed at", "[triangle]") {
    // Why: aiming at b0 v0 + b1 v1 + b2 v2 from distance L along a unit direction must hit at
    // t = L, at that point, whatever the triangle and the direction.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 1000; ++i) {
        CAPTURE(i);
        Triangle tri{4.0 * random_unit(rng), 4.0 * random_unit(rng), 4.0 * random_unit(rng)};
        if (double_area(tri) < 0.5) continue;
        // Random barycentrics, pulled a little towards the centroid to keep off the edges.
        Vec3 b{u(rng), u(rng), u(rng)};
        b = 0.97 * b / (b.x + b.y + b.z) + Vec3{0.01};
        Vec3 p = b.x * tri.v0 + b.y * tri.v1 + b.z * tri.v2;
        Vec3 d = random_unit(rng);
        if (std::abs(glm::dot(d, face_normal(tri))) < 0.05) continue;  // nearly edge-on
        double L = 1.0 + 9.0 * u(rng);
        Ray ray{p - L * d, d};
        auto hit = first_hit(tri, ray, Range::forward());
        REQUIRE(hit);
        CHECK_THAT(hit->t, WithinAbs(L, 1e-11));
        CHECK_THAT(distance(ray.at(hit->t), p), WithinAbs(0.0, 1e-11));
        CrossingList x = crossings_of(tri, ray);
        REQUIRE(x.size() == 1);
        CHECK(x[0].t == hit->t);
        CHECK((x[0].kind == CrossingKind::enter) == (glm::dot(d, face_normal(tri)) < 0.0));
    }
}

TEST_CASE("triangle: the range is an open interval", "[triangle]") {
    Ray ray{Vec3{0.5, 0.5, 3.0}, Vec3{0.0, 0.0, -1.0}};  // the hit is at t = 3
    CHECK_FALSE(first_hit(kTri, ray, Range{3.0, 10.0}));
    CHECK_FALSE(first_hit(kTri, ray, Range{0.0, 3.0}));
    CHECK(first_hit(kTri, ray, Range{2.9, 3.1}));
}

TEST_CASE("triangle: an edge-on ray in its plane misses", "[triangle]") {
    // The line lies in z = 0 and crosses the triangle's interior: no hit, no crossing.
    Ray ray{Vec3{-1.0, 0.5, 0.0}, Vec3{1.0, 0.0, 0.0}};
    CHECK_FALSE(first_hit(kTri, ray, Range::universe()));
    CHECK(crossings_of(kTri, ray).empty());
    SECTION("an oblique triangle, edge-on along one of its own edges") {
        Triangle t{Vec3{1.0, 2.0, 3.0}, Vec3{4.0, 2.0, 1.0}, Vec3{2.0, 5.0, 2.0}};
        Ray along{t.v0 - (t.v1 - t.v0), t.v1 - t.v0};
        CHECK_FALSE(first_hit(t, along, Range::universe()));
        CHECK(crossings_of(t, along).empty());
    }
}

TEST_CASE("triangle: surface_at, bounds and area", "[triangle]") {
    Triangle t{Vec3{1.0, 0.0, 0.0}, Vec3{0.0, 1.0, 0.0}, Vec3{0.0, 0.0, 1.0}};
    Vec3 point, normal;
    // A point a little above the plane x + y + z = 1 is projected back onto it.
    Vec3 above = Vec3{1.0, 1.0, 1.0} / 3.0 + 0.1 * Vec3{1.0, 1.0, 1.0};
    const OnSurface on = surface_at(t, above, Part::surface);
    point = on.point, normal = on.normal;
    CHECK_THAT(distance(normal, Vec3{1.0, 1.0, 1.0} / std::sqrt(3.0)), WithinAbs(0.0, kExact));
    CHECK_THAT(distance(point, Vec3{1.0, 1.0, 1.0} / 3.0), WithinAbs(0.0, kExact));

    Bounds b = bounds(t);
    CHECK(b.lo == Vec3{0.0});
    CHECK(b.hi == Vec3{1.0});
    CHECK_THAT(double_area(t), WithinAbs(std::sqrt(3.0), kExact));         // twice sqrt(3)/2
    CHECK(double_area(Triangle{Vec3{0.0}, Vec3{1.0}, Vec3{2.0}}) == 0.0);  // collinear
    CHECK_FALSE(is_solid(Shape{t}));
    CHECK(std::string(shape_name(Shape{t})) == "triangle");
}

TEST_CASE("triangle: shading normals interpolate the vertex normals", "[triangle]") {
    Triangle t = kTri;
    t.n0 = glm::normalize(Vec3{0.0, 0.0, 1.0});
    t.n1 = glm::normalize(Vec3{1.0, 0.0, 1.0});
    t.n2 = glm::normalize(Vec3{0.0, 1.0, 2.0});
    t.has_normals = true;
    SECTION("at a vertex, that vertex's normal") {
        CHECK_THAT(distance(shading_normal(t, t.v0), t.n0), WithinAbs(0.0, kExact));
        CHECK_THAT(distance(shading_normal(t, t.v1), t.n1), WithinAbs(0.0, kExact));
        CHECK_THAT(distance(shading_normal(t, t.v2), t.n2), WithinAbs(0.0, kExact));
    }
    SECTION("at the centroid the normalised mean, at an edge midpoint that of its two ends") {
        Vec3 centroid = (t.v0 + t.v1 + t.v2) / 3.0;
        CHECK_THAT(distance(shading_normal(t, centroid), glm::normalize(t.n0 + t.n1 + t.n2)),
                   WithinAbs(0.0, kExact));
        CHECK_THAT(distance(shading_normal(t, 0.5 * (t.v1 + t.v2)), glm::normalize(t.n1 + t.n2)),
                   WithinAbs(0.0, kExact));
    }
    SECTION("the result is unit length everywhere") {
        for (double b1 : {0.1, 0.4, 0.7})
            for (double b2 : {0.1, 0.2}) {
                Vec3 p = (1 - b1 - b2) * t.v0 + b1 * t.v1 + b2 * t.v2;
                CHECK_THAT(glm::length(shading_normal(t, p)), WithinAbs(1.0, kExact));
            }
    }
    SECTION("without vertex normals, the geometric normal") {
        CHECK(shading_normal(kTri, Vec3{0.5, 0.5, 0.0}) == Vec3{0.0, 0.0, 1.0});
        CHECK(shading_normal(Shape{kTri}, Vec3{0.5}, Vec3{0.0, 0.0, 1.0}) == Vec3{0.0, 0.0, 1.0});
    }
    SECTION("through the Shape variant it is turned to the geometric normal's side") {
        // Why: vertex normals written against the winding must not shade the back face.
        Triangle back = t;
        back.n0 = -t.n0, back.n1 = -t.n1, back.n2 = -t.n2;
        Vec3 centroid = (t.v0 + t.v1 + t.v2) / 3.0;
        Vec3 n = shading_normal(Shape{back}, centroid, Vec3{0.0, 0.0, 1.0});
        CHECK_THAT(distance(n, glm::normalize(t.n0 + t.n1 + t.n2)), WithinAbs(0.0, kExact));
    }
}

TEST_CASE("triangle mesh: the test fixtures are closed and wound outwards", "[triangle]") {
    // Guard the meshes the watertightness tests rely on.
    for (const Mesh& m : {unit_cube(), icosphere(2)}) {
        CAPTURE(m.faces.size());
        Vec3 centre{0.0};
        for (const Vec3& v : m.vertices) centre += v;
        centre /= static_cast<double>(m.vertices.size());
        for (size_t f = 0; f < m.faces.size(); ++f) {
            Triangle t = m.triangle(f);
            CHECK(glm::dot(face_normal(t), (t.v0 + t.v1 + t.v2) / 3.0 - centre) > 0.0);
        }
        // Closed: every edge is shared by exactly two faces (Euler: E = 3F/2).
        CHECK(m.edges().size() * 2 == m.faces.size() * 3);
        auto count = [](size_t n) { return static_cast<long>(n); };
        CHECK(count(m.vertices.size()) - count(m.edges().size()) + count(m.faces.size()) == 2);
    }
    CHECK(icosphere(2).faces.size() == 320);
}

TEST_CASE("triangle mesh: exact hits on a shared edge are reported by both triangles",
          "[triangle]") {
    // What the code does: the watertight test counts an edge function of exactly 0 as inside,
    // so a ray exactly on a shared edge hits both triangles (never neither). The cube's top
    // face is split along the diagonal from (0, 0, 1) to (1, 1, 1); with these dyadic
    // coordinates every product is exact, so the ray is exactly on it.
    Mesh cube = unit_cube();
    Ray down{Vec3{0.5, 0.5, 3.0}, Vec3{0.0, 0.0, -1.0}};
    CrossingList raw = mesh_crossings(cube, down);
    REQUIRE(raw.size() == 4);  // both halves of the top face, both halves of the bottom
    CHECK(raw[0].kind == CrossingKind::enter);
    CHECK(raw[1].kind == CrossingKind::enter);
    CHECK(raw[0].t == 2.0);
    CHECK(raw[1].t == 2.0);
    CHECK(raw[2].kind == CrossingKind::exit);
    CHECK(raw[3].kind == CrossingKind::exit);
    CHECK(raw[3].t == 3.0);
    CrossingList ev = merged(raw);
    REQUIRE(ev.size() == 2);
    CHECK(ev[0].kind == CrossingKind::enter);
    CHECK(ev[1].kind == CrossingKind::exit);

    SECTION("through a corner: every triangle at the corner reports it") {
        // Along the main diagonal: in at (0, 0, 0), out at (1, 1, 1).
        Ray diag{Vec3{-1.0}, Vec3{1.0}};
        CrossingList x = mesh_crossings(cube, diag);
        auto touching = [&](const Vec3& corner) {
            int n = 0;
            for (size_t f = 0; f < cube.faces.size(); ++f) {
                Triangle t = cube.triangle(f);
                n += (t.v0 == corner || t.v1 == corner || t.v2 == corner) ? 1 : 0;
            }
            return n;
        };
        int enters_at_1 = 0, exits_at_2 = 0;
        for (const Crossing& c : x) {
            enters_at_1 += c.kind == CrossingKind::enter && c.t == 1.0;
            exits_at_2 += c.kind == CrossingKind::exit && c.t == 2.0;
        }
        CHECK(static_cast<int>(x.size()) == enters_at_1 + exits_at_2);
        CHECK(enters_at_1 == touching(Vec3{0.0}));
        CHECK(exits_at_2 == touching(Vec3{1.0}));
        CHECK(enters_at_1 >= 3);
        CrossingList ev2 = merged(x);
        REQUIRE(ev2.size() == 2);
        CHECK(ev2[0].kind == CrossingKind::enter);
        CHECK(ev2[1].kind == CrossingKind::exit);
    }
}

TEST_CASE("triangle mesh: lines through the cube's edges and corners do not leak", "[triangle]") {
    MeshTally t = shoot_at_edges_and_vertices(unit_cube(), 11, 64);
    INFO(t.lines << " lines: " << t.interior << " interior, " << t.grazing << " grazing, "
                 << t.unjudged << " unjudged, " << t.double_reports << " with double reports");
    INFO(t.first_failure);
    CHECK(t.failures == 0);
    // Guard the test: most lines are judged, and both kinds occur.
    CHECK(t.unjudged * 100 <= t.lines);
    CHECK(t.interior * 2 >= t.lines);
    CHECK(t.grazing > 0);
}

TEST_CASE("triangle mesh: lines through an icosphere's edges and vertices do not leak",
          "[triangle]") {
    MeshTally t = shoot_at_edges_and_vertices(icosphere(2), 12, 8);
    INFO(t.lines << " lines: " << t.interior << " interior, " << t.grazing << " grazing, "
                 << t.unjudged << " unjudged, " << t.double_reports << " with double reports");
    INFO(t.first_failure);
    CHECK(t.failures == 0);
    CHECK(t.unjudged * 100 <= t.lines);
    CHECK(t.interior * 2 >= t.lines);
    CHECK(t.lines >= 10000);
}

TEST_CASE("triangle mesh: random rays through the cube's centre enter once and exit once",
          "[triangle]") {
    Mesh cube = unit_cube();
    const Vec3 centre{0.5};
    std::mt19937_64 rng(13);
    int passed = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        Vec3 origin = centre + 3.0 * random_unit(rng);
        Ray ray{origin, centre - origin};  // the centre is at t = 1
        CrossingList ev = merged(mesh_crossings(cube, ray));
        bool ok = ev.size() == 2 && ev[0].kind == CrossingKind::enter &&
                  ev[1].kind == CrossingKind::exit && ev[0].t < 1.0 && ev[1].t > 1.0;
        passed += ok ? 1 : 0;
    }
    CHECK(passed == n);
}

TEST_CASE("triangle mesh: nearest-hit rays from inside aimed at edges and vertices never escape",
          "[triangle]") {
    // From the centre of a convex mesh, aimed exactly at a point of an edge or at a vertex: the
    // point lies at t = 1, and the nearest hit must be there, in the mesh shape (its own BVH)
    // and in the plain loop over its triangles.
    for (const auto& [name, m, centre] : {std::tuple{"cube", unit_cube(), Vec3{0.5}},
                                          std::tuple{"icosphere", icosphere(3), Vec3{0.0}}}) {
        INFO(name);
        const TriangleMesh shape = m.shape();
        std::vector<Vec3> targets = m.vertices;
        for (auto [a, b] : m.edges())
            for (double s : {0.5, 0.25, 1.0 / 3.0})
                targets.push_back(
                    m.vertices[static_cast<size_t>(a)] +
                    s * (m.vertices[static_cast<size_t>(b)] - m.vertices[static_cast<size_t>(a)]));
        int escaped_shape = 0, escaped_loop = 0, wrong_t = 0;
        for (const Vec3& p : targets) {
            Ray ray{centre, p - centre};
            auto hit = first_hit(shape, ray, Range::forward());
            escaped_shape += hit ? 0 : 1;
            if (hit && std::abs(hit->t - 1.0) > kSameT) ++wrong_t;
            bool any = false;
            for (size_t f = 0; f < m.faces.size(); ++f)
                any = any || first_hit(m.triangle(f), ray, Range::forward()).has_value();
            escaped_loop += any ? 0 : 1;
        }
        INFO(targets.size() << " rays");
        CHECK(escaped_shape == 0);
        CHECK(escaped_loop == 0);
        CHECK(wrong_t == 0);
        CHECK(targets.size() > 20);
    }
}

TEST_CASE("triangle mesh: the shape's BVH gives the plain loop's nearest hit", "[triangle]") {
    Mesh m = icosphere(3);
    const TriangleMesh shape = m.shape();
    REQUIRE(shape.geometry->corners.size() == m.faces.size());
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    int hits = 0;
    for (int i = 0; i < 5000; ++i) {
        Ray ray{Vec3{u(rng), u(rng), u(rng)}, random_unit(rng)};
        std::optional<double> best;
        for (size_t f = 0; f < m.faces.size(); ++f)
            if (auto h = first_hit(m.triangle(f), ray, Range::forward()))
                if (!best || h->t < *best) best = h->t;
        auto got = first_hit(shape, ray, Range::forward());
        REQUIRE(got.has_value() == best.has_value());
        if (!got) continue;
        ++hits;
        CHECK(got->t == *best);
        // The element names the triangle that was hit, and shading finds its plane there.
        Vec3 point, normal;
        const OnSurface on = surface_at(shape, ray.at(got->t), got->part, got->element);
        point = on.point, normal = on.normal;
        CHECK(glm::length(point - ray.at(got->t)) < 1e-12);
    }
    CHECK(hits > 1000);
}

TEST_CASE("triangle mesh: an empty mesh meets nothing", "[triangle]") {
    TriangleMesh empty = make_triangle_mesh({}, {});
    CHECK_FALSE(first_hit(empty, Ray{Vec3{0.0}, Vec3{1.0, 0.0, 0.0}}, Range::forward()));
    CrossingList out;
    crossings(empty, Ray{Vec3{0.0}, Vec3{1.0, 0.0, 0.0}}, out);
    CHECK(out.empty());
    CHECK(bounds(empty).empty());
}

TEST_CASE("triangle mesh: parallel lines in a packet get each line's own crossings", "[triangle]") {
    // Volume mode's lattice lines are parallel: the packet query tests them against each
    // triangle in SIMD lanes (AVX-512, AVX2) and must give, bit for bit, what each line gets
    // alone, here for lines aimed exactly at vertices and edge points, and for lattice rows.
    const SimdLevel level = GENERATE(SimdLevel::avx512, SimdLevel::avx2, SimdLevel::portable);
    const strahl::testing::SimdLimit limit(level);
    INFO(strahl::testing::describe(level));
    Mesh m = icosphere(3);
    const TriangleMesh shape = m.shape();
    std::vector<Vec3> targets = m.vertices;
    for (auto [a, b] : m.edges())
        targets.push_back(
            0.5 * (m.vertices[static_cast<size_t>(a)] + m.vertices[static_cast<size_t>(b)]));
    std::mt19937_64 rng(31);
    std::uniform_real_distribution<double> u(-1.2, 1.2);
    std::uniform_int_distribution<size_t> pick(0, targets.size() - 1);
    int differ = 0, crossed = 0, packets = 0;
    for (int bundle = 0; bundle < 400; ++bundle, ++packets) {
        const Vec3 dir = random_unit(rng);
        const Vec3 side = glm::normalize(glm::cross(dir, random_unit(rng)));
        const Vec3 start{u(rng), u(rng), u(rng)};
        Ray lines[kMaxPacket];
        RayBoxTest tests[kMaxPacket];
        CrossingList got[kMaxPacket];
        CrossingList* out[kMaxPacket];
        for (int r = 0; r < kMaxPacket; ++r) {
            // Even bundles: a lattice row; odd ones: lines through exact vertices and edges.
            const Vec3 through = bundle % 2 == 0 ? start + 0.02 * r * side : targets[pick(rng)];
            lines[r] = Ray{through - 3.0 * dir, dir};
            tests[r] = RayBoxTest(lines[r]);
            out[r] = &got[r];
        }
        const unsigned mask = bundle % 5 == 4 ? 0x5a5au : (1u << kMaxPacket) - 1u;
        crossings(shape, tests, lines, mask, out);
        for (int r = 0; r < kMaxPacket; ++r) {
            CrossingList alone;
            if (mask >> r & 1u) crossings(shape, lines[r], alone);
            bool equal = alone.size() == got[r].size();
            for (size_t k = 0; equal && k < alone.size(); ++k)
                equal = alone[k].t == got[r][k].t && alone[k].kind == got[r][k].kind &&
                        alone[k].element == got[r][k].element;
            differ += equal ? 0 : 1;
            crossed += alone.empty() ? 0 : 1;
        }
    }
    CHECK(differ == 0);
    CHECK(crossed > packets * kMaxPacket / 4);
}

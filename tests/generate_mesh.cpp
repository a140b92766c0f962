// The test mesh generators. Bad parameters are InputErrors, as a scene's would be.
#include "generate_mesh.h"

#include <fmt/format.h>

#include <cmath>
#include <unordered_map>

#include "core/diag.h"

namespace strahl {

namespace {

constexpr int kMaxIcosphereSubdivisions = 10;  // 21 million triangles
constexpr int kMaxGridSide = 4096;             // torus and twisted solid: 33 million at most

void require(bool ok, const std::string& message) {
    if (!ok) throw InputError(message);
}

bool positive(double v) {
    return std::isfinite(v) && v > 0.0;
}

std::int32_t index(std::size_t i) {
    return static_cast<std::int32_t>(i);
}

}  // namespace

Mesh make_cube_mesh(const Vec3& lo, const Vec3& hi) {
    require(is_finite(lo) && is_finite(hi) && lo.x < hi.x && lo.y < hi.y && lo.z < hi.z,
            "a cube mesh needs lo < hi in every axis");
    Mesh m;
    // Vertex i has x from bit 0, y from bit 1, z from bit 2: hi where the bit is set.
    for (int i = 0; i < 8; ++i)
        m.positions.push_back(
            Vec3{(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
    // Each face as a quad, counter-clockwise seen from outside.
    const std::int32_t quads[6][4] = {
        {0, 2, 3, 1},  // z = lo, normal -z
        {4, 5, 7, 6},  // z = hi, normal +z
        {0, 1, 5, 4},  // y = lo, normal -y
        {2, 6, 7, 3},  // y = hi, normal +y
        {0, 4, 6, 2},  // x = lo, normal -x
        {1, 3, 7, 5},  // x = hi, normal +x
    };
    for (const auto& q : quads) {
        m.triangles.push_back({q[0], q[1], q[2]});
        m.triangles.push_back({q[0], q[2], q[3]});
    }
    return m;
}

Mesh make_icosphere(int subdivisions, double radius) {
    require(subdivisions >= 0 && subdivisions <= kMaxIcosphereSubdivisions,
            fmt::format("icosphere subdivisions must be from 0 to {}, got {}",
                        kMaxIcosphereSubdivisions, subdivisions));
    require(positive(radius), "icosphere radius must be positive");
    // The icosahedron's vertices are the cyclic permutations of (0, ±1, ±φ).
    const double phi = 0.5 * (1.0 + std::sqrt(5.0));
    Mesh m;
    for (double s1 : {-1.0, 1.0})
        for (double s2 : {-1.0, 1.0}) {
            m.positions.push_back(glm::normalize(Vec3{0.0, s1, s2 * phi}));
            m.positions.push_back(glm::normalize(Vec3{s1, s2 * phi, 0.0}));
            m.positions.push_back(glm::normalize(Vec3{s2 * phi, 0.0, s1}));
        }
    // Its faces: the triples of mutually adjacent vertices (edge length 2 before normalising).
    const double edge2 = 4.0 / (1.0 + phi * phi);
    auto adjacent = [&](std::size_t a, std::size_t b) {
        Vec3 d = m.positions[a] - m.positions[b];
        return std::abs(glm::dot(d, d) - edge2) < 1e-9;
    };
    for (std::size_t a = 0; a < 12; ++a)
        for (std::size_t b = a + 1; b < 12; ++b)
            for (std::size_t c = b + 1; c < 12; ++c) {
                if (!adjacent(a, b) || !adjacent(b, c) || !adjacent(a, c)) continue;
                const Vec3 &pa = m.positions[a], &pb = m.positions[b], &pc = m.positions[c];
                bool outward = glm::dot(glm::cross(pb - pa, pc - pa), pa) > 0.0;
                m.triangles.push_back(outward ? std::array{index(a), index(b), index(c)}
                                              : std::array{index(a), index(c), index(b)});
            }
    for (int level = 0; level < subdivisions; ++level) {
        // Each edge's midpoint is made once, so neighbouring triangles share it.
        std::unordered_map<std::uint64_t, std::int32_t> midpoints;
        midpoints.reserve(m.triangles.size() * 3 / 2);
        auto midpoint = [&](std::int32_t a, std::int32_t b) {
            auto key = static_cast<std::uint64_t>(std::min(a, b)) << 32 |
                       static_cast<std::uint64_t>(std::max(a, b));
            auto [it, inserted] = midpoints.try_emplace(key, index(m.positions.size()));
            if (inserted)
                m.positions.push_back(glm::normalize(m.positions[static_cast<std::size_t>(a)] +
                                                     m.positions[static_cast<std::size_t>(b)]));
            return it->second;
        };
        std::vector<std::array<std::int32_t, 3>> finer;
        finer.reserve(4 * m.triangles.size());
        for (const auto& t : m.triangles) {
            std::int32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]),
                         ca = midpoint(t[2], t[0]);
            finer.push_back({t[0], ab, ca});
            finer.push_back({ab, t[1], bc});
            finer.push_back({ca, bc, t[2]});
            finer.push_back({ab, bc, ca});
        }
        m.triangles = std::move(finer);
    }
    for (Vec3& p : m.positions) p *= radius;
    return m;
}

Mesh make_torus_mesh(double major, double minor, int segments, int sides) {
    require(positive(minor) && positive(major) && minor < major,
            "a torus mesh needs 0 < minor < major radius");
    require(segments >= 3 && sides >= 3 && segments <= kMaxGridSide && sides <= kMaxGridSide,
            fmt::format("a torus mesh needs 3 to {} segments and sides", kMaxGridSide));
    Mesh m;
    auto nu = static_cast<std::size_t>(segments), nv = static_cast<std::size_t>(sides);
    for (std::size_t i = 0; i < nu; ++i) {
        double u = 2.0 * kPi * static_cast<double>(i) / static_cast<double>(nu);
        for (std::size_t j = 0; j < nv; ++j) {
            double v = 2.0 * kPi * static_cast<double>(j) / static_cast<double>(nv);
            double rho = major + minor * std::cos(v);
            m.positions.push_back(Vec3{rho * std::cos(u), rho * std::sin(u), minor * std::sin(v)});
        }
    }
    auto at = [&](std::size_t i, std::size_t j) { return index((i % nu) * nv + j % nv); };
    // Along u then along v is outward: ∂p/∂u × ∂p/∂v points away from the tube's centre.
    for (std::size_t i = 0; i < nu; ++i)
        for (std::size_t j = 0; j < nv; ++j) {
            m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return m;
}

Mesh make_twisted_solid(int points, double outer, double inner, double height, double twist,
                        int layers) {
    require(points >= 2 && points <= kMaxGridSide && layers >= 1 && layers <= kMaxGridSide,
            fmt::format("a twisted solid needs 2 to {} points and 1 to {} layers", kMaxGridSide,
                        kMaxGridSide));
    require(positive(inner) && positive(outer) && positive(height),
            "a twisted solid needs positive radii and height");
    // Turning a slice by half the angle between a tip and a notch or more folds its sides.
    const double step = kPi / points;
    require(std::isfinite(twist) && std::abs(twist) / layers < 0.5 * step,
            "a twisted solid's twist per layer must stay below a quarter of the angle between "
            "its tips");
    Mesh m;
    const auto ring = static_cast<std::size_t>(2 * points);
    for (int layer = 0; layer <= layers; ++layer) {
        double f = static_cast<double>(layer) / layers;
        for (std::size_t k = 0; k < ring; ++k) {
            double angle = static_cast<double>(k) * step + f * twist;
            double r = k % 2 == 0 ? outer : inner;
            m.positions.push_back(Vec3{r * std::cos(angle), r * std::sin(angle), f * height});
        }
    }
    auto at = [&](int layer, std::size_t k) {
        return index(static_cast<std::size_t>(layer) * ring + k % ring);
    };
    // The sides: along the ring (counter-clockwise seen from +z) then up is outward.
    for (int layer = 0; layer < layers; ++layer)
        for (std::size_t k = 0; k < ring; ++k) {
            m.triangles.push_back({at(layer, k), at(layer, k + 1), at(layer + 1, k + 1)});
            m.triangles.push_back({at(layer, k), at(layer + 1, k + 1), at(layer + 1, k)});
        }
    // The caps: fans from their centres, which see the whole star.
    std::int32_t bottom = index(m.positions.size());
    m.positions.push_back(Vec3{0.0});
    std::int32_t top = index(m.positions.size());
    m.positions.push_back(Vec3{0.0, 0.0, height});
    for (std::size_t k = 0; k < ring; ++k) {
        m.triangles.push_back({bottom, at(0, k + 1), at(0, k)});
        m.triangles.push_back({top, at(layers, k), at(layers, k + 1)});
    }
    return m;
}

}  // namespace strahl

// Mesh volume, centroid and topology. Edges are found through a hash map keyed on the sorted
// pair of (welded) vertex indices; shells through union-find over the triangles.
#include "mesh/mesh_analysis.h"

#include <numeric>
#include <unordered_map>
#include <vector>

#include "core/numeric.h"
#include "mesh/weld.h"

namespace strahl {

namespace {

Vec3 mean_position(const Mesh& mesh) {
    Vec3 sum{0.0};
    for (const Vec3& p : mesh.positions) sum += p;
    return mesh.positions.empty() ? sum : sum / static_cast<double>(mesh.positions.size());
}

/// Six times the signed volumes of the tetrahedra (reference, a, b, c), and their centroids'
/// sum weighted by them, relative to the reference.
struct Moments {
    double volume6 = 0.0;
    Vec3 first4{0.0};  ///< Σ 6V·(a + b + c), the tetrahedra's centroids times 4·6V
};

Moments moments(const Mesh& mesh, const Vec3& ref) {
    Moments m;
    for (const auto& t : mesh.triangles) {
        Vec3 a = mesh.positions[static_cast<std::size_t>(t[0])] - ref;
        Vec3 b = mesh.positions[static_cast<std::size_t>(t[1])] - ref;
        Vec3 c = mesh.positions[static_cast<std::size_t>(t[2])] - ref;
        double v6 = glm::dot(a, glm::cross(b, c));
        m.volume6 += v6;
        m.first4 += v6 * (a + b + c);
    }
    return m;
}

/// Union-find with path halving, over triangle indices.
struct DisjointSets {
    std::vector<std::int32_t> parent;

    explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    std::int32_t find(std::int32_t x) {
        while (parent[static_cast<std::size_t>(x)] != x) {
            auto& p = parent[static_cast<std::size_t>(x)];
            p = parent[static_cast<std::size_t>(p)];
            x = p;
        }
        return x;
    }
    void unite(std::int32_t a, std::int32_t b) {
        a = find(a);
        b = find(b);
        if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    }
};

/// How an undirected edge is used: by which triangle first, and how often in each direction
/// (forward = from the smaller vertex index to the larger).
struct EdgeUse {
    std::int32_t first_triangle = 0;
    std::uint32_t forward = 0;
    std::uint32_t backward = 0;
};

}  // namespace

double divergence_volume(const Mesh& mesh) {
    return moments(mesh, mean_position(mesh)).volume6 / 6.0;
}

std::optional<Vec3> divergence_centroid(const Mesh& mesh) {
    Vec3 ref = mean_position(mesh);
    Moments m = moments(mesh, ref);
    if (m.volume6 == 0.0 || !std::isfinite(m.volume6)) return std::nullopt;
    // Each tetrahedron's centroid is (ref + a + b + c)/4, i.e. (a + b + c)/4 from ref.
    return ref + m.first4 / (4.0 * m.volume6);
}

MeshTopology analyse_topology(const Mesh& mesh) {
    MeshTopology top;
    WeldMap weld = weld_map(mesh.positions);
    top.vertices = weld.kept;
    top.welded = mesh.positions.size() - weld.kept;
    top.triangles = mesh.triangles.size();
    for (const Vec3& p : mesh.positions) top.bounds.expand(p);

    std::unordered_map<std::uint64_t, EdgeUse> edges;
    edges.reserve(mesh.triangles.size() * 3 / 2 + 1);  // each edge twice in a closed mesh
    DisjointSets shells(mesh.triangles.size());
    std::vector<bool> in_shell(mesh.triangles.size(), false);
    for (std::size_t ti = 0; ti < mesh.triangles.size(); ++ti) {
        const auto& t = mesh.triangles[ti];
        std::int32_t v[3];
        for (int k = 0; k < 3; ++k)
            v[k] = weld.index[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])];
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
            ++top.degenerate_triangles;
            continue;
        }
        const Vec3& a = mesh.positions[static_cast<std::size_t>(t[0])];
        Vec3 ab = mesh.positions[static_cast<std::size_t>(t[1])] - a;
        Vec3 ac = mesh.positions[static_cast<std::size_t>(t[2])] - a;
        if (glm::length(glm::cross(ab, ac)) <= kDegenerateRel * glm::length(ab) * glm::length(ac))
            ++top.degenerate_triangles;
        in_shell[ti] = true;
        auto self = static_cast<std::int32_t>(ti);
        for (int k = 0; k < 3; ++k) {
            std::int32_t from = v[k], to = v[(k + 1) % 3];
            auto lo = static_cast<std::uint64_t>(std::min(from, to));
            auto hi = static_cast<std::uint64_t>(std::max(from, to));
            auto [it, inserted] = edges.try_emplace(lo << 32 | hi, EdgeUse{self, 0, 0});
            (from < to ? it->second.forward : it->second.backward) += 1;
            if (!inserted) shells.unite(self, it->second.first_triangle);
        }
    }

    top.edges = edges.size();
    for (const auto& [key, use] : edges) {
        std::uint32_t uses = use.forward + use.backward;
        if (uses == 1) ++top.open_edges;
        if (uses > 2) ++top.non_manifold_edges;
        if (uses == 2 && use.forward != 1) ++top.inconsistent_edges;
    }
    for (std::size_t ti = 0; ti < mesh.triangles.size(); ++ti)
        if (in_shell[ti] &&
            shells.find(static_cast<std::int32_t>(ti)) == static_cast<std::int32_t>(ti))
            ++top.shells;
    top.closed = top.edges > 0 && top.open_edges == 0 && top.non_manifold_edges == 0;
    top.consistent = top.inconsistent_edges == 0;
    return top;
}

}  // namespace strahl

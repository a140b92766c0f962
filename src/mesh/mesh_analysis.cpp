// Mesh volume, centroid and topology. Edges are found through a hash map keyed on the sorted
// pair of (welded) vertex indices; shells through union-find over the triangles.
#include "mesh/mesh_analysis.h"

#include <algorithm>
#include <array>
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

/// How an undirected edge is used: by which triangles first and second, and how often in each
/// direction (forward = from the smaller vertex index to the larger).
struct EdgeUse {
    std::int32_t first_triangle = 0;
    std::int32_t second_triangle = -1;
    std::uint32_t forward = 0;
    std::uint32_t backward = 0;

    std::uint32_t uses() const { return forward + backward; }
};

std::uint64_t edge_key(std::int32_t a, std::int32_t b) {
    auto lo = static_cast<std::uint64_t>(std::min(a, b));
    auto hi = static_cast<std::uint64_t>(std::max(a, b));
    return lo << 32 | hi;
}

/// The welded mesh's edges, and its triangles joined into shells through them.
struct EdgeTable {
    WeldMap weld;
    std::unordered_map<std::uint64_t, EdgeUse> edges;
    DisjointSets shells;
    std::vector<bool> in_shell;  ///< false for a triangle with a repeated (welded) vertex
    std::size_t repeated_vertex = 0;

    explicit EdgeTable(const Mesh& mesh)
        : weld(weld_map(mesh.positions)),
          shells(mesh.triangles.size()),
          in_shell(mesh.triangles.size(), false) {
        edges.reserve(mesh.triangles.size() * 3 / 2 + 1);  // each edge twice in a closed mesh
        for (std::size_t ti = 0; ti < mesh.triangles.size(); ++ti) {
            std::array<std::int32_t, 3> v = welded(mesh, ti);
            if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
                ++repeated_vertex;
                continue;
            }
            in_shell[ti] = true;
            auto self = static_cast<std::int32_t>(ti);
            for (int k = 0; k < 3; ++k) {
                std::int32_t from = v[static_cast<std::size_t>(k)];
                std::int32_t to = v[static_cast<std::size_t>((k + 1) % 3)];
                auto [it, inserted] = edges.try_emplace(edge_key(from, to), EdgeUse{self});
                EdgeUse& use = it->second;
                (from < to ? use.forward : use.backward) += 1;
                if (inserted) continue;
                if (use.second_triangle < 0) use.second_triangle = self;
                shells.unite(self, use.first_triangle);
            }
        }
    }

    std::array<std::int32_t, 3> welded(const Mesh& mesh, std::size_t triangle) const {
        const auto& t = mesh.triangles[triangle];
        return {weld.index[static_cast<std::size_t>(t[0])],
                weld.index[static_cast<std::size_t>(t[1])],
                weld.index[static_cast<std::size_t>(t[2])]};
    }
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
    EdgeTable table(mesh);
    top.vertices = table.weld.kept;
    top.welded = mesh.positions.size() - table.weld.kept;
    top.triangles = mesh.triangles.size();
    top.degenerate_triangles = table.repeated_vertex;
    for (const Vec3& p : mesh.positions) top.bounds.expand(p);
    for (std::size_t ti = 0; ti < mesh.triangles.size(); ++ti) {
        if (!table.in_shell[ti]) continue;
        const auto& t = mesh.triangles[ti];
        const Vec3& a = mesh.positions[static_cast<std::size_t>(t[0])];
        Vec3 ab = mesh.positions[static_cast<std::size_t>(t[1])] - a;
        Vec3 ac = mesh.positions[static_cast<std::size_t>(t[2])] - a;
        if (glm::length(glm::cross(ab, ac)) <= kDegenerateRel * glm::length(ab) * glm::length(ac))
            ++top.degenerate_triangles;
        if (table.shells.find(static_cast<std::int32_t>(ti)) == static_cast<std::int32_t>(ti))
            ++top.shells;
    }
    top.edges = table.edges.size();
    for (const auto& [key, use] : table.edges) {
        if (use.uses() == 1) ++top.open_edges;
        if (use.uses() > 2) ++top.non_manifold_edges;
        if (use.uses() == 2 && use.forward != 1) ++top.inconsistent_edges;
    }
    top.closed = top.edges > 0 && top.open_edges == 0 && top.non_manifold_edges == 0;
    top.consistent = top.inconsistent_edges == 0;
    return top;
}

std::vector<MeshShell> split_shells(const Mesh& mesh) {
    EdgeTable table(mesh);
    // Shells in the order of their first triangle, so the split does not depend on hashing.
    std::vector<std::int32_t> shell_of(mesh.triangles.size(), -1);
    std::vector<MeshShell> shells;
    std::vector<std::int32_t> local;  // welded vertex -> index in the current shell's positions
    for (std::size_t ti = 0; ti < mesh.triangles.size(); ++ti) {
        if (!table.in_shell[ti]) continue;
        auto root = static_cast<std::size_t>(table.shells.find(static_cast<std::int32_t>(ti)));
        if (shell_of[root] < 0) {
            shell_of[root] = static_cast<std::int32_t>(shells.size());
            shells.emplace_back();
            shells.back().mesh.source = mesh.source;
        }
        shell_of[ti] = shell_of[root];
        shells[static_cast<std::size_t>(shell_of[ti])].triangles.push_back(
            static_cast<std::int32_t>(ti));
    }
    local.assign(table.weld.kept, -1);
    for (MeshShell& shell : shells) {
        for (std::int32_t ti : shell.triangles) {
            std::array<std::int32_t, 3> v = table.welded(mesh, static_cast<std::size_t>(ti));
            std::array<std::int32_t, 3> corner{};
            for (std::size_t k = 0; k < 3; ++k) {
                auto& slot = local[static_cast<std::size_t>(v[k])];
                if (slot < 0) {
                    slot = static_cast<std::int32_t>(shell.mesh.positions.size());
                    shell.mesh.positions.push_back(mesh.positions[static_cast<std::size_t>(
                        mesh.triangles[static_cast<std::size_t>(ti)][k])]);
                }
                corner[k] = slot;
            }
            shell.mesh.triangles.push_back(corner);
        }
        for (std::int32_t ti : shell.triangles)
            for (std::int32_t v : table.welded(mesh, static_cast<std::size_t>(ti)))
                local[static_cast<std::size_t>(v)] = -1;
    }
    for (const auto& [key, use] : table.edges) {
        MeshShell& shell = shells[static_cast<std::size_t>(
            shell_of[static_cast<std::size_t>(use.first_triangle)])];
        if (use.uses() % 2 == 1)
            ++shell.open_edges;
        else if (use.forward != use.backward)
            ++shell.inconsistent_edges;
    }
    return shells;
}

std::optional<std::size_t> orient_consistently(Mesh& mesh) {
    EdgeTable table(mesh);
    const std::size_t n = mesh.triangles.size();
    // Each triangle's turn (+1 kept, -1 turned), spread from a first triangle across every edge
    // that exactly two triangles share: across it the two must run the edge opposite ways.
    std::vector<int> turn(n, 0);
    std::vector<std::int32_t> queue;
    auto direction = [&](std::size_t t, std::int32_t a, std::int32_t b) {
        // +1 if triangle t runs the edge from its smaller vertex to its larger.
        std::array<std::int32_t, 3> v = table.welded(mesh, t);
        for (std::size_t k = 0; k < 3; ++k)
            if (v[k] == a && v[(k + 1) % 3] == b) return a < b ? 1 : -1;
        return a < b ? -1 : 1;
    };
    for (std::size_t seed = 0; seed < n; ++seed) {
        if (!table.in_shell[seed] || turn[seed] != 0) continue;
        turn[seed] = 1;
        queue.assign(1, static_cast<std::int32_t>(seed));
        while (!queue.empty()) {
            auto t = static_cast<std::size_t>(queue.back());
            queue.pop_back();
            std::array<std::int32_t, 3> v = table.welded(mesh, t);
            for (std::size_t k = 0; k < 3; ++k) {
                std::int32_t a = v[k], b = v[(k + 1) % 3];
                const EdgeUse& use = table.edges.at(edge_key(a, b));
                if (use.uses() != 2) continue;
                auto other = static_cast<std::size_t>(
                    use.first_triangle == static_cast<std::int32_t>(t) ? use.second_triangle
                                                                       : use.first_triangle);
                int want = -direction(t, a, b) * turn[t] * direction(other, a, b);
                if (turn[other] == 0) {
                    turn[other] = want;
                    queue.push_back(static_cast<std::int32_t>(other));
                } else if (turn[other] != want) {
                    return std::nullopt;  // a one-sided surface (a Moebius strip): no inside
                }
            }
        }
    }
    auto apply = [&] {
        for (std::size_t t = 0; t < n; ++t)
            if (turn[t] < 0) std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
    };
    apply();
    // Edges of more than two triangles must come out balanced too.
    EdgeTable after(mesh);
    for (const auto& [key, use] : after.edges)
        if (use.uses() % 2 == 0 && use.forward != use.backward) {
            apply();  // undone
            return std::nullopt;
        }
    return static_cast<std::size_t>(std::count(turn.begin(), turn.end(), -1));
}

void turn_inside_out(Mesh& mesh) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
    for (Vec3& n : mesh.normals) n = -n;
}

}  // namespace strahl

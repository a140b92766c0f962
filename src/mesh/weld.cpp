// Vertex welding with an open-addressing hash table on the positions' bits: a million-triangle
// STL has three million corners, and a node-based map would spend most of its time allocating.
#include "mesh/weld.h"

#include <bit>

namespace strahl {

namespace {

std::uint64_t bits(double v) {
    return std::bit_cast<std::uint64_t>(v + 0.0);  // + 0.0 turns -0 into +0
}

std::uint64_t hash(const Vec3& p) {
    std::uint64_t h = bits(p.x) * 0x9e3779b97f4a7c15ull;
    h ^= bits(p.y) * 0xc2b2ae3d27d4eb4full;
    h ^= bits(p.z) * 0x165667b19e3779f9ull;
    // The finaliser of splitmix64, so the low bits that pick the slot depend on all the input.
    h ^= h >> 31;
    h *= 0xbf58476d1ce4e5b9ull;
    h ^= h >> 29;
    return h;
}

}  // namespace

WeldMap weld_map(const std::vector<Vec3>& positions) {
    WeldMap map;
    map.index.resize(positions.size());
    std::size_t slots = std::bit_ceil(2 * positions.size() + 1);
    std::vector<std::int32_t> table(slots, -1);  // the first vertex at each distinct position
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const Vec3& p = positions[i];
        for (std::size_t s = hash(p) & (slots - 1);; s = (s + 1) & (slots - 1)) {
            std::int32_t first = table[s];
            if (first < 0) {
                table[s] = static_cast<std::int32_t>(i);
                map.index[i] = static_cast<std::int32_t>(map.kept++);
                break;
            }
            if (positions[static_cast<std::size_t>(first)] == p) {
                map.index[i] = map.index[static_cast<std::size_t>(first)];
                break;
            }
        }
    }
    return map;
}

std::size_t weld_vertices(Mesh& mesh) {
    WeldMap map = weld_map(mesh.positions);
    std::size_t removed = mesh.positions.size() - map.kept;
    if (removed == 0) return 0;
    // Kept vertices are numbered in order, so each moves to a place at or before its own.
    bool normals = mesh.normals.size() == mesh.positions.size();
    std::size_t next = 0;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        if (static_cast<std::size_t>(map.index[i]) != next) continue;
        mesh.positions[next] = mesh.positions[i];
        if (normals) mesh.normals[next] = mesh.normals[i];
        ++next;
    }
    mesh.positions.resize(map.kept);
    if (normals) mesh.normals.resize(map.kept);
    for (auto& t : mesh.triangles)
        for (std::int32_t& v : t) v = map.index[static_cast<std::size_t>(v)];
    return removed;
}

}  // namespace strahl

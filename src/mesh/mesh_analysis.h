// A triangle mesh as a solid: its volume and centroid by the divergence theorem, and whether it
// is one (every edge shared by exactly two triangles that run it in opposite directions).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/bounds.h"
#include "mesh/mesh.h"

namespace strahl {

/// The signed volume: the sum of the tetrahedra from a reference point to every triangle,
/// positive for a closed mesh wound outwards. The reference is the mean of the positions, not
/// the origin, so a small mesh far from the origin keeps its digits. Exact (up to rounding)
/// for a closed, consistently wound mesh, whatever its shape and however many shells it has;
/// overlapping shells count twice.
double divergence_volume(const Mesh& mesh);

/// The centroid of the enclosed volume, from the same tetrahedra; nothing when the volume is
/// zero.
std::optional<Vec3> divergence_centroid(const Mesh& mesh);

/// Edge-based counts, taken on the welded mesh (see weld.h), so STL files work as they are.
struct MeshTopology {
    std::size_t vertices = 0;  ///< after welding
    std::size_t welded = 0;    ///< positions merged into an equal earlier one
    std::size_t triangles = 0;
    std::size_t edges = 0;               ///< distinct undirected edges
    std::size_t open_edges = 0;          ///< used by one triangle: a hole's border
    std::size_t non_manifold_edges = 0;  ///< used by three or more
    /// Used by two triangles that run it the same way: one of them is wound inside out.
    std::size_t inconsistent_edges = 0;
    /// Zero area (collinear corners, or two corners welded together). Triangles with a repeated
    /// vertex have no edges and belong to no shell.
    std::size_t degenerate_triangles = 0;
    std::size_t shells = 0;   ///< sets of triangles connected through shared edges
    bool closed = false;      ///< triangles, and every edge used by exactly two of them
    bool consistent = false;  ///< no inconsistent edges
    Bounds bounds;            ///< of all positions

    /// Closed and consistently wound: divergence_volume is the volume it encloses.
    bool watertight() const { return closed && consistent; }
};

MeshTopology analyse_topology(const Mesh& mesh);

/// One shell: triangles connected through shared edges (after welding), as a mesh of its own.
struct MeshShell {
    Mesh mesh;  ///< the shell's triangles, in input order, over its own (welded) positions
    std::vector<std::int32_t> triangles;  ///< each one's index in the input mesh
    /// Edges used by an odd number of the shell's triangles: a hole's border, or a fin. A shell
    /// without them is closed.
    std::size_t open_edges = 0;
    /// Edges used by an even number, but not as often each way: wound inconsistently.
    std::size_t inconsistent_edges = 0;

    bool closed() const { return open_edges == 0; }
};

/// The mesh's shells, in the order of their first triangles. Triangles with a repeated vertex
/// belong to none.
std::vector<MeshShell> split_shells(const Mesh& mesh);

/// Turns triangles so that every edge two triangles share is run both ways, starting from the
/// first triangle of each shell (its winding wins). Returns how many were turned, or nothing if
/// the surface cannot be wound consistently (it is one-sided, or edges of more triangles stay
/// unbalanced); then the mesh is left as it was.
std::optional<std::size_t> orient_consistently(Mesh& mesh);

/// Every triangle turned round (and the vertex normals with them): an inside-out shell the right
/// way round.
void turn_inside_out(Mesh& mesh);

}  // namespace strahl

// Meshes in scenes: a mesh file's triangles added as primitives (moved by a transform, shaded
// smooth by the file's normals or by normals computed within an angle), and a bare mesh file
// made into a scene that frames it, with a default material and light.
#pragma once

#include <optional>
#include <string>

#include "core/affine.h"
#include "mesh/mesh.h"
#include "scene/scene.h"

namespace strahl {

struct MeshPlacement {
    std::string name;  ///< the primitives' label ("" if none)
    SourceLoc loc;     ///< the statement that placed it
    int material = 0;
    std::optional<Affine> to_world;
    /// Smooth shading: vertex normals averaged over the faces within this angle (degrees) of
    /// each face; none: the file's normals if it has them, else flat.
    std::optional<double> smooth_degrees;
    int threads = 1;  ///< workers for the mesh's tree (0: all cores)
};

/// Appends the mesh to the scene as one TriangleMesh primitive and records the mesh (in world
/// coordinates) in scene.meshes, for volume mode's checks.
void add_mesh(Scene& scene, Mesh mesh, const MeshPlacement& placement);

/// A scene of one mesh file (.obj .stl .ply .off): the mesh in a neutral material, a camera
/// looking at it from the front, above and to the right, a light beside the camera.
/// Its tree is built on `threads` workers (0: all cores).
Scene scene_from_mesh_file(const std::string& path, int threads = 1);

bool is_mesh_file(const std::string& path);

}  // namespace strahl

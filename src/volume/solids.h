// What volume mode measures of a scene: its solids, and the closed shells its surfaces form.
// Only a closed shell encloses a volume, so lone triangles and polygons are joined into shells by
// the edges they share (as a mesh's triangles are), and meshes are taken shell by shell; a closed
// shell is measured, wound outwards, and an open one is left out, with the reason.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/diag.h"
#include "scene/scene.h"

namespace strahl {

/// A part of the scene volume mode cannot measure, and why.
struct LeftOut {
    std::string what;  ///< "the plane at a.scene:3:1", "3 surfaces (the first, a triangle at ...)"
    std::string reason;          ///< "a half-space has no finite volume"
    SourceLoc loc;               ///< the statement of the (first) primitive
    std::size_t surfaces = 0;    ///< triangles and polygons, or a mesh's triangles, left out
    std::size_t open_edges = 0;  ///< edges of one surface only (or an odd number of them)
};

/// A closed shell whose winding was mended before it was measured.
struct Mended {
    std::string what;  ///< as LeftOut::what
    std::string how;   ///< "it was inside out (wound inwards): measured the right way round"
    SourceLoc loc;
};

struct SolidSelection {
    /// The primitives to measure: solids as the scene has them, a mesh of one closed shell wound
    /// outwards as it is, and every other closed shell as a mesh of its own (at the statement of
    /// its mesh or first surface). Bare surfaces are only ever met inside these meshes, which
    /// count a crossing several triangles report at one edge once.
    Scene scene;
    /// For each primitive measured, the index of its (first) primitive in the input scene.
    std::vector<std::size_t> source;
    std::vector<LeftOut> left_out;
    std::vector<Mended> mended;
    /// Solids that are empty (an intersection whose parts' boxes do not overlap): volume 0,
    /// known without a ray.
    std::vector<std::string> empty;
    /// Solids without a finite box, which no volume can be given: volume mode refuses them (at
    /// the first one's statement), the preview's thickness map leaves them out.
    std::vector<InputError> unbounded;
};

/// Leaves out planes (a half-space), open cylinders and cones, and open shells; an empty result
/// is for the caller to refuse.
SolidSelection select_solids(const Scene& scene);

/// A surface's triangles (a triangle, a polygon cut along its diagonals, a mesh), moved or not,
/// in world coordinates and facing as the surface does: three corners each, not welded.
Mesh surface_triangles(const Shape& shape);

/// Whether the point lies inside the solid or closed shell (inside out or not): the winding of
/// its crossings before the point, along a line through it, is not zero.
bool contains(const Shape& shape, const Vec3& point);

/// "'name'" for a named primitive, or "the sphere at a.scene:3:1".
std::string describe_primitive(const Primitive& p);
/// "the cylinder 'pipe'" or "the cylinder at a.scene:3:1", with `adjective` ("open ") before
/// the kind: the kind said once, named or not.
std::string describe_kind(const Primitive& p, const char* adjective = "");

}  // namespace strahl

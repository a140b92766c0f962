// A triangle mesh as one shape with a BVH of its own, so a model of a million triangles is a
// single primitive of the scene: about 100 bytes per triangle instead of a 160-byte Shape slot
// per triangle, twice over. Like a lone triangle it is a surface, not a solid: a closed mesh
// counts as a solid through the winding of its crossings.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "accel/bvh_tree.h"
#include "core/bounds.h"
#include "core/range.h"
#include "core/ray.h"
#include "core/zeroed_pages.h"
#include "geometry/crossing.h"
#include "geometry/on_surface.h"
#include "geometry/triangle.h"

namespace strahl {

/// The shape's data, shared (read-only) by every copy of the shape.
struct MeshGeometry {
    /// The corners of each triangle, counter-clockwise from outside, in the BVH's leaf order:
    /// a leaf's triangles lie side by side in memory.
    BigArray<std::array<Vec3, 3>> corners;
    /// Unit normals at the corners for smooth shading, in the same order; empty for a flat
    /// mesh. A triangle with a zero normal at any corner is shaded flat.
    BigArray<std::array<Vec3, 3>> normals;
    /// Each triangle's index in the input, for messages: Hit::element is the leaf-order index.
    std::vector<std::int32_t> input_index;
    BvhTree bvh;  ///< order[] is the identity: the corners are stored in leaf order already
    Bounds box;
};

struct TriangleMesh {
    std::shared_ptr<const MeshGeometry> geometry;
};

/// Builds the mesh's BVH (on `threads` workers, 0: all cores; the same tree for any number) and
/// stores its triangles in leaf order. `normals` is empty or has one entry per triangle. Both
/// are taken by value: moved in, each is freed as soon as it is copied into leaf order.
TriangleMesh make_triangle_mesh(std::vector<std::array<Vec3, 3>> corners,
                                std::vector<std::array<Vec3, 3>> normals, int threads = 1);

/// The nearest triangle hit within `range`; Hit::element names the triangle.
std::optional<Hit> first_hit(const TriangleMesh& mesh, const Ray& ray, Range range);
/// Every crossing of the line, in increasing t. A line through an edge or a vertex meets every
/// triangle there (the test is watertight): coincident crossings of one kind count once, and
/// entries and exits at one point (a line grazing an edge or a corner) become a touch.
void crossings(const TriangleMesh& mesh, const Ray& line, CrossingList& out);
/// The same for a packet of lines walking the mesh's tree together (traverse_packet): line r
/// (bit r of `mask`; `tests[r]` is RayBoxTest(lines[r])) appends its crossings to *out[r],
/// exactly as crossings(mesh, lines[r], *out[r]) would.
struct RayBoxTest;
void crossings(const TriangleMesh& mesh, const RayBoxTest* tests, const Ray* lines, unsigned mask,
               CrossingList* const* out);
/// The point projected onto triangle `element`'s plane and its geometric unit normal. Without
/// a triangle (-1), the nearest one is searched for (the ray explainer's crossings).
OnSurface surface_at(const TriangleMesh& mesh, const Vec3& p, Part part, int element);
/// The interpolated corner normal of triangle `element` at p, or its geometric normal.
Vec3 shading_normal(const TriangleMesh& mesh, const Vec3& p, int element);
Bounds bounds(const TriangleMesh& mesh);

/// The triangle `element` (leaf order) as a Triangle, normals included.
Triangle triangle_of(const TriangleMesh& mesh, int element);

}  // namespace strahl

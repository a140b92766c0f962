// Triangle, optionally with a normal at each vertex for smooth shading. A surface, not a solid:
// its crossings are marked entering or exiting by the side the line comes from (the vertices run
// counter-clockwise seen from outside, the right-hand rule), so closed meshes count as solids.
#pragma once

#include <optional>

#include "core/bounds.h"
#include "core/range.h"
#include "core/ray.h"
#include "geometry/crossing.h"
#include "geometry/on_surface.h"

namespace strahl {

struct Triangle {
    Vec3 v0{0.0}, v1{1.0, 0.0, 0.0}, v2{0.0, 1.0, 0.0};
    /// Vertex normals (unit), used for shading when has_normals is set.
    Vec3 n0{0.0}, n1{0.0}, n2{0.0};
    bool has_normals = false;
};

/// The ray sheared and scaled so that it runs along +z from the origin, the first step of the
/// watertight test below. Computed once per ray, it is shared by every triangle of a mesh.
struct ShearedRay {
    Vec3 origin;
    int kx = 0, ky = 1, kz = 2;  ///< kz: the direction's largest axis
    double sx = 0.0, sy = 0.0, sz = 0.0;
    bool valid = false;  ///< false for a zero direction, which meets nothing
};
ShearedRay shear(const Ray& ray);

struct TriangleHit {
    double t;
    double det;  ///< its sign says which side the ray comes from (negative: against the normal)
    /// Met exactly on an edge or a corner, where the triangles that share it are met as well.
    bool on_border = false;
};
/// The watertight test against the triangle (v0, v1, v2), counter-clockwise from outside.
std::optional<TriangleHit> intersect(const ShearedRay& ray, const Vec3& v0, const Vec3& v1,
                                     const Vec3& v2);

/// Watertight ray–triangle intersection (Woop, Benthin and Wald, "Watertight Ray/Triangle
/// Intersection", JCGT 2013): a ray through an edge or a vertex shared by two triangles hits at
/// least one of them, never slipping through the crack between.
std::optional<Hit> first_hit(const Triangle& tri, const Ray& ray, Range range);
void crossings(const Triangle& tri, const Ray& line, CrossingList& out);
/// The point projected onto the triangle's plane and the geometric unit normal (v1-v0)×(v2-v0).
OnSurface surface_at(const Triangle& tri, const Vec3& p, Part part);
/// The interpolated vertex normal at p (or the geometric normal without vertex normals).
Vec3 shading_normal(const Triangle& tri, const Vec3& p);
Bounds bounds(const Triangle& tri);

/// Twice the triangle's area; zero for a degenerate triangle.
double double_area(const Triangle& tri);

}  // namespace strahl

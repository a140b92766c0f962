// Placing a shape by an affine map: rays in, surface points and normals out.
#include "geometry/transformed.h"

#include "geometry/shape.h"

namespace strahl {

namespace {

Ray to_local(const Transformed& t, const Ray& ray) {
    return {t.to_local.point(ray.origin), t.to_local.vector(ray.dir)};
}

}  // namespace

Shape transformed(const Shape& shape, const Affine& to_world) {
    if (const auto* placed = std::get_if<Transformed>(&shape))
        return Transformed{placed->to_local * inverse(to_world), placed->shape};
    return Transformed{inverse(to_world), std::make_shared<const Shape>(shape)};
}

Affine to_world(const Transformed& t) {
    return inverse(t.to_local);
}

std::optional<Hit> first_hit(const Transformed& t, const Ray& ray, Range range) {
    return first_hit(*t.shape, to_local(t, ray), range);
}

void crossings(const Transformed& t, const Ray& line, CrossingList& out) {
    crossings(*t.shape, to_local(t, line), out);
}

OnSurface surface_at(const Transformed& t, const Vec3& p, Part part, int leaf) {
    const OnSurface local = surface_at(*t.shape, t.to_local.point(p), part, leaf);
    OnSurface at;
    at.point = to_world(t).point(local.point);
    // Tangents map by to_world's linear part L⁻¹; n·L·(L⁻¹v) = 0 keeps Lᵀn normal to them.
    at.normal = glm::normalize(glm::transpose(t.to_local.linear) * local.normal);
    return at;
}

Bounds bounds(const Transformed& t) {
    Bounds local = bounds(*t.shape);
    if (local.empty()) return local;
    Affine w = to_world(t);
    if (!local.finite()) {
        // Interval arithmetic, axis by axis: an infinite extent spreads only to the world axes
        // the map sends it to, so an axis-aligned infinite cylinder moved or scaled keeps its
        // finite sides.
        Bounds world{w.offset, w.offset};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                double m = w.linear[j][i];  // row i, column j (GLM is column-major)
                if (m == 0.0) continue;
                world.lo[i] += m > 0.0 ? m * local.lo[j] : m * local.hi[j];
                world.hi[i] += m > 0.0 ? m * local.hi[j] : m * local.lo[j];
            }
        return world;
    }
    Bounds world;
    for (const Vec3& corner : local.corners()) world.expand(w.point(corner));
    return world;
}

}  // namespace strahl

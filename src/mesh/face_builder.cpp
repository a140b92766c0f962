// Faces to triangles: fans while reading, ear clipping at the end.
#include "mesh/face_builder.h"

#include "geometry/polygon.h"

namespace strahl {

void FaceBuilder::add(Mesh& mesh, std::span<const std::int32_t> corners) {
    if (corners.size() > 3) {
        polygons_.push_back({mesh.triangles.size(), corners_.size(), corners.size()});
        corners_.insert(corners_.end(), corners.begin(), corners.end());
    }
    for (std::size_t i = 1; i + 1 < corners.size(); ++i)
        mesh.triangles.push_back({corners[0], corners[i], corners[i + 1]});
}

void FaceBuilder::finish(Mesh& mesh) {
    std::vector<Vec3> outline;
    for (const Polygon& p : polygons_) {
        const std::int32_t* c = corners_.data() + p.first_corner;
        outline.clear();
        for (std::size_t k = 0; k < p.corners; ++k)
            outline.push_back(mesh.positions[static_cast<std::size_t>(c[k])]);
        // triangulate() always gives n − 2 triangles: the fan's slots take them in order.
        std::size_t slot = p.first_triangle;
        for (const auto& [a, b, d] : triangulate(outline))
            mesh.triangles[slot++] = {c[a], c[b], c[d]};
    }
    polygons_.clear();
    corners_.clear();
}

}  // namespace strahl

// Faces of any number of corners into a mesh's triangles. A triangle is kept as it is; a face of
// n > 3 corners becomes n − 2 triangles cut along its own diagonals (ear clipping, as NFF
// polygons are), so a concave face keeps its notch. The cut needs the corners' positions, and a
// PLY file may list its faces before its vertices: faces are placed as fans when read and cut
// once every position is known.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "mesh/mesh.h"

namespace strahl {

class FaceBuilder {
public:
    /// Appends the face's triangles to mesh.triangles, in the face's winding.
    void add(Mesh& mesh, std::span<const std::int32_t> corners);
    /// Cuts every face of more than three corners along its own diagonals, in place of its
    /// fan. Every corner index must name a position by now.
    void finish(Mesh& mesh);

private:
    struct Polygon {
        std::size_t first_triangle = 0;
        std::size_t first_corner = 0;
        std::size_t corners = 0;
    };
    std::vector<Polygon> polygons_;
    std::vector<std::int32_t> corners_;
};

}  // namespace strahl

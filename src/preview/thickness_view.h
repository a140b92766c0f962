// The volume thickness map through the preview's camera (key V): the solids volume mode would
// measure, each pixel's colour the length of its ray inside them (src/volume/thickness_map.h).
#pragma once

#include <vector>

#include "core/image.h"
#include "intersect/scene_bvh.h"
#include "scene/scene.h"

namespace strahl {

/// The solids and closed shells of a scene, chosen as `strahl volume` chooses them
/// (volume/solids.h: planes, unbounded and open shapes, open shells left out), with their BVH.
struct MapSolids {
    Scene scene;
    Bvh bvh;
};

/// Picks the solids; none at all leaves solids.scene.primitives empty.
MapSolids map_solids(const Scene& scene);

struct ThicknessPicture {
    Image image;  ///< the colour-mapped map with its scale bar (volume/map_image.h)
    double max = 0.0;
};

/// The map seen through `camera` with an image of width × height pixels, one ray per pixel.
ThicknessPicture thickness_picture(const MapSolids& solids, const Camera& camera, int width,
                                   int height, int threads);

}  // namespace strahl

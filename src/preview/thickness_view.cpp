// Choosing the solids and casting the map from the camera.
#include "preview/thickness_view.h"

#include <algorithm>

#include "volume/map_image.h"
#include "volume/solids.h"
#include "volume/thickness_map.h"
#include "volume/view.h"

namespace strahl {

MapSolids map_solids(const Scene& scene) {
    // What `strahl volume` measures; an unbounded solid, which it refuses, is only left out.
    MapSolids solids;
    solids.scene = std::move(select_solids(scene).scene);
    solids.bvh = build_bvh(solids.scene.primitives);
    return solids;
}

ThicknessPicture thickness_picture(const MapSolids& solids, const Camera& camera, int width,
                                   int height, int threads) {
    MeasuredSolids measured{solids.scene, solids.bvh, {}};
    VolumeView view = scene_camera_view(camera, width, height);
    ThicknessMap map =
        thickness_map(measured, view, std::max(width, height), InsideRule::winding, threads);
    return {map_image(map), map.max};
}

}  // namespace strahl

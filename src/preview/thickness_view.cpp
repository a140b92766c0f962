// Choosing the solids and casting the map from the camera.
#include "preview/thickness_view.h"

#include <algorithm>

#include "volume/map_image.h"
#include "volume/thickness_map.h"
#include "volume/view.h"

namespace strahl {

MapSolids map_solids(const Scene& scene) {
    // The same rule as select_solids in volume/measure.cpp, which is private to it; here a
    // left-out shape needs no note, and an unbounded one is skipped instead of an error.
    MapSolids solids;
    solids.scene.source = scene.source;
    for (const Primitive& p : scene.primitives) {
        bool is_surface = is_bare_surface(p.shape);
        if (std::holds_alternative<Plane>(p.shape) || !bounds(p.shape).finite()) continue;
        if (!is_surface && !is_solid(p.shape)) continue;
        solids.scene.primitives.push_back(p);
        solids.surface.push_back(is_surface);
    }
    solids.bvh = build_bvh(solids.scene.primitives);
    return solids;
}

ThicknessPicture thickness_picture(const MapSolids& solids, const Camera& camera, int width,
                                   int height, int threads) {
    MeasuredSolids measured{solids.scene, solids.bvh, solids.surface};
    VolumeView view = scene_camera_view(camera, width, height);
    ThicknessMap map =
        thickness_map(measured, view, std::max(width, height), InsideRule::winding, threads);
    return {map_image(map), map.max};
}

}  // namespace strahl

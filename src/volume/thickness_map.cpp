// One ray per map pixel, its inside length.
#include "volume/thickness_map.h"

#include <algorithm>
#include <cmath>

#include "core/cancel.h"
#include "core/parallel.h"
#include "intersect/queries.h"

namespace strahl {

ThicknessMap thickness_map(const MeasuredSolids& solids, const VolumeView& view, int longer_side,
                           InsideRule rule, int threads, const std::atomic<bool>* cancel) {
    ThicknessMap map;
    double pitch = 2.0 * std::max(view.half_width, view.half_height) / longer_side;
    map.width = std::max(1, static_cast<int>(std::lround(2.0 * view.half_width / pitch)));
    map.height = std::max(1, static_cast<int>(std::lround(2.0 * view.half_height / pitch)));
    map.values.assign(static_cast<size_t>(map.width) * static_cast<size_t>(map.height), 0.0);
    const int workers = worker_count(threads);
    std::vector<CrossingList> crossings(static_cast<size_t>(workers));
    std::vector<LineSegments> lines(static_cast<size_t>(workers));
    parallel_for(static_cast<size_t>(map.height), threads, [&](size_t y, int worker) {
        throw_if_cancelled(cancel);
        CrossingList& c = crossings[static_cast<size_t>(worker)];
        LineSegments& line = lines[static_cast<size_t>(worker)];
        double wy = view.half_height - (static_cast<double>(y) + 0.5) * pitch;
        for (int x = 0; x < map.width; ++x) {
            double wx = -view.half_width + (x + 0.5) * pitch;
            Ray ray = view.projection == VolumeProjection::parallel
                          ? Ray{view.origin + wx * view.right + wy * view.up, view.forward}
                          : Ray{view.origin, view.forward + wx * view.right + wy * view.up};
            all_crossings(solids.scene, &solids.bvh, ray, c);
            inside_segments(c, rule, solids.surface_prim, line);
            double length = 0.0;
            if (!line.open_end)
                for (const Segment& s : line.inside) length += s.t_out - s.t_in;
            map.values[y * static_cast<size_t>(map.width) + static_cast<size_t>(x)] =
                length * glm::length(ray.dir);
        }
    });
    for (double v : map.values) map.max = std::max(map.max, v);
    return map;
}

}  // namespace strahl

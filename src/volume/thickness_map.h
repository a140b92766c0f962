// The picture of what the volume rays saw: for each pixel of a view, the length of the line
// inside the solids, on a regular grid over the window (parallel) or the image (central).
#pragma once

#include <atomic>
#include <vector>

#include "volume/estimate.h"

namespace strahl {

struct ThicknessMap {
    int width = 0;
    int height = 0;
    std::vector<double> values;  ///< width·height lengths, rows top to bottom
    double max = 0.0;
};

/// The map with `longer_side` pixels along the view's longer side; pixels square. Throws
/// Cancelled once `cancel` is set (polled before each row).
ThicknessMap thickness_map(const MeasuredSolids& solids, const VolumeView& view, int longer_side,
                           InsideRule rule, int threads, const std::atomic<bool>* cancel = nullptr);

}  // namespace strahl

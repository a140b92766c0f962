// The refinement steps of the preview: a coarse image at once, then the full size at one sample
// per pixel, then the scene's samples per pixel. Each step renders from scratch (the sample
// patterns of different counts do not nest), so the last step is exactly `strahl render`.
#pragma once

#include <vector>

#include "scene/scene.h"

namespace strahl {

/// The coarse step renders this many times fewer pixels along each side.
inline constexpr int kCoarseDivisor = 8;

struct Pass {
    int width = 0;
    int height = 0;
    int samples = 1;
};

/// The render's steps for these image settings, smallest first; steps that would repeat the
/// previous one (a tiny image, one sample per pixel) are left out.
std::vector<Pass> render_passes(const ImageSettings& image);

/// The thickness map's steps: coarse, then one ray per pixel of the full image.
std::vector<Pass> map_passes(const ImageSettings& image);

}  // namespace strahl

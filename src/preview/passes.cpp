// Choosing the refinement steps.
#include "preview/passes.h"

namespace strahl {

namespace {

Pass coarse(const ImageSettings& image) {
    auto shrink = [](int side) { return (side + kCoarseDivisor - 1) / kCoarseDivisor; };
    return {shrink(image.width), shrink(image.height), 1};
}

void add(std::vector<Pass>& passes, const Pass& p) {
    if (!passes.empty()) {
        const Pass& last = passes.back();
        if (last.width == p.width && last.height == p.height && last.samples == p.samples) return;
    }
    passes.push_back(p);
}

}  // namespace

std::vector<Pass> render_passes(const ImageSettings& image) {
    std::vector<Pass> passes;
    add(passes, coarse(image));
    add(passes, {image.width, image.height, 1});
    add(passes, {image.width, image.height, image.samples});
    return passes;
}

std::vector<Pass> map_passes(const ImageSettings& image) {
    std::vector<Pass> passes;
    add(passes, coarse(image));
    add(passes, {image.width, image.height, 1});
    return passes;
}

}  // namespace strahl

// The thickness map as a picture: lengths colour-mapped (viridis, zero in near-black) beside a
// scale bar with labelled ticks, ready for any image format strahl writes.
#pragma once

#include "core/image.h"
#include "volume/thickness_map.h"

namespace strahl {

/// A linear RGB image (the writer encodes sRGB): the map, and to its right the colour bar from
/// 0 to the map's largest length.
Image map_image(const ThicknessMap& map);

}  // namespace strahl

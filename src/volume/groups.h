// Solids whose boxes overlap, joined into groups: volume mode fits a window to each group, so a
// small solid far from a large one is not left between the rays of one wide window.
#pragma once

#include <cstddef>
#include <vector>

#include "scene/scene.h"

namespace strahl {

/// The groups as lists of indices into `solids`, each list in increasing order and the groups
/// in the order of their first solid. Boxes that touch overlap.
std::vector<std::vector<std::size_t>> overlap_groups(const Primitives& solids);

}  // namespace strahl

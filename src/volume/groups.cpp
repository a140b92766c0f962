// Grouping by a sweep along the axis the solids spread most along, joining overlaps with
// union-find: a row of thousands of solids costs a sort, not every pair.
#include "volume/groups.h"

#include <algorithm>
#include <numeric>

namespace strahl {

std::vector<std::vector<std::size_t>> overlap_groups(const Primitives& solids) {
    const std::size_t n = solids.size();
    std::vector<Bounds> boxes(n);
    Bounds all;
    for (std::size_t i = 0; i < n; ++i) {
        boxes[i] = bounds(solids[i].shape);
        all.expand(boxes[i]);
    }
    Vec3 spread = all.extent();
    const int axis =
        spread.x >= spread.y ? (spread.x >= spread.z ? 0 : 2) : (spread.y >= spread.z ? 1 : 2);

    std::vector<std::size_t> parent(n);
    std::iota(parent.begin(), parent.end(), std::size_t{0});
    auto find = [&](std::size_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return boxes[a].lo[axis] < boxes[b].lo[axis] ||
               (boxes[a].lo[axis] == boxes[b].lo[axis] && a < b);
    });
    // The boxes whose extent along the axis reaches the sweep's position.
    std::vector<std::size_t> active;
    for (std::size_t i : order) {
        const double at = boxes[i].lo[axis];
        active.erase(std::remove_if(active.begin(), active.end(),
                                    [&](std::size_t a) { return boxes[a].hi[axis] < at; }),
                     active.end());
        for (std::size_t a : active)
            if (boxes[a].overlaps(boxes[i])) {
                std::size_t ra = find(a), ri = find(i);
                if (ra != ri) parent[std::max(ra, ri)] = std::min(ra, ri);
            }
        active.push_back(i);
    }
    std::vector<std::vector<std::size_t>> groups;
    std::vector<std::size_t> group_of(n, n);
    for (std::size_t i = 0; i < n; ++i) {
        std::size_t root = find(i);
        if (group_of[root] == n) {
            group_of[root] = groups.size();
            groups.emplace_back();
        }
        groups[group_of[root]].push_back(i);
    }
    return groups;
}

}  // namespace strahl

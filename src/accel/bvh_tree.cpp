// Building a BVH over boxes: binned surface area heuristic, flattened depth first, packed in
// pairs and collapsed to octs.
#include "accel/bvh_tree.h"

#include <algorithm>
#include <array>
#include <chrono>

#include "core/parallel.h"
#include "core/zeroed_pages.h"

namespace strahl {

namespace {

constexpr int kBins = 16;

/// Below this depth the SAH decides; deeper, splits are at the median, which bounds the depth
/// (and the traversal stack) for any input.
constexpr int kMaxSahDepth = 48;

struct Item {
    Bounds box;
    Vec3 centroid;
    std::int32_t index;
};

/// The build's copy of the boxes.
using Items = BigArray<Item>;

/// What becomes of the node over items[begin, end): its box, and either a leaf or a split at
/// `mid` (the items reordered so that the children hold [begin, mid) and [mid, end)).
struct Decision {
    Bounds box;
    bool leaf = false;
    size_t mid = 0;
};

/// Fewest items of a node whose boxes and bins are gathered on several workers: a few passes
/// over this many items outweigh handing them out.
constexpr size_t kMinParallelItems = 1 << 16;

/// Runs `fn(part, first, last)` for `parts` consecutive slices of [begin, end) on `threads`
/// workers.
template <class Fn>
void for_slices(size_t begin, size_t end, size_t parts, int threads, const Fn& fn) {
    parallel_for(parts, threads, [&](size_t part, int) {
        const size_t n = end - begin;
        fn(part, begin + n * part / parts, begin + n * (part + 1) / parts);
    });
}

/// The boxes and counts of the items in each of the kBins bins along each axis.
struct Bins {
    std::array<std::array<Bounds, kBins>, 3> box;
    std::array<std::array<size_t, kBins>, 3> count{};
};

/// Decides the node over items[begin, end), gathering boxes and bins on `threads` workers when
/// there are many items. Slices are folded in order with the serial fold's min and max (each
/// keeps the first of equal values), so the boxes are the serial ones to the bit, signed
/// zeros included, and the counts are exact.
Decision decide(Items& items, size_t begin, size_t end, int depth, double traversal_cost,
                int threads = 1) {
    Decision d;
    Bounds centroids;
    const size_t parts = end - begin >= kMinParallelItems && threads != 1
                             ? 4 * static_cast<size_t>(worker_count(threads))
                             : 1;
    if (parts == 1) {
        for (size_t i = begin; i < end; ++i) {
            d.box.expand(items[i].box);
            centroids.expand(items[i].centroid);
        }
    } else {
        std::vector<Bounds> boxes(parts), centres(parts);
        for_slices(begin, end, parts, threads, [&](size_t part, size_t first, size_t last) {
            for (size_t i = first; i < last; ++i) {
                boxes[part].expand(items[i].box);
                centres[part].expand(items[i].centroid);
            }
        });
        for (size_t p = 0; p < parts; ++p) {
            d.box.expand(boxes[p]);
            centroids.expand(centres[p]);
        }
    }
    const Bounds& box = d.box;
    size_t n = end - begin;
    if (n == 1) {
        d.leaf = true;
        return d;
    }

    size_t mid = begin;
    int axis = 0;
    Vec3 extent = centroids.extent();
    if (extent.y > extent[axis]) axis = 1;
    if (extent.z > extent[axis]) axis = 2;

    Vec3 scales{0.0};
    for (int a = 0; a < 3; ++a)
        if (extent[a] > 0.0) scales[a] = kBins / extent[a];
    // The bins along every axis with extent, in one pass over the items.
    auto fill = [&](Bins& bins, size_t first, size_t last) {
        for (size_t i = first; i < last; ++i)
            for (int a = 0; a < 3; ++a) {
                if (!(extent[a] > 0.0)) continue;
                int b = static_cast<int>((items[i].centroid[a] - centroids.lo[a]) * scales[a]);
                b = std::clamp(b, 0, kBins - 1);
                bins.box[static_cast<size_t>(a)][static_cast<size_t>(b)].expand(items[i].box);
                ++bins.count[static_cast<size_t>(a)][static_cast<size_t>(b)];
            }
    };

    if (depth < kMaxSahDepth && extent[axis] > 0.0) {
        // Binned SAH over all three axes.
        double best_cost = kInfinity;
        int best_axis = -1, best_split = 0;
        Bins bins;
        if (parts == 1) {
            fill(bins, begin, end);
        } else {
            std::vector<Bins> slices(parts);
            for_slices(begin, end, parts, threads, [&](size_t part, size_t first, size_t last) {
                fill(slices[part], first, last);
            });
            for (const Bins& slice : slices)
                for (size_t a = 0; a < 3; ++a)
                    for (size_t b = 0; b < kBins; ++b) {
                        bins.box[a][b].expand(slice.box[a][b]);
                        bins.count[a][b] += slice.count[a][b];
                    }
        }
        for (int a = 0; a < 3; ++a) {
            if (!(extent[a] > 0.0)) continue;
            const auto& bin_box = bins.box[static_cast<size_t>(a)];
            const auto& bin_count = bins.count[static_cast<size_t>(a)];
            // Sweep from the right, then from the left.
            std::array<double, kBins> right_area{};
            std::array<size_t, kBins> right_count{};
            Bounds acc;
            size_t cnt = 0;
            for (int b = kBins - 1; b > 0; --b) {
                acc.expand(bin_box[static_cast<size_t>(b)]);
                cnt += bin_count[static_cast<size_t>(b)];
                right_area[static_cast<size_t>(b)] = surface_area(acc);
                right_count[static_cast<size_t>(b)] = cnt;
            }
            acc = Bounds{};
            cnt = 0;
            for (int b = 0; b < kBins - 1; ++b) {
                acc.expand(bin_box[static_cast<size_t>(b)]);
                cnt += bin_count[static_cast<size_t>(b)];
                size_t rc = right_count[static_cast<size_t>(b + 1)];
                if (cnt == 0 || rc == 0) continue;
                double cost = surface_area(acc) * static_cast<double>(cnt) +
                              right_area[static_cast<size_t>(b + 1)] * static_cast<double>(rc);
                if (cost < best_cost) {
                    best_cost = cost;
                    best_axis = a;
                    best_split = b;
                }
            }
        }
        double area = surface_area(box);
        double leaf_cost = static_cast<double>(n);
        double split_cost = traversal_cost + (area > 0.0 ? best_cost / area : kInfinity);
        if (best_axis >= 0 && n <= static_cast<size_t>(kMaxLeafSize) && leaf_cost <= split_cost) {
            d.leaf = true;
            return d;
        }
        if (best_axis >= 0) {
            axis = best_axis;
            double scale = scales[axis];
            auto it = std::partition(
                items.begin() + static_cast<std::ptrdiff_t>(begin),
                items.begin() + static_cast<std::ptrdiff_t>(end), [&](const Item& item) {
                    int b = static_cast<int>((item.centroid[axis] - centroids.lo[axis]) * scale);
                    return std::clamp(b, 0, kBins - 1) <= best_split;
                });
            mid = static_cast<size_t>(it - items.begin());
        }
    } else if (n <= static_cast<size_t>(kMaxLeafSize)) {
        d.leaf = true;
        return d;
    }
    if (mid == begin || mid == end) {
        // No useful SAH split (coincident centroids, or too deep): halve at the median.
        mid = begin + n / 2;
        std::nth_element(
            items.begin() + static_cast<std::ptrdiff_t>(begin),
            items.begin() + static_cast<std::ptrdiff_t>(mid),
            items.begin() + static_cast<std::ptrdiff_t>(end),
            [&](const Item& x, const Item& y) { return x.centroid[axis] < y.centroid[axis]; });
    }
    d.mid = mid;
    return d;
}

/// A subtree built on its own: its nodes depth first with offsets into its own arrays.
struct Subtree {
    BigArray<BvhNode> nodes;
    BigArray<std::int32_t> order;
    int depth = 0;
};

struct SerialBuilder {
    Items& items;
    Subtree& out;
    double traversal_cost;

    /// Builds the subtree of items[begin, end) into a new node; returns the subtree's depth.
    int build(size_t begin, size_t end, int depth) {
        const auto node = out.nodes.size();
        out.nodes.emplace_back();
        const Decision d = decide(items, begin, end, depth, traversal_cost);
        out.nodes[node].box = d.box;
        if (d.leaf) {
            out.nodes[node].offset = static_cast<std::int32_t>(out.order.size());
            out.nodes[node].count = static_cast<std::uint16_t>(end - begin);
            for (size_t i = begin; i < end; ++i) out.order.push_back(items[i].index);
            return 1;
        }
        int left_depth = build(begin, d.mid, depth + 1);
        out.nodes[node].offset = static_cast<std::int32_t>(out.nodes.size());
        int right_depth = build(d.mid, end, depth + 1);
        return 1 + std::max(left_depth, right_depth);
    }
};

/// Fewest items in a subtree built as a task of its own: below this a task costs more to hand
/// over than it saves.
constexpr size_t kMinTaskItems = 4096;

/// The top of the tree, decided node by node on the calling thread, down to ranges small
/// enough to be tasks; then the tasks' subtrees are built in parallel and everything flattened
/// in the serial build's depth-first order. Each node's split depends only on its own items,
/// so the tree is the serial one, node for node, whatever the tasks.
struct ParallelBuilder {
    /// One entry of the top in depth-first order: an interior node (followed by its two
    /// children's entries), or a task's range.
    struct Entry {
        bool task = false;
        Bounds box;
        size_t begin = 0, end = 0;
        int depth = 0;
    };
    Items& items;
    double traversal_cost;
    size_t grain;
    int threads;
    std::vector<Entry> top;

    void plan(size_t begin, size_t end, int depth) {
        if (end - begin <= grain) {
            top.push_back({true, {}, begin, end, depth});
            return;
        }
        // More than kMaxLeafSize items and one: never a leaf.
        const Decision d = decide(items, begin, end, depth, traversal_cost, threads);
        top.push_back({false, d.box, begin, end, depth});
        plan(begin, d.mid, depth + 1);
        plan(d.mid, end, depth + 1);
    }

    /// Appends the entry at top[at] and its descendants to `bvh`; returns its depth.
    int flatten(size_t& at, std::vector<Subtree>& tasks, size_t& next_task, BvhTree& bvh) {
        const Entry& e = top[at++];
        if (e.task) {
            Subtree& t = tasks[next_task++];
            const auto node_base = static_cast<std::int32_t>(bvh.nodes.size());
            const auto order_base = static_cast<std::int32_t>(bvh.order.size());
            for (BvhNode n : t.nodes) {
                n.offset += n.count > 0 ? order_base : node_base;
                bvh.nodes.push_back(n);
            }
            bvh.order.insert(bvh.order.end(), t.order.begin(), t.order.end());
            const int depth = t.depth;
            t = Subtree{};  // its memory back before the next task's is copied
            return depth;
        }
        const auto node = bvh.nodes.size();
        bvh.nodes.push_back({e.box, 0, 0});
        int left_depth = flatten(at, tasks, next_task, bvh);
        bvh.nodes[node].offset = static_cast<std::int32_t>(bvh.nodes.size());
        int right_depth = flatten(at, tasks, next_task, bvh);
        return 1 + std::max(left_depth, right_depth);
    }

    int build(BvhTree& bvh) {
        plan(0, items.size(), 0);
        std::vector<size_t> task_entries;
        for (size_t i = 0; i < top.size(); ++i)
            if (top[i].task) task_entries.push_back(i);
        std::vector<Subtree> tasks(task_entries.size());
        parallel_for(task_entries.size(), threads, [&](size_t k, int) {
            const Entry& e = top[task_entries[k]];
            tasks[k].nodes.reserve(2 * (e.end - e.begin));
            tasks[k].order.reserve(e.end - e.begin);
            SerialBuilder b{items, tasks[k], traversal_cost};
            tasks[k].depth = b.build(e.begin, e.end, e.depth);
        });
        const size_t count = items.size();
        items = Items{};  // the subtrees hold all they need: the memory back for the copies
        if (top.size() == 1) {
            // The whole tree was one task: its arrays are the tree's.
            bvh.nodes = std::move(tasks[0].nodes);
            bvh.order = std::move(tasks[0].order);
            return tasks[0].depth;
        }
        bvh.nodes.reserve(2 * count);
        bvh.order.reserve(count);
        size_t at = 0, next_task = 0;
        return flatten(at, tasks, next_task, bvh);
    }
};

/// Packs the subtree under interior node `n` into Bvh::pairs; returns its index there.
std::int32_t pack(BvhTree& bvh, std::int32_t n) {
    auto slot = static_cast<std::int32_t>(bvh.pairs.size());
    bvh.pairs.emplace_back();
    const BvhNode& node = bvh.nodes[static_cast<size_t>(n)];
    std::int32_t children[2] = {n + 1, node.offset};
    for (int c = 0; c < 2; ++c) {
        const BvhNode& child = bvh.nodes[static_cast<size_t>(children[c])];
        BvhPair& pair = bvh.pairs[static_cast<size_t>(slot)];
        for (int a = 0; a < 3; ++a) {
            pair.lo[a][c] = child.box.lo[a];
            pair.hi[a][c] = child.box.hi[a];
        }
        pair.count[c] = child.count;
        pair.index[c] = child.offset;
        if (child.count == 0) {
            std::int32_t packed = pack(bvh, children[c]);
            bvh.pairs[static_cast<size_t>(slot)].index[c] = packed;
        }
    }
    return slot;
}

/// Collapses the subtree under interior node `n` into BvhTree::octs; returns its index there.
std::int32_t collapse(BvhTree& bvh, std::int32_t n) {
    auto node = [&](std::int32_t i) -> const BvhNode& { return bvh.nodes[static_cast<size_t>(i)]; };
    std::int32_t slot[kOctWidth] = {n + 1, node(n).offset};
    int used = 2;
    while (used < kOctWidth) {
        // Open the interior child with the largest surface (the likeliest to be entered).
        int open = -1;
        double open_area = -1.0;
        for (int c = 0; c < used; ++c) {
            const double area = surface_area(node(slot[c]).box);
            if (node(slot[c]).count == 0 && area > open_area) {
                open = c;
                open_area = area;
            }
        }
        if (open < 0) break;
        std::int32_t opened = slot[open];
        slot[open] = opened + 1;
        slot[used++] = node(opened).offset;
    }
    auto at = static_cast<std::int32_t>(bvh.octs.size());
    bvh.octs.emplace_back();
    for (int c = 0; c < kOctWidth; ++c) {
        BvhOct& q = bvh.octs[static_cast<size_t>(at)];
        q.slots = static_cast<std::uint8_t>(used);
        for (int a = 0; a < 3; ++a) {
            q.lo[a][c] = c < used ? node(slot[c]).box.lo[a] : kInfinity;
            q.hi[a][c] = c < used ? node(slot[c]).box.hi[a] : -kInfinity;
        }
        q.count[c] = c < used ? node(slot[c]).count : std::uint16_t{1};
        q.index[c] = c < used ? node(slot[c]).offset : 0;
        if (c < used && node(slot[c]).count == 0) {
            std::int32_t child = collapse(bvh, slot[c]);
            bvh.octs[static_cast<size_t>(at)].index[c] = child;
        }
    }
    return at;
}

}  // namespace

void collapse_to_octs(BvhTree& bvh) {
    bvh.octs.clear();
    if (bvh.nodes.empty() || bvh.nodes[0].count > 0) return;
    bvh.octs.reserve(bvh.nodes.size() / 7 + 1);
    collapse(bvh, 0);
}

BvhTree build_bvh(std::span<const Bounds> boxes, double traversal_cost, int threads) {
    auto start = std::chrono::steady_clock::now();
    BvhTree bvh;
    Items items;
    items.reserve(boxes.size());
    for (size_t i = 0; i < boxes.size(); ++i) {
        const Bounds& b = boxes[i];
        if (b.finite() && !b.empty())
            items.push_back({b, b.center(), static_cast<std::int32_t>(i)});
        else
            bvh.unbounded.push_back(static_cast<std::int32_t>(i));
    }
    if (!items.empty()) {
        const int workers = worker_count(threads);
        // One task (the serial build) for one worker; else some tasks per worker, as their
        // sizes differ.
        const size_t grain =
            workers == 1
                ? items.size()
                : std::max(kMinTaskItems, items.size() / (8 * static_cast<size_t>(workers)));
        ParallelBuilder builder{items, traversal_cost, grain, workers, {}};
        bvh.depth = builder.build(bvh);
        if (bvh.nodes[0].count == 0) {
            bvh.pairs.reserve(bvh.nodes.size() / 2);
            pack(bvh, 0);
        }
    }
    bvh.build_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return bvh;
}

}  // namespace strahl

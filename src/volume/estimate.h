// One volume estimate: a lattice of rays over one view, the inside segments of every ray summed
// with their weights (area for parallel rays, solid angle for central ones), plus first moments
// for the centroid and the segment categories. Guard rails are checked here too.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "accel/bvh.h"
#include "scene/scene.h"
#include "volume/segments.h"
#include "volume/view.h"

namespace strahl {

/// How a central ray's segment is weighed. Exact: the solid angle ω of its pixel,
/// ω/3 · (d_exit³ − d_enter³). Pyramid: the coursework's formula, the same square pyramid
/// A(d) = (2d·tan α)² for every ray (α half the angular pixel size at the centre), which
/// over-estimates away from the centre by about sec³θ and does not converge.
enum class CentralWeights { exact, pyramid };

/// The solids to measure: a scene holding only them, its BVH and which of them are bare
/// surfaces (see inside_segments).
struct MeasuredSolids {
    const Scene& scene;
    const Bvh& bvh;
    std::vector<bool> surface_prim;
};

struct EstimateOptions {
    int rays = 1024;  ///< rays along the window's longer side
    InsideRule rule = InsideRule::winding;
    CentralWeights weights = CentralWeights::exact;
    /// Lattice placement, in cells: parallel lattices are rotated by `angle` (radians) and
    /// shifted by `offset`; central pixel grids are shifted by `offset`.
    double angle = 0.0;
    Vec2 offset{0.0};
    /// Refine cells whose neighbours saw different crossings with split × split rays.
    bool adaptive = false;
    int split = 4;
    int threads = 0;                          ///< 0: all cores
    std::function<void(double)> on_progress;  ///< fraction done, from the calling thread
    /// Polled before each lattice row; once set, estimate_volume throws Cancelled.
    const std::atomic<bool>* cancel = nullptr;
};

struct Estimate {
    double volume = 0.0;
    double signed_volume = 0.0;  ///< ∫ winding dV (winding rule): the divergence theorem's value
    Vec3 moment{0.0};            ///< ∫ x dV, the first moments: centroid = moment / volume
    std::uint64_t rays = 0;
    std::uint64_t open_rays = 0;  ///< rays still inside after their last crossing (open surfaces)
    std::uint64_t refined_cells = 0;  ///< adaptive: cells cast again with more rays
    SegmentCounts counts;
    double seconds = 0.0;
};

/// The estimate. Throws InputError when a ray on the view's border meets a solid (it is not
/// wholly in view) and, for central views, when a solid contains the eye or lies behind it.
Estimate estimate_volume(const MeasuredSolids& solids, const VolumeView& view,
                         const EstimateOptions& options);

/// How a parallel lattice sits in its window. Rotated: by a fixed irrational angle and shift
/// (the default, docs/volume.md). Aligned: rows along the window's sides, rays at cell centres,
/// the textbook grid, kept to show why it is not the default.
enum class LatticeKind { rotated, aligned };

/// The lattice placement of replica r (0, 1, ...) of view v (0, 1, ...): for rotated lattices
/// the fixed irrational rotation and shift of the study, for aligned ones cell centres; every
/// lattice but the first of the first view adds an independent uniform shift, its own.
void replica_placement(int view, int replica, LatticeKind kind, double& angle, Vec2& offset);

}  // namespace strahl

// One volume estimate: a lattice of rays over one view, the inside segments of every ray summed
// with their weights (area for parallel rays, solid angle for central ones), plus first moments
// for the centroid and the segment categories. Guard rails are checked here too.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "intersect/scene_bvh.h"
#include "intersect/segments.h"
#include "scene/scene.h"
#include "volume/view.h"

namespace strahl {

/// How a central ray's segment is weighed, ω/3 · (d_exit³ − d_enter³). Exact: ω is the solid
/// angle its cell stands for, the cell's area on the image plane times the solid angle per unit
/// of area where the ray crosses it, 1/(1 + x² + y²)^(3/2). Pyramid: the coursework's formula,
/// the same square pyramid A(d) = (2d·tan α)² for every ray (α half the angular size of a cell
/// at the centre), which over-estimates away from the centre by about sec³θ and does not
/// converge.
enum class CentralWeights { exact, pyramid };

/// The solids to measure: a scene holding only them, its BVH and which of them are bare
/// surfaces (see inside_segments).
struct MeasuredSolids {
    const Scene& scene;
    const Bvh& bvh;
    std::vector<bool> surface_prim;
};

/// Which cells of a lattice adaptive refinement casts more rays through: per row, a flag for
/// each cell from `begin` on. Cells it does not list are not refined.
struct RefineMask {
    std::vector<int> begin;
    std::vector<std::vector<std::uint8_t>> cells;

    bool refined(std::size_t row, int cell) const;
};

struct EstimateOptions {
    int rays = 1024;  ///< rays along the window's longer side
    InsideRule rule = InsideRule::winding;
    CentralWeights weights = CentralWeights::exact;
    /// Lattice placement, in cells: parallel lattices are rotated by `angle` (radians). Each
    /// cell is a fixed square of the lattice, and its ray lies at `offset` (in [0, 1)²) within
    /// it, so with a uniformly random offset every ray is uniformly placed in its cell and the
    /// estimate is unbiased.
    double angle = 0.0;
    Vec2 offset{0.0};
    /// Adaptive refinement: the cells to cast split × split rays through instead of one, each
    /// at `offset` within its sub-cell. The mask must not depend on this lattice's offset (a
    /// pilot lattice of its own makes it, refine_mask), or the estimate is biased.
    const RefineMask* refine = nullptr;
    int split = 4;
    int threads = 0;                          ///< 0: all cores
    std::function<void(double)> on_progress;  ///< fraction done, from the calling thread
    /// Polled before each lattice row; once set, estimate_volume throws Cancelled.
    const std::atomic<bool>* cancel = nullptr;
};

struct Estimate {
    double volume = 0.0;
    /// The volume in each of the four interleaved sub-lattices (cells of even or odd column and
    /// row), each times four: four estimates at half the rays per side, whose spread is the
    /// error estimate of a single lattice.
    std::array<double, 4> quarters{};
    double signed_volume = 0.0;  ///< ∫ winding dV (winding rule): the divergence theorem's value
    Vec3 moment{0.0};            ///< ∫ x dV, the first moments: centroid = moment / volume
    std::uint64_t rays = 0;
    std::uint64_t open_rays = 0;  ///< rays still inside after their last crossing (open surfaces)
    std::uint64_t refined_cells = 0;  ///< adaptive: cells cast with more rays
    SegmentCounts counts;
    /// Per primitive: the cells whose rays crossed its surface (enter or exit).
    std::vector<std::uint64_t> crossed;
    double seconds = 0.0;
};

/// The estimate. Throws InputError when a ray on the view's border meets a solid (it is not
/// wholly in view), when a solid contains the eye (central) or the camera's plane cuts it
/// (parallel), and when a solid lies behind either.
Estimate estimate_volume(const MeasuredSolids& solids, const VolumeView& view,
                         const EstimateOptions& options);

/// The cells adaptive refinement should refine: those whose ray, in a pilot lattice placed by
/// `pilot` (an offset independent of the estimates'), crossed other surfaces, or crossed them
/// the other way, than the ray of any of its eight neighbours. They lie on silhouettes and
/// edges.
RefineMask refine_mask(const MeasuredSolids& solids, const VolumeView& view,
                       const EstimateOptions& pilot);

/// How a parallel lattice sits in its window. Rotated: by a fixed irrational angle and shift
/// (the default, docs/volume.md). Aligned: rows along the window's sides, rays at cell centres,
/// the textbook grid, kept to show why it is not the default.
enum class LatticeKind { rotated, aligned };

/// The placement of lattice `replica` (0, 1, ...) of view `view` (0, 1, ...): the rotation, and
/// for the first lattice of the first view the fixed irrational shift of the study (cell centres
/// for aligned lattices); every other lattice adds an independent uniform shift of its own.
/// Replica -1 is the pilot lattice of adaptive refinement, independent of all of them. Each
/// group of solids (measured in a window of its own) has shifts of its own too, so groups that
/// look alike do not err alike.
struct Placement {
    double angle = 0.0;
    Vec2 offset{0.0};
};
Placement replica_placement(int view, int replica, LatticeKind kind, std::size_t group = 0);

}  // namespace strahl

// The whole volume measurement behind `strahl volume`: pick the solids out of a scene, run the
// estimate over every view and lattice replica asked for, and gather what the report shows:
// the volume with an error estimate (and how it was obtained), the centroid, the segment
// categories, the closed-form volumes, and optionally a convergence table.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "volume/estimate.h"
#include "volume/solids.h"
#include "volume/thickness_map.h"
#include "volume/view.h"

namespace strahl {

struct VolumeRequest {
    VolumeProjection projection = VolumeProjection::parallel;
    CentralWeights weights = CentralWeights::exact;
    InsideRule rule = InsideRule::winding;
    LatticeKind lattice = LatticeKind::rotated;
    bool scene_camera = false;  ///< the scene's camera instead of a fitted view
    Vec3 direction = default_view_direction();
    /// K directions (fixed_view_directions) if > 1; with the scene's camera, K positions around
    /// its look_at (cameras_around).
    int views = 1;
    int replicas = 4;  ///< R shifted lattices per view
    /// N rays along the longer side of the window. Several windows (groups of solids) share
    /// about N² rays a lattice in proportion to their size, each at least kMinWindowRays.
    int rays = 1024;
    bool adaptive = false;
    int split = 4;
    double margin = 1.05;         ///< fitted window over the solids' projected box
    double distance = 3.0;        ///< central: eye distance in half-diagonals of the solids' box
    bool convergence = false;     ///< also estimate at N = 16, 32, ... up to `rays`
    std::optional<double> exact;  ///< the true volume, if the user knows it
    int map_size = 0;             ///< > 0: a thickness map this wide of the first view
    int threads = 0;
    std::function<void(double)> on_progress;
    /// Polled between lattice rows and map rows; once set, measure_volume throws Cancelled.
    const std::atomic<bool>* cancel = nullptr;
};

/// A group gets at least this many rays along its window's longer side (or --rays, if fewer),
/// about 200 through a sphere: its relative error is near 1e-3, and the groups' errors are
/// independent.
inline constexpr int kMinWindowRays = 16;

/// A solid crossed by fewer rays than this in some lattice is measured by so few that the
/// spread of the lattices may not show its error (and one no ray crossed is missing from the
/// volume): the report warns.
inline constexpr std::uint64_t kMinSolidRays = 10;

/// Coordinates spaced closer than this fraction of a group's size (a group less than about 4500
/// times its size from the origin) are far finer than any estimate resolves: only coarser
/// spacing is warned about, where it also exceeds the error bar.
inline constexpr double kCoordinateSpacingRel = 1e-12;

/// One view's result: the mean over its replicas.
struct ViewResult {
    Vec3 direction{0.0};
    double volume = 0.0;
    double std_error = 0.0;  ///< over the replicas (0 for one replica)
    std::uint64_t rays = 0;
};

/// A primitive with a closed-form volume.
struct ExactPart {
    std::string label;  ///< name, or kind and position
    double volume = 0.0;
};

/// A mesh of the scene, checked as a solid: the divergence theorem beside the ray cast.
struct MeshCheck {
    std::string label;
    std::size_t triangles = 0;
    /// Of the closed shells measured, wound outwards: what the ray cast should find for it.
    double divergence_volume = 0.0;
    /// The ray cast of the mesh alone, where it is the only solid of its group.
    std::optional<double> ray_cast;
    std::size_t open_edges = 0;
    std::size_t inconsistent_edges = 0;
    std::size_t non_manifold_edges = 0;
    std::size_t shells = 0;
};

/// Solids whose boxes overlap, measured in one window of their own.
struct GroupResult {
    std::string first;  ///< the first solid, as describe_primitive says it
    int solids = 0;
    int rays = 0;  ///< along its window's longer side
    double volume = 0.0;
    double std_error = 0.0;  ///< of the mean of its estimates
};

struct ConvergenceRow {
    int n = 0;
    std::uint64_t rays = 0;
    double volume = 0.0;
    double std_error = 0.0;
    double seconds = 0.0;
};

struct VolumeReport {
    /// The projection used: the request's, or with --camera scene the scene camera's.
    VolumeProjection projection = VolumeProjection::parallel;
    double volume = 0.0;
    /// Winding rule: ∫ winding dV, the divergence theorem's answer (overlaps counted twice,
    /// inside-out shells negative). Equal to `volume` unless shells overlap or are inverted.
    double signed_volume = 0.0;
    double std_error = 0.0;
    std::string error_method;  ///< how std_error was obtained, in words
    std::optional<Vec3> centroid;
    std::uint64_t rays = 0;
    std::uint64_t border_rays = 0;
    std::uint64_t refined_cells = 0;
    double seconds = 0.0;
    SegmentCounts counts;  ///< over every ray of every view and replica
    std::vector<ViewResult> views;
    /// The groups of solids, each in a window of its own (one group with --camera scene).
    std::vector<GroupResult> groups;
    int solids = 0;
    std::vector<ExactPart> exact_parts;
    /// The closed-form total: exact when the solids do not overlap, an upper bound otherwise.
    std::optional<double> exact_sum;
    bool exact_sum_is_exact = false;  ///< the solids' bounding boxes are disjoint
    std::vector<LeftOut> left_out;
    std::vector<std::string> notes;     ///< what was left out or mended, and why
    std::vector<std::string> warnings;  ///< what may make the volume wrong beyond its error bar
    std::vector<MeshCheck> meshes;
    std::uint64_t open_rays = 0;  ///< rays that never left a solid (open surfaces)
    /// The value the convergence table compares with, and where it came from.
    std::optional<double> reference;
    std::string reference_source;
    std::vector<ConvergenceRow> convergence;
    std::optional<ThicknessMap> map;
};

/// Throws InputError for scenes with nothing to measure, unbounded solids and the guard rails
/// (a solid not wholly in view, the eye inside one).
VolumeReport measure_volume(const Scene& scene, const VolumeRequest& request);

}  // namespace strahl

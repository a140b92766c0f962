// The largest meshes strahl reads, checked before anything is allocated: a header that claims
// four billion triangles is refused, not believed. Coordinates share the scene's bound,
// limits::kMaxCoordinate (core/limits.h).
#pragma once

#include <cmath>
#include <cstdint>

#include "core/limits.h"

namespace strahl::limits {

inline constexpr std::int64_t kMaxMeshTriangles = 50'000'000;  ///< 600 MB of indices
/// STL stores every corner of every triangle, so three times the triangles (3.6 GB).
inline constexpr std::int64_t kMaxMeshVertices = 3 * kMaxMeshTriangles;
/// A face of more corners is refused: cutting it along its own diagonals (ear clipping) takes
/// up to n³ steps for a concave outline, a few seconds at this size.
inline constexpr std::int64_t kMaxFaceCorners = 1024;
/// A binary STL at the triangle limit is 2.5 GB; text formats get some room beyond that.
inline constexpr std::uint64_t kMaxMeshFileBytes = 4ull << 30;

/// Why `v` cannot be a mesh coordinate ("is not a finite number"), or nullptr if it can.
inline const char* coordinate_problem(double v) {
    if (!std::isfinite(v)) return "is not a finite number";
    if (std::abs(v) > kMaxCoordinate) return "is too large (the limit is 1e+12)";
    return nullptr;
}

}  // namespace strahl::limits

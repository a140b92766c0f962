// The documented range of every numeric setting, checked before any work starts
// (docs/scene-format.md lists them; the command line checks the same numbers).
#pragma once

namespace strahl::limits {

inline constexpr int kMaxImageSide = 16384;
inline constexpr long long kMaxImagePixels = 16384LL * 16384LL;
inline constexpr int kMaxSamples = 1024;
inline constexpr int kMaxDepth = 16;  ///< Whitted trees double per level: 2^16 rays per sample
inline constexpr int kMaxThreads = 1024;
inline constexpr double kMaxFov = 179.0;  ///< degrees, exclusive of 0
inline constexpr double kMaxIor = 10.0;
inline constexpr double kMaxShininess = 1e6;
inline constexpr double kMaxCoordinate = 1e12;  ///< |x| of any position or size
inline constexpr int kMaxIncludeDepth = 32;
inline constexpr int kMaxVolumeRays = 65536;   ///< volume rays per side (4.3e9 rays)
inline constexpr int kMaxAdaptiveRays = 8192;  ///< adaptive keeps 4 bytes per ray
inline constexpr int kMaxVolumeViews = 64;
inline constexpr int kMaxVolumeReplicas = 64;
/// A scene or NFF file, and each file it includes: 1 GiB.
inline constexpr long long kMaxSceneFileBytes = 1LL << 30;

}  // namespace strahl::limits

// How many rays of each kind a render cast.
#pragma once

#include <cstdint>

namespace strahl {

struct RayCounts {
    std::uint64_t camera = 0;
    std::uint64_t camera_hits = 0;  ///< camera rays that hit something (not a ray of its own)
    std::uint64_t shadow = 0;
    std::uint64_t reflection = 0;
    std::uint64_t refraction = 0;

    std::uint64_t total() const { return camera + shadow + reflection + refraction; }
    RayCounts& operator+=(const RayCounts& o) {
        camera += o.camera;
        camera_hits += o.camera_hits;
        shadow += o.shadow;
        reflection += o.reflection;
        refraction += o.refraction;
        return *this;
    }
};

}  // namespace strahl

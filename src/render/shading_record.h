// What the Whitted shader did for one ray, written down when asked (the ray explainer): where it
// hit, each light's shadow ray and what came of it, the secondary rays with their weights, and
// the colour. The renderer passes no record and pays one null test per step.
#pragma once

#include <memory>
#include <vector>

#include "core/ray.h"

namespace strahl {

struct ShadowRecord {
    int light = -1;        ///< index into Scene::lights
    double n_dot_l = 0.0;  ///< ≤ 0: the surface faces away, no shadow ray was cast
    bool cast = false;
    Ray ray;                    ///< the shadow ray (if cast), t = 1 at a point light
    double transmission = 0.0;  ///< the light that got through: 0 blocked, 1 clear
    Color contribution{0.0};    ///< what this light adds at the point
};

struct ShadingRecord {
    enum class Kind { camera, reflection, refraction };
    Kind kind = Kind::camera;
    Ray ray;
    int depth = 1;
    double weight = 1.0;  ///< its weight in the pixel
    bool hit = false;
    int prim = -1;
    double t = 0.0;
    Vec3 point{0.0};
    Vec3 normal{0.0};  ///< the shading normal, facing the ray
    bool front_face = true;
    int material = 0;
    Color ambient{0.0};
    std::vector<ShadowRecord> shadows;
    bool depth_limit = false;  ///< secondary rays were due but the depth limit stopped them
    /// Reflection and refraction, each with the weight it is multiplied by here.
    std::vector<std::pair<double, std::unique_ptr<ShadingRecord>>> children;
    bool total_internal_reflection = false;
    Color result{0.0};
};

}  // namespace strahl

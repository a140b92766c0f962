// The scene-level queries as loops over the primitives.
#include "render/intersect.h"

#include <algorithm>

namespace strahl {

std::optional<Hit> closest_hit(const Scene& scene, const Ray& ray, Range range) {
    std::optional<Hit> best;
    for (size_t i = 0; i < scene.primitives.size(); ++i) {
        if (auto hit = first_hit(scene.primitives[i].shape, ray, range)) {
            range.hi = hit->t;
            best = *hit;
            best->prim = static_cast<int>(i);
        }
    }
    return best;
}

double shadow_transmission(const Scene& scene, const Ray& ray, Range range) {
    double passed = 1.0;
    CrossingList crossings_buffer;
    for (const Primitive& prim : scene.primitives) {
        const Material& m = scene.materials[static_cast<size_t>(prim.material)];
        if (m.transparency <= 0.0) {
            if (first_hit(prim.shape, ray, range)) return 0.0;
            continue;
        }
        crossings_buffer.clear();
        crossings(prim.shape, ray, crossings_buffer);
        for (const Crossing& c : crossings_buffer)
            if (c.kind != CrossingKind::touch && range.surrounds(c.t)) passed *= m.transparency;
    }
    return passed;
}

void all_crossings(const Scene& scene, const Ray& line, CrossingList& out) {
    out.clear();
    for (size_t i = 0; i < scene.primitives.size(); ++i) {
        size_t first = out.size();
        crossings(scene.primitives[i].shape, line, out);
        for (size_t k = first; k < out.size(); ++k) out[k].prim = static_cast<int>(i);
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const Crossing& a, const Crossing& b) { return a.t < b.t; });
}

}  // namespace strahl

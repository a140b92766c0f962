// Building small scenes in code for tests: no scene file, no parser.
#pragma once

#include "scene/scene.h"

namespace strahl::testing {

/// Appends the material; returns its index.
inline int add_material(Scene& s, const Material& m) {
    s.materials.push_back(m);
    return static_cast<int>(s.materials.size()) - 1;
}

inline void add_shape(Scene& s, const Shape& shape, int material) {
    Primitive p;
    p.shape = shape;
    p.material = material;
    s.primitives.push_back(p);
}

}  // namespace strahl::testing

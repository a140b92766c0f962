// The few functions of the plain Scene that are more than data.
#include "scene/scene.h"

namespace strahl {

Material default_material() {
    Material m;
    m.name = "default";
    m.color = Color{0.8};
    m.diffuse = 0.9;
    return m;
}

}  // namespace strahl

// Properties of the shape set that are not intersection queries.
#include "geometry/shape.h"

namespace strahl {

namespace {
template <class... Fs>
struct Overloaded : Fs... {
    using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;
}  // namespace

bool is_solid(const Shape& shape) {
    return std::visit(Overloaded{
                          [](const Sphere&) { return true; },
                          [](const Cylinder& c) { return c.kind != CylinderKind::open; },
                          [](const Plane&) { return true; },
                      },
                      shape);
}

const char* shape_name(const Shape& shape) {
    return std::visit(Overloaded{
                          [](const Sphere&) { return "sphere"; },
                          [](const Cylinder&) { return "cylinder"; },
                          [](const Plane&) { return "plane"; },
                      },
                      shape);
}

const char* to_string(CrossingKind kind) {
    switch (kind) {
        case CrossingKind::enter: return "enter";
        case CrossingKind::exit: return "exit";
        case CrossingKind::touch: return "touch";
    }
    return "?";
}

}  // namespace strahl

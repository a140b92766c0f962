// The Shape variant, named before its members are defined: Transformed and Csg hold shapes
// through pointers, so their headers need the variant's name, not its definition
// (geometry/shape.h includes every member and dispatches the queries).
#pragma once

#include <variant>

namespace strahl {

struct Sphere;
struct Cylinder;
struct Cone;
struct Plane;
struct Triangle;
struct TriangleMesh;
struct Polygon;
struct Box;
struct Torus;
struct Transformed;
struct Csg;

using Shape = std::variant<Sphere, Cylinder, Cone, Plane, Triangle, TriangleMesh, Polygon, Box,
                           Torus, Transformed, Csg>;

}  // namespace strahl

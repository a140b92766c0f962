// The optics of a Whitted ray tracer: mirror reflection, Snell refraction with total internal
// reflection, Schlick's Fresnel approximation, and the checker pattern.
#pragma once

#include <optional>

#include "core/math.h"
#include "scene/scene.h"

namespace strahl {

/// Mirror direction of `d` about the unit normal `n` (either orientation): d - 2(d·n)n.
Vec3 reflect(const Vec3& d, const Vec3& n);

/// Refracted unit direction for the unit incoming direction `d` at a surface whose unit normal
/// `n` faces the incoming side (d·n <= 0), with eta = n_incident / n_transmitted (Snell).
/// std::nullopt means total internal reflection.
std::optional<Vec3> refract(const Vec3& d, const Vec3& n, double eta);

/// Schlick's approximation of the Fresnel reflectance, going from index n1 into n2 with
/// cos_incident = cos of the angle between the reversed incoming ray and the normal.
/// Uses the transmitted angle when n1 > n2, as Schlick's formula requires; 1 on TIR.
double schlick_reflectance(double cos_incident, double n1, double n2);

/// The colour of the material at a surface point (the checker pattern, or the plain colour).
Color surface_color(const Material& m, const Vec3& point, const Vec3& normal);

}  // namespace strahl

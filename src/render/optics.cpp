// Reflection, refraction, Fresnel and the checker pattern.
#include "render/optics.h"

#include <cmath>

#include "core/numeric.h"

namespace strahl {

Vec3 reflect(const Vec3& d, const Vec3& n) {
    return d - 2.0 * glm::dot(d, n) * n;
}

std::optional<Vec3> refract(const Vec3& d, const Vec3& n, double eta) {
    double cos_i = -glm::dot(d, n);
    double sin2_t = eta * eta * (1.0 - cos_i * cos_i);
    if (sin2_t > 1.0) return std::nullopt;
    double cos_t = std::sqrt(1.0 - sin2_t);
    return glm::normalize(eta * d + (eta * cos_i - cos_t) * n);
}

double schlick_reflectance(double cos_incident, double n1, double n2) {
    // No change of index, no interface: nothing is reflected (Schlick's formula would give a
    // rim of (1 - cos)^5 here).
    if (n1 == n2) return 0.0;
    double cos_theta = cos_incident;
    if (n1 > n2) {
        double eta = n1 / n2;
        double sin2_t = eta * eta * (1.0 - cos_incident * cos_incident);
        if (sin2_t > 1.0) return 1.0;
        cos_theta = std::sqrt(1.0 - sin2_t);
    }
    double r0 = (n1 - n2) / (n1 + n2);
    r0 *= r0;
    double x = 1.0 - cos_theta;
    return r0 + (1.0 - r0) * x * x * x * x * x;
}

Color surface_color(const Material& m, const Vec3& point, const Vec3& normal) {
    if (!m.checker) return m.color;
    const Checker& c = *m.checker;
    Vec3 q = glm::floor((point - kCheckerNudge * c.size * normal) / c.size);
    // The parity of each cell index in floating point: no integer conversion can overflow.
    double odd = std::abs(std::fmod(q.x, 2.0)) + std::abs(std::fmod(q.y, 2.0)) +
                 std::abs(std::fmod(q.z, 2.0));
    return std::fmod(odd, 2.0) == 0.0 ? c.even : c.odd;
}

}  // namespace strahl

// engine/lighting.cpp — the reference lighting model; keep in step with shaders/lighting.glsl.
#include "engine/lighting.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace engine {

namespace {
// Below this length a direction is undefined; the GLSL uses the same value. It is far below any
// distance a float scene can resolve, yet its square (1e-60 in double, 0 in float) is never
// needed: both sides test the length itself.
constexpr double kMinLength = 1e-30;
}  // namespace

glm::dvec3 safe_normalize(const glm::dvec3& v, const glm::dvec3& fallback) {
    const double len = glm::length(v);
    if (!(len > kMinLength) || !std::isfinite(len)) {
        return fallback;
    }
    return v / len;
}

double specular_power(double x, double shininess) {
    if (!(x > 0.0)) {
        return 0.0;
    }
    if (shininess == 0.0) {
        return 1.0;
    }
    // exp2(s·log2 x), as the shader computes it: for x in (0, 1] the exponent is <= 0, so a huge
    // shininess underflows to 0 instead of producing inf or NaN.
    return std::exp2(shininess * std::log2(std::min(x, 1.0)));
}

glm::dvec3 shade(const LightingInputs& in) {
    const glm::dvec3 to_eye = in.view_pos - in.position;
    const glm::dvec3 to_light = in.light_pos - in.position;
    // Fallback chain (DESIGN.md): a zero normal faces the eye; an eye or light on the surface looks
    // or shines along the normal.
    const glm::dvec3 n =
        safe_normalize(in.normal, safe_normalize(to_eye, glm::dvec3(0.0, 0.0, 1.0)));
    const glm::dvec3 v = safe_normalize(to_eye, n);
    const glm::dvec3 l = safe_normalize(to_light, n);

    const double n_dot_l = glm::dot(n, l);
    const glm::dvec3 ambient = in.material.ambient * in.light_color;
    const glm::dvec3 diffuse = in.material.diffuse * std::max(n_dot_l, 0.0) * in.light_color;
    glm::dvec3 specular(0.0);
    if (n_dot_l > 0.0) {
        const glm::dvec3 r = glm::reflect(-l, n);
        specular = in.material.specular * specular_power(glm::dot(v, r), in.material.shininess) *
                   in.light_color;
    }
    return (ambient + diffuse + specular) * in.object_color;
}

}  // namespace engine

// engine/scene/lighting.cpp — the reference lighting model; keep in step with
// shaders/lighting.glsl.
#include "engine/scene/lighting.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace engine {

namespace {
// Below this length a direction is undefined; the GLSL uses the same value. It is far below any
// distance a float scene can resolve, yet its square (1e-60 in double, 0 in float) is never
// needed: both sides test the length itself.
constexpr double kMinLength = 1e-30;

// Two points closer than this fraction of their distance from the camera coincide (the GLSL uses
// the same rule): float positions carry ~1e-7 relative rounding, so on the GPU the direction of a
// shorter difference is noise, and a light exactly on a vertex would light it from a random side.
constexpr double kCoincidentFraction = 1e-5;
}  // namespace

glm::dvec3 direction_between(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& fallback) {
    const glm::dvec3 d = q - p;
    const double size = std::max(glm::length(p), glm::length(q));
    return glm::length(d) > kCoincidentFraction * size ? safe_normalize(d, fallback) : fallback;
}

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

glm::dvec3 halfway_vector(const glm::dvec3& l, const glm::dvec3& v) {
    return safe_normalize(l + v, glm::dvec3(0.0));
}

glm::dvec3 phong_terms(const LightingInputs& in, Terms terms) {
    const glm::dvec3 to_eye = in.view_pos - in.position;
    // Fallback chain (DESIGN.md): a zero normal faces the eye; an eye or light on the surface looks
    // or shines along the normal. no-renormalize takes the interpolated normal as it comes.
    const glm::dvec3 n =
        in.mistake == Mistake::kNoRenormalize
            ? in.normal
            : safe_normalize(in.normal, safe_normalize(to_eye, glm::dvec3(0.0, 0.0, 1.0)));
    const glm::dvec3 v = direction_between(in.position, in.view_pos, n);
    const glm::dvec3 l = direction_between(in.position, in.light_pos, n);

    const double n_dot_l = glm::dot(n, l);
    glm::dvec3 result(0.0);
    if (terms.ambient) {
        result += in.material.ambient * in.light_color;
    }
    if (terms.diffuse) {
        const double lit =
            in.mistake == Mistake::kUnclampedDiffuse ? n_dot_l : std::max(n_dot_l, 0.0);
        result += in.material.diffuse * lit * in.light_color;
    }
    if (terms.specular && (n_dot_l > 0.0 || in.mistake == Mistake::kSpecularBehind)) {
        // Blinn-Phong has no r: reflect-sign is a mistake of the Phong model only.
        const glm::dvec3 r =
            in.mistake == Mistake::kReflectSign ? glm::reflect(l, n) : glm::reflect(-l, n);
        const double lobe = in.model == LightingModel::kBlinnPhong
                                ? glm::dot(n, halfway_vector(l, v))
                                : glm::dot(v, r);
        result +=
            in.material.specular * specular_power(lobe, in.material.shininess) * in.light_color;
    }
    return result;
}

glm::dvec3 phong_reflection(const LightingInputs& in, Terms terms) {
    if (in.tint == SpecularTint::kLight) {
        Terms lit = terms;
        lit.specular = false;
        const Terms highlight{.ambient = false, .diffuse = false, .specular = terms.specular};
        return phong_terms(in, lit) * in.object_color + phong_terms(in, highlight);
    }
    return phong_terms(in, terms) * in.object_color;
}

glm::dvec3 srgb_encode(const glm::dvec3& linear) {
    glm::dvec3 out(0.0);
    for (int i = 0; i < 3; ++i) {
        const double c = std::clamp(linear[i], 0.0, 1.0);
        out[i] = c > 0.0031308 ? 1.055 * std::pow(c, 1.0 / 2.4) - 0.055 : 12.92 * c;
    }
    return out;
}

bool lamp_too_near(const SceneParams& params, const glm::dvec3& light_pos) {
    const double distance = glm::length(light_pos - params.camera.eye);
    const double half_fov = std::tan(glm::radians(params.camera.fov_deg) / 2.0);
    return params.light.lamp_size > kLampMaxViewFraction * 2.0 * distance * half_fov;
}

}  // namespace engine

// engine/scene/lighting_probe.h — the lighting model at one point, explained: the vectors and
// factors phong_terms() combines, and each term's value (`vkshade probe`).
#pragma once

#include <glm/vec3.hpp>

#include "engine/scene/lighting.h"

namespace engine {

/// What the model computes at one point (engine/scene/lighting.h), with its conventions: unit
/// vectors (the fallbacks where a direction is undefined), the factors before the strengths, and
/// the terms before the object colour.
struct LightingExplained {
    glm::dvec3 normal_interpolated{0.0};  ///< the normal as given (LightingInputs::normal)
    glm::dvec3 normal{0.0};               ///< N: re-normalised (as given for no-renormalize)
    glm::dvec3 to_light{0.0};             ///< L = normalize(lightPos − P)
    glm::dvec3 to_eye{0.0};               ///< V = normalize(viewPos − P)
    glm::dvec3 reflected{0.0};            ///< R = reflect(−L, N) (reflect(L, N) for reflect-sign)
    glm::dvec3 halfway{0.0};              ///< H = normalize(L + V) (Blinn-Phong's lobe)
    double n_dot_l = 0.0;                 ///< N·L, unclamped
    double r_dot_v = 0.0;                 ///< R·V, unclamped
    double n_dot_h = 0.0;                 ///< N·H, unclamped
    /// max(R·V, 0)^shininess (Phong) or max(N·H, 0)^shininess (Blinn-Phong), 0 where N·L <= 0
    /// (no highlight on the unlit side).
    double specular_factor = 0.0;
    glm::dvec3 ambient{0.0};   ///< ka · lightColor (0 when the term is not drawn)
    glm::dvec3 diffuse{0.0};   ///< kd · max(N·L, 0) · lightColor
    glm::dvec3 specular{0.0};  ///< ks · specular_factor · lightColor
    /// phong_reflection(in, terms): (ambient + diffuse + specular) · objectColor, or with the
    /// light tint (ambient + diffuse) · objectColor + specular.
    glm::dvec3 color{0.0};
};

/// The model at `in` with `terms` drawn, explained. Each term is phong_terms() with that term
/// alone, so the values are the model's own; the vectors follow phong_terms' steps (tests pin
/// that they reproduce its values).
LightingExplained explain_lighting(const LightingInputs& in, Terms terms = {});

/// The colour the terms make, as phong_reflection combines them (the tint decides whether the
/// specular term is times the object colour).
glm::dvec3 combine_terms(const LightingInputs& in, const glm::dvec3& ambient,
                         const glm::dvec3& diffuse, const glm::dvec3& specular);

}  // namespace engine

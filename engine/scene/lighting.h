// engine/scene/lighting.h — the C++ twin of shaders/lighting.glsl, in double.
//
// One definition of the lighting model (DESIGN.md), with the same robust conventions as the GLSL:
// no normalize of a zero vector, no pow of a base <= 0, shininess 0 is a flat lobe, and no
// specular where n·l <= 0, and points closer than 1e-5 of their distance from the camera count
// as coincident (a light or eye on the surface shines or looks along the normal, instead of along
// float rounding noise). Tests compare the GPU images against this.
#pragma once

#include <glm/vec3.hpp>

#include "engine/scene/scene_params.h"

namespace engine {

/// Inputs of one lighting evaluation, all in the same (camera-relative or world) space.
struct LightingInputs {
    glm::dvec3 position;  ///< surface point P
    glm::dvec3 normal;    ///< interpolated normal; need not be unit or non-zero
    glm::dvec3 light_pos;
    glm::dvec3 view_pos;
    glm::dvec3 light_color;
    glm::dvec3 object_color;
    Material material;
    /// The classic mistake made in this evaluation (shaders/mistakes.glsl): no-renormalize,
    /// unclamped-diffuse, specular-behind and reflect-sign change the model itself; the others
    /// change its inputs (engine/reference/reference_renderer.cpp).
    Mistake mistake = Mistake::kNone;
    /// The reflection model: Phong's v·r or Blinn-Phong's n·h in the specular term.
    LightingModel model = LightingModel::kPhong;
    /// The highlight times the object colour (kObject, the seed's) or in the light's colour alone.
    SpecularTint tint = SpecularTint::kObject;
};

/// v / |v|, or `fallback` when |v| is too small to divide by (the same threshold as the GLSL).
glm::dvec3 safe_normalize(const glm::dvec3& v, const glm::dvec3& fallback);

/// The unit direction from p to q, or `fallback` where the points coincide (closer than 1e-5 of
/// their distance from the camera, as above).
glm::dvec3 direction_between(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& fallback);

/// max(x, 0)^shininess with the conventions above: 0 for x <= 0, 1 for shininess 0 and x > 0.
double specular_power(double x, double shininess);

/// Blinn-Phong's half vector h = normalize(l + v) of the unit directions to the light and the
/// eye; the zero vector where l = −v (h is undefined there, and n·h = 0 gives no highlight).
glm::dvec3 halfway_vector(const glm::dvec3& l, const glm::dvec3& v);

/// The terms asked for, ambient + diffuse + specular, before the object colour (the
/// gouraud-specular-only-vertices mistake lights them at different places).
glm::dvec3 phong_terms(const LightingInputs& in, Terms terms);

/// The reflection model: (ambient + diffuse + specular) · objectColor, unclamped, or with
/// SpecularTint::kLight (ambient + diffuse) · objectColor + specular (the shaders'
/// phong_reflection; Gouraud shading evaluates it per vertex, flat once per triangle, Phong per
/// pixel), with only `terms` added up (`--terms`).
glm::dvec3 phong_reflection(const LightingInputs& in, Terms terms = {});

/// The lamp is not drawn where it would be taller than this fraction of the view's height (it is
/// then close to the eye: at the default size and field of view, nearer than 1.2 units), so that
/// orbiting past the light never puts it across the view.
inline constexpr double kLampMaxViewFraction = 0.2;

/// Whether the lamp at `light_pos` (world space) is too near `params`' eye to be drawn: its
/// height on screen, about size / (2 d tan(fov / 2)) of the view's, is above
/// kLampMaxViewFraction. The GPU renderer and the reference renderer both leave it out then.
bool lamp_too_near(const SceneParams& params, const glm::dvec3& light_pos);

/// The sRGB transfer function of the colour clamped to [0, 1], as the gamma-twice mistake's shader
/// applies it (the same formula as an sRGB target's).
glm::dvec3 srgb_encode(const glm::dvec3& linear);

}  // namespace engine

// engine/scene/lighting_probe.cpp — the lighting model at one point, explained
// (engine/scene/lighting_probe.h).
#include "engine/scene/lighting_probe.h"

#include <glm/geometric.hpp>

namespace engine {

LightingExplained explain_lighting(const LightingInputs& in, Terms terms) {
    LightingExplained out;
    out.normal_interpolated = in.normal;
    // The steps of phong_terms (lighting.cpp), with its fallbacks.
    const glm::dvec3 to_eye = in.view_pos - in.position;
    out.normal = in.mistake == Mistake::kNoRenormalize
                     ? in.normal
                     : safe_normalize(in.normal, safe_normalize(to_eye, glm::dvec3(0.0, 0.0, 1.0)));
    out.to_eye = direction_between(in.position, in.view_pos, out.normal);
    out.to_light = direction_between(in.position, in.light_pos, out.normal);
    out.reflected = in.mistake == Mistake::kReflectSign ? glm::reflect(out.to_light, out.normal)
                                                        : glm::reflect(-out.to_light, out.normal);
    out.halfway = halfway_vector(out.to_light, out.to_eye);
    out.n_dot_l = glm::dot(out.normal, out.to_light);
    out.r_dot_v = glm::dot(out.reflected, out.to_eye);
    out.n_dot_h = glm::dot(out.normal, out.halfway);
    const bool lit = out.n_dot_l > 0.0 || in.mistake == Mistake::kSpecularBehind;
    const double lobe = in.model == LightingModel::kBlinnPhong ? out.n_dot_h : out.r_dot_v;
    out.specular_factor = lit ? specular_power(lobe, in.material.shininess) : 0.0;

    out.ambient =
        phong_terms(in, Terms{.ambient = terms.ambient, .diffuse = false, .specular = false});
    out.diffuse =
        phong_terms(in, Terms{.ambient = false, .diffuse = terms.diffuse, .specular = false});
    out.specular =
        phong_terms(in, Terms{.ambient = false, .diffuse = false, .specular = terms.specular});
    out.color = phong_reflection(in, terms);
    return out;
}

glm::dvec3 combine_terms(const LightingInputs& in, const glm::dvec3& ambient,
                         const glm::dvec3& diffuse, const glm::dvec3& specular) {
    if (in.tint == SpecularTint::kLight) {
        return (ambient + diffuse) * in.object_color + specular;
    }
    return (ambient + diffuse + specular) * in.object_color;
}

}  // namespace engine

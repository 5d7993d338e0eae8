// app/viewer/term_formulas.cpp — the lighting terms' formulas with their values
// (app/viewer/term_formulas.h).
#include "app/viewer/term_formulas.h"

#include <cstdio>

namespace viewer {
namespace {

/// A strength or a colour component as the panel's sliders show it: two decimals.
std::string two_decimals(double value) {
    char text[64];
    std::snprintf(text, sizeof text, "%.2f", value);
    return text;
}

std::string colour(const glm::dvec3& c) {
    return "(" + two_decimals(c.x) + "," + two_decimals(c.y) + "," + two_decimals(c.z) + ")";
}

/// The exponent as typed: "32", "7.5" (%g keeps an integer whole).
std::string exponent(double value) {
    char text[64];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

}  // namespace

std::array<TermFormula, 4> term_formulas(const engine::SceneParams& params) {
    const engine::Material& m = params.material;
    const engine::Terms& t = params.terms;
    const std::string light = colour(params.light.color);
    std::string sum;
    for (size_t i = 0; i < engine::kTermNames.size(); ++i) {
        if (engine::has_term(t, i)) {
            sum += (sum.empty() ? "" : " + ") + std::string(engine::kTermNames[i]);
        }
    }
    // Blinn-Phong's lobe is n.h (h = normalize(l + v)), Phong's r.v.
    const std::string lobe = params.lighting == engine::LightingModel::kBlinnPhong ? "n.h" : "r.v";
    const std::string object = " \xc3\x97 object colour " + colour(params.object_color);
    std::string colour_line = "colour = (" + sum + ")" + object;
    if (params.specular_tint == engine::SpecularTint::kLight && t.specular) {
        // The light tint: the highlight in the light's colour, not times the object's.
        std::string lit;
        for (size_t i = 0; i < 2; ++i) {
            if (engine::has_term(t, i)) {
                lit += (lit.empty() ? "" : " + ") + std::string(engine::kTermNames[i]);
            }
        }
        colour_line =
            "colour = " + (lit.empty() ? std::string() : "(" + lit + ")" + object + " + ") +
            "specular";
    }
    return {{
        {"ambient = k_a * light = " + two_decimals(m.ambient) + " * " + light, t.ambient},
        {"diffuse = k_d * max(n.l,0) * light = " + two_decimals(m.diffuse) + " * max(n.l,0) * " +
             light,
         t.diffuse},
        {"specular = k_s * max(" + lobe + ",0)^n * light = " + two_decimals(m.specular) +
             " * max(" + lobe + ",0)^" + exponent(m.shininess) + " * " + light,
         t.specular},
        {colour_line, true},
    }};
}

}  // namespace viewer

// app/viewer/term_formulas.h — the panel's formula of each lighting term with its current values
// (issue 23.1): what `ambient = k_a * light` is for the scene being shown.
//
// Plain text from SceneParams, no ImGui, so a unit test reads exactly what the panel shows.
#pragma once

#include <array>
#include <string>

#include "engine/scene/scene_params.h"

namespace viewer {

/// One line of the formulas: its text and whether the term is drawn (--terms); the panel greys
/// out a term left out.
struct TermFormula {
    std::string text;
    bool drawn = true;
};

/// The three terms' formulas with their values, then the colour they make:
///   ambient = k_a * light = 0.10 * (1.00,1.00,1.00)
///   diffuse = k_d * max(n.l,0) * light = 1.00 * max(n.l,0) * (1.00,1.00,1.00)
///   specular = k_s * max(r.v,0)^n * light = 0.50 * max(r.v,0)^32 * (1.00,1.00,1.00)
///   colour = (ambient + diffuse + specular) × object colour (1.00,0.50,0.31)
/// The last line sums only the terms drawn.
std::array<TermFormula, 4> term_formulas(const engine::SceneParams& params);

}  // namespace viewer

// app/figures/figure_list.cpp — the figures' table (app/figures/figure_list.h). A recipe is a
// scene file: what a figure shows is changed there (scenes/figures/), not here.
#include "app/figures/figure_list.h"

namespace app {
namespace {

const std::vector<Figure> kFigures = {
    {"01-ambient-0.15", "Ambient alone, k_a = 0.15", {{"ambient_015.json", "k_a = 0.15"}}},
    {"02-ambient-0.5", "Ambient alone, k_a = 0.5", {{"ambient_050.json", "k_a = 0.5"}}},
    {"03-diffuse-alone", "Diffuse alone, k_d = 1", {{"diffuse_alone.json", "k_d = 1"}}},
    {"04-specular-alone", "Specular alone, k_s = 0.5", {{"specular_alone.json", "k_s = 0.5"}}},
    {"05-diffuse-pair",
     "Diffuse strength k_d: 1 vs 0.2",
     {{"diffuse_1.json", "k_d = 1"}, {"diffuse_02.json", "k_d = 0.2"}}},
    {"06-ambient-pair",
     "Ambient strength k_a: 1 vs 0.1",
     {{"ambient_1.json", "k_a = 1"}, {"ambient_01.json", "k_a = 0.1"}}},
    {"07-specular-pair",
     "Specular strength k_s: 0.4 vs 1",
     {{"specular_04.json", "k_s = 0.4"}, {"specular_1.json", "k_s = 1"}}},
    {"08-shininess-pair",
     "Shininess n: 32 vs 256",
     {{"shininess_32.json", "n = 32"}, {"shininess_256.json", "n = 256"}}},
    {"09-light-colour-pair",
     "Light colour on the coral cube: white vs green",
     {{"light_white.json", "light (1, 1, 1)"}, {"light_green.json", "light (0, 1, 0)"}}},
    {"10-vertex-highlight",
     "Highlight on a vertex: Gouraud's line vs Phong's spot",
     {{"vertex_highlight_gouraud.json", "Gouraud"}, {"vertex_highlight_phong.json", "Phong"}}},
    {"11-face-highlight",
     "Highlight inside a face: lost by Gouraud, kept by Phong",
     {{"face_highlight_gouraud.json", "Gouraud"}, {"face_highlight_phong.json", "Phong"}}},
    {"12-mach-bands",
     "Mach bands: a coarse sphere, diffuse only",
     {{"mach_bands_gouraud.json", "Gouraud"}, {"mach_bands_phong.json", "Phong"}}},
};

}  // namespace

std::span<const Figure> figures() {
    return kFigures;
}

}  // namespace app

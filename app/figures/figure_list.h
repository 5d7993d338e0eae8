// app/figures/figure_list.h — the lecture figures `vkshade figures` renders: for each, its title
// and its panels, each panel a scene file of scenes/figures/ with the label it gets in a pair.
//
// A figure of one panel shows one image (a term alone); a figure of two shows them side by side
// (a factor pair, Gouraud against Phong). The scene files are built into the executable
// (app/figures/embed_scenes.cmake), so the figures need no data folder at run time.
#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace app {

/// One image of a figure: the scene file (a name in scenes/figures/) and its label.
struct FigurePanel {
    std::string_view scene;  ///< "ambient_015.json"
    std::string_view label;  ///< "k_d = 1"; drawn above the panel in a pair
};

/// One figure: a file name (no extension), the title drawn above it, and one or two panels.
struct Figure {
    std::string_view name;   ///< "01-ambient-0.15": the PNG is NAME.png
    std::string_view title;  ///< "Ambient alone, k_a = 0.15"
    std::vector<FigurePanel> panels;
};

/// Every figure, in the order of the seed's text (terms alone, factor pairs, Gouraud, Mach bands).
std::span<const Figure> figures();

/// The text of the built-in scene file `file` ("ambient_015.json"), or nullopt when there is none.
std::optional<std::string_view> figure_scene_text(std::string_view file);

}  // namespace app

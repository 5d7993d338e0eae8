// app/figures/figure_layout.h — how a figure and the contact sheet are laid out: the title on top,
// in a pair each panel's label above it, the panels side by side, on a dark background.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/image/image.h"

namespace app {

/// A rectangle of an image, in pixels: [x, x + width) × [y, y + height).
struct PixelBox {
    uint32_t x = 0, y = 0, width = 0, height = 0;
};

/// A panel to lay out: its image (all panels of a figure have one size) and its label.
struct PanelImage {
    const engine::ImageRgba8* image = nullptr;
    std::string_view label;
};

/// A figure drawn: its image and where each panel lies in it (copied byte for byte).
struct ComposedFigure {
    engine::ImageRgba8 image;
    std::vector<PixelBox> panels;
};

/// The text scale for panels `panel_height` pixels high: one font unit per 160 pixels, at least 2
/// (stb_easy_font's strokes are 1 pixel wide at scale 1, too thin to read on a slide).
int text_scale_for(uint32_t panel_height);

/// `title` above `panels`, side by side; with two or more panels, each label above its panel.
/// Text is drawn at `text_scale` (smaller where a line would not fit its width). The margin is 6
/// font units and the gap between panels two margins, so on a sheet the panels of a row of
/// singles and of a row of pairs line up.
ComposedFigure compose_figure(std::string_view title, std::span<const PanelImage> panels,
                              int text_scale);

/// One figure of the contact sheet: its title and its panels, already shrunk to the sheet's size.
struct SheetFigure {
    std::string title;
    std::vector<engine::ImageRgba8> panels;
    std::vector<std::string> labels;
};

/// The contact sheet: `heading` on top, then each figure (compose_figure at `text_scale`) in rows
/// of at most `slots` panels, in order; a figure that does not fit its row's end starts the next.
engine::ImageRgba8 compose_sheet(std::string_view heading, std::span<const SheetFigure> figures,
                                 int slots, int text_scale);

}  // namespace app

// app/figures/figure_layout.cpp — a figure's title, labels and panels, and the sheet's rows
// (app/figures/figure_layout.h).
#include "app/figures/figure_layout.h"

#include <algorithm>
#include <cassert>

#include "app/figures/figure_canvas.h"

namespace app {
namespace {

constexpr Rgb kBackground{32, 32, 32};
constexpr Rgb kTitleColour{255, 255, 255};
constexpr Rgb kLabelColour{210, 210, 210};

int margin_for(int scale) {
    return 6 * scale;
}

/// The largest scale up to `scale` at which `text` fits `width` pixels (1 at least).
int fitting_scale(std::string_view text, int scale, int width) {
    while (scale > 1 && text_width(text, scale) > width) {
        --scale;
    }
    return scale;
}

/// Draws `text` centred in [x, x + width), at the largest scale up to `scale` that fits.
void centred_text(engine::ImageRgba8& image, std::string_view text, int x, int y, int width,
                  int scale, Rgb colour) {
    const int s = fitting_scale(text, scale, width);
    const int left = x + std::max(0, (width - text_width(text, s)) / 2);
    // A smaller scale sits on the same baseline band, centred in the line's height.
    draw_text(image, left, y + (text_height(scale) - text_height(s)) / 2, text, s, colour);
}

}  // namespace

int text_scale_for(uint32_t panel_height) {
    return std::max(2, static_cast<int>(panel_height / 160));
}

ComposedFigure compose_figure(std::string_view title, std::span<const PanelImage> panels,
                              int text_scale) {
    assert(!panels.empty() && "compose_figure: a figure has a panel");
    const int s = std::max(1, text_scale);
    const int m = margin_for(s), gap = 2 * m, line = text_height(s);
    const int pw = static_cast<int>(panels[0].image->width);
    const int ph = static_cast<int>(panels[0].image->height);
    const int n = static_cast<int>(panels.size());
    const bool labelled = n > 1;
    const int width = 2 * m + n * pw + (n - 1) * gap;
    const int panels_top = m + line + (labelled ? line : 0) + s * 2;
    const int height = panels_top + ph + m;

    ComposedFigure out{
        blank_image(static_cast<uint32_t>(width), static_cast<uint32_t>(height), kBackground), {}};
    centred_text(out.image, title, m, m, width - 2 * m, s, kTitleColour);
    for (int i = 0; i < n; ++i) {
        const PanelImage& panel = panels[size_t(i)];
        assert(panel.image->width == panels[0].image->width &&
               panel.image->height == panels[0].image->height &&
               "compose_figure: the panels of a figure have one size");
        const int x = m + i * (pw + gap);
        if (labelled) {
            centred_text(out.image, panel.label, x, m + line, pw, s, kLabelColour);
        }
        blit(out.image, *panel.image, x, panels_top);
        out.panels.push_back({static_cast<uint32_t>(x), static_cast<uint32_t>(panels_top),
                              panel.image->width, panel.image->height});
    }
    return out;
}

engine::ImageRgba8 compose_sheet(std::string_view heading, std::span<const SheetFigure> figures,
                                 int slots, int text_scale) {
    const int s = std::max(1, text_scale);
    std::vector<ComposedFigure> cells;
    std::vector<int> cell_slots;
    for (const SheetFigure& figure : figures) {
        std::vector<PanelImage> panels;
        for (size_t i = 0; i < figure.panels.size(); ++i) {
            panels.push_back({&figure.panels[i], i < figure.labels.size()
                                                     ? std::string_view(figure.labels[i])
                                                     : std::string_view()});
        }
        cells.push_back(compose_figure(figure.title, panels, s));
        cell_slots.push_back(static_cast<int>(figure.panels.size()));
    }
    // Rows: cells in order, a new row where the next cell's panels do not fit in `slots`.
    struct Placed {
        size_t cell;
        int x, y;
    };
    std::vector<Placed> placed;
    const int heading_height = 2 * margin_for(s) + text_height(s);
    int x = 0, y = heading_height, used = 0, row_height = 0, width = 0;
    for (size_t i = 0; i < cells.size(); ++i) {
        if (used > 0 && used + cell_slots[i] > slots) {
            y += row_height;
            x = used = row_height = 0;
        }
        placed.push_back({i, x, y});
        x += static_cast<int>(cells[i].image.width);
        used += cell_slots[i];
        row_height = std::max(row_height, static_cast<int>(cells[i].image.height));
        width = std::max(width, x);
    }
    const int height = y + row_height;
    engine::ImageRgba8 sheet = blank_image(static_cast<uint32_t>(std::max(width, 1)),
                                           static_cast<uint32_t>(height), kBackground);
    centred_text(sheet, heading, margin_for(s), margin_for(s), width - 2 * margin_for(s), s,
                 kTitleColour);
    for (const Placed& p : placed) {
        blit(sheet, cells[p.cell].image, p.x, p.y);
    }
    return sheet;
}

}  // namespace app

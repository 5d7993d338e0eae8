// engine/image/heat_legend.cpp — the heat map's legend strip: text (stb_easy_font's quads, filled
// as pixel rectangles), the colour bar and its ticks.
#include "engine/image/heat_legend.h"

#include <algorithm>
#include <cassert>
#include <vector>

#include "engine/image/image_compare.h"

#include <stb_easy_font.h>
#include "engine/image/stb_warnings_off.h"
#include "engine/image/stb_warnings_on.h"

namespace engine {

namespace {

constexpr HeatColor kStripColor{20, 20, 20};
constexpr HeatColor kTextColor{255, 255, 255};
constexpr int kMinWidth = 360;  // legend width in font units: room for the bar and "masked"
constexpr int kLine = 12;       // stb_easy_font's line height

struct Canvas {
    ImageRgba8& image;
    int scale;

    void fill(int x0, int y0, int x1, int y1, HeatColor c) {
        const int w = static_cast<int>(image.width), h = static_cast<int>(image.height);
        for (int y = std::max(y0, 0); y < std::min(y1, h); ++y) {
            for (int x = std::max(x0, 0); x < std::min(x1, w); ++x) {
                uint8_t* p = &image.bytes[(size_t(y) * image.width + size_t(x)) * 4];
                p[0] = c.r;
                p[1] = c.g;
                p[2] = c.b;
                p[3] = 255;
            }
        }
    }

    // Width of `text` in pixels at this scale.
    int text_width(std::string text) const { return stb_easy_font_width(text.data()) * scale; }

    // Draws `text` with its top-left corner at (x, y); characters outside printable ASCII are
    // drawn as '?' (stb_easy_font indexes its tables by the character).
    void text(int x, int y, std::string text) {
        for (char& c : text) {
            c = c >= 32 && c <= 126 ? c : '?';
        }
        std::vector<float> quads(text.size() * 300);  // ~270 bytes per character, in floats
        const int count = stb_easy_font_print(0.0f, 0.0f, text.data(), nullptr, quads.data(),
                                              static_cast<int>(quads.size() * sizeof(float)));
        for (int q = 0; q < count; ++q) {
            const float* v = &quads[size_t(q) * 16];  // 4 vertices of x, y, z, colour
            const int x0 = static_cast<int>(v[0]), y0 = static_cast<int>(v[1]);
            const int x1 = static_cast<int>(v[8]), y1 = static_cast<int>(v[9]);
            fill(x + x0 * scale, y + y0 * scale, x + x1 * scale, y + y1 * scale, kTextColor);
        }
    }
};

}  // namespace

ImageRgba8 with_heat_legend(const ImageRgba8& map, const HeatLegend& legend) {
    assert(legend.full_scale > 0.0 && "with_heat_legend: full_scale must be positive");
    const int s = map.width >= 800 ? 2 : 1;
    const int margin = 8 * s, line = kLine * s;
    const int lines = static_cast<int>(legend.lines.size());
    const int bar_top = margin + lines * line + 2 * s, bar_height = 12 * s;
    const int ticks_top = bar_top + bar_height + 3 * s;
    const int strip = ticks_top + line + (legend.marker ? line : 0) + margin;

    ImageRgba8 out{std::max(map.width, static_cast<uint32_t>(kMinWidth * s)),
                   map.height + static_cast<uint32_t>(strip),
                   {}};
    out.bytes.assign(size_t{out.width} * out.height * 4, 0);
    Canvas canvas{out, s};
    canvas.fill(0, 0, static_cast<int>(out.width), static_cast<int>(out.height), kStripColor);
    for (uint32_t y = 0; y < map.height; ++y) {
        std::copy_n(&map.bytes[size_t{y} * map.width * 4], size_t{map.width} * 4,
                    &out.bytes[size_t{y} * out.width * 4]);
    }
    const int top = static_cast<int>(map.height);
    for (int i = 0; i < lines; ++i) {
        canvas.text(margin, top + margin + i * line, legend.lines[size_t(i)]);
    }

    // The bar, then the masked swatch to its right.
    const int swatch = 12 * s, gap = 10 * s;
    const int masked_width = canvas.text_width("masked");
    const int bar_width = std::min(
        static_cast<int>(out.width) - 2 * margin - 2 * gap - swatch - masked_width, 480 * s);
    for (int x = 0; x < bar_width; ++x) {
        const double d = legend.full_scale * (x + 0.5) / bar_width;
        canvas.fill(margin + x, top + bar_top, margin + x + 1, top + bar_top + bar_height,
                    heat_color(d, legend.full_scale));
    }
    const int swatch_x = margin + bar_width + gap;
    canvas.fill(swatch_x, top + bar_top, swatch_x + swatch, top + bar_top + bar_height,
                kMaskedColor);
    canvas.text(swatch_x + swatch + 4 * s, top + bar_top + 3 * s, "masked");

    // Tick labels centred under 0, 1/3, 2/3 and 3/3 of the bar, kept inside the strip.
    const auto bar_x = [&](double fraction) {
        return margin + static_cast<int>(fraction * (bar_width - 1));
    };
    for (size_t i = 0; i < legend.tick_labels.size() && i < 4; ++i) {
        const int x = bar_x(double(i) / 3.0);
        canvas.fill(x, top + bar_top + bar_height, x + s, top + ticks_top, kTextColor);
        const int w = canvas.text_width(legend.tick_labels[i]);
        const int left = std::clamp(x - w / 2, margin / 2, margin + bar_width - w);
        canvas.text(left, top + ticks_top + s, legend.tick_labels[i]);
    }
    if (legend.marker && legend.marker->first >= 0.0 && legend.marker->first <= legend.full_scale) {
        const int x = bar_x(legend.marker->first / legend.full_scale);
        canvas.fill(x, top + bar_top - 2 * s, x + s, top + bar_top + bar_height + 2 * s,
                    kTextColor);
        const std::string label = "^ " + legend.marker->second;
        const int left =
            std::clamp(x - s, margin / 2, static_cast<int>(out.width) - canvas.text_width(label));
        canvas.text(left, top + ticks_top + line + s, label);
    }
    return out;
}

}  // namespace engine

// app/figures/figure_canvas.h — drawing on an RGBA8 image for the figures: filled rectangles,
// images copied in 1:1 or shrunk, and text (stb_easy_font's strokes, scaled by whole pixels).
#pragma once

#include <cstdint>
#include <string_view>

#include "engine/image/image.h"

namespace app {

struct Rgb {
    uint8_t r = 0, g = 0, b = 0;
};

/// An opaque image of `width` × `height` in `colour`.
engine::ImageRgba8 blank_image(uint32_t width, uint32_t height, Rgb colour);

/// The height of a line of text at `scale` (stb_easy_font's 12 units a line, times scale).
int text_height(int scale);

/// The width of `text` at `scale`, in pixels.
int text_width(std::string_view text, int scale);

/// Draws `text` (printable ASCII; anything else as '?') with its top-left corner at (x, y), each
/// font unit `scale` × `scale` pixels; what falls outside the image is clipped.
void draw_text(engine::ImageRgba8& image, int x, int y, std::string_view text, int scale,
               Rgb colour);

/// Fills [x0, x1) × [y0, y1), clipped to the image.
void fill_rect(engine::ImageRgba8& image, int x0, int y0, int x1, int y1, Rgb colour);

/// Copies `source` into `image` with its top-left pixel at (x, y), byte for byte; what falls
/// outside `image` is clipped.
void blit(engine::ImageRgba8& image, const engine::ImageRgba8& source, int x, int y);

/// `source` shrunk (or kept) to `width` × `height`: each pixel the mean of the source pixels its
/// box covers, so a highlight or a thin line stays visible at a contact sheet's size.
engine::ImageRgba8 shrink(const engine::ImageRgba8& source, uint32_t width, uint32_t height);

}  // namespace app

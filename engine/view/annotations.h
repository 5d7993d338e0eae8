// engine/view/annotations.h — what the compare views draw over the images: the split line with
// "Phong" and "Gouraud" (or "mistake" and "correct") beside it, the pair view's two labels under
// its two images, or
// the heat map's colour scale with its numbers, laid out in pixels of the view region, at a scale
// that grows with the region's height (annotation_scale; the rule is in docs/views.md).
//
// The composite shader (shaders/composite.frag) draws them with the 5×8 font this block carries, so
// the viewer and a headless render of the same view show the same pixels with no font file and no
// ImGui. Text is stored as glyph indices into that font (kGlyphs below lists its characters in
// the shader's order).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "engine/view/view_settings.h"

namespace engine::view {

/// The font's characters, in the order of annotations.cpp's glyph rows; any other character is
/// drawn as a space.
inline constexpr std::string_view kGlyphs = " 0123456789.-+|PGadeghnorubcfijklmpqstvwxyz/";
inline constexpr int kGlyphWidth = 5;    ///< pixels of the font, before scaling
inline constexpr int kGlyphHeight = 8;   ///< 7 above the baseline, 1 for descenders
inline constexpr int kGlyphAdvance = 6;  ///< one column between characters
inline constexpr int kMaxLabels = 8;
inline constexpr int kMaxTextBytes = 128;

/// A rectangle [x0, x1) × [y0, y1) in view-region pixels; empty when x1 <= x0.
struct PixelRect {
    int32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    bool contains(const PixelRect& r) const {
        return r.x0 >= x0 && r.y0 >= y0 && r.x1 <= x1 && r.y1 <= y1;
    }
};

/// Mirrors composite.frag's `Annotations` uniform block (std140).
struct AnnotationBlock {
    std::array<int32_t, 4 * kMaxLabels> labels{};    ///< per label: x, y, first byte, byte count
    std::array<uint32_t, kMaxTextBytes / 4> text{};  ///< glyph indices, 4 per word, low byte first
    std::array<int32_t, 4> bar{};                    ///< colour scale rectangle x0, y0, x1, y1
    std::array<int32_t, 4> box{};                    ///< dark backing behind the scale
    std::array<int32_t, 4> misc{};                   ///< label count, glyph scale, line x0, x1
    /// The font, one byte a glyph row (glyph g's row r is byte 8g + r), low byte first.
    std::array<uint32_t, kGlyphs.size() * kGlyphHeight / 4> font{};
};
static_assert(sizeof(AnnotationBlock) ==
                  16 * kMaxLabels + kMaxTextBytes + 48 + kGlyphs.size() * kGlyphHeight,
              "must match composite.frag's Annotations block");

/// Screen pixels per font pixel of the labels, the split line's width (at least 2) and the
/// colour scale in a view region of `width` × `height`: max(2, round(height / 150)), at least
/// round(2 · ui_scale), at most what lets the view's widest annotation fit the region (never
/// below 1).
int annotation_scale(const ViewSettings& settings, uint32_t width, uint32_t height);

/// The annotations of `settings` in a view region of `width` × `height` pixels. Every label lies
/// inside the region when the region is large enough to hold it (the numbers of a 300 px wide
/// region still fit).
AnnotationBlock annotate(const ViewSettings& settings, uint32_t width, uint32_t height);

/// The rectangle label `index` of `block` covers (for tests), or an empty one.
PixelRect label_rect(const AnnotationBlock& block, int index);

}  // namespace engine::view

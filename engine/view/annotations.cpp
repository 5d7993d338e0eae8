// engine/view/annotations.cpp — the split line, the labels and the colour scale, in pixels.
#include "engine/view/annotations.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "engine/view/pair_layout.h"
#include "engine/view/terms_layout.h"

namespace engine::view {

namespace {

// 5x7 glyphs and a row for descenders, one row per entry (bit 4 = leftmost column), in the order
// of kGlyphs. composite.frag reads them from the uniform block.
constexpr std::array<uint8_t, kGlyphs.size() * kGlyphHeight> kFontRows{
    0,  0,  0,  0,  0,  0,  0,  0,   // space
    14, 17, 19, 21, 25, 17, 14, 0,   // 0
    4,  12, 4,  4,  4,  4,  14, 0,   // 1
    14, 17, 1,  2,  4,  8,  31, 0,   // 2
    31, 2,  4,  2,  1,  17, 14, 0,   // 3
    2,  6,  10, 18, 31, 2,  2,  0,   // 4
    31, 16, 30, 1,  1,  17, 14, 0,   // 5
    6,  8,  16, 30, 17, 17, 14, 0,   // 6
    31, 1,  2,  4,  8,  8,  8,  0,   // 7
    14, 17, 17, 14, 17, 17, 14, 0,   // 8
    14, 17, 17, 15, 1,  2,  12, 0,   // 9
    0,  0,  0,  0,  0,  12, 12, 0,   // .
    0,  0,  0,  31, 0,  0,  0,  0,   // -
    0,  4,  4,  31, 4,  4,  0,  0,   // +
    4,  4,  4,  4,  4,  4,  4,  0,   // |
    30, 17, 17, 30, 16, 16, 16, 0,   // P
    14, 17, 16, 23, 17, 17, 15, 0,   // G
    0,  0,  14, 1,  15, 17, 15, 0,   // a
    1,  1,  13, 19, 17, 17, 15, 0,   // d
    0,  0,  14, 17, 31, 16, 14, 0,   // e
    0,  0,  15, 17, 17, 15, 1,  14,  // g
    16, 16, 22, 25, 17, 17, 17, 0,   // h
    0,  0,  22, 25, 17, 17, 17, 0,   // n
    0,  0,  14, 17, 17, 17, 14, 0,   // o
    0,  0,  22, 25, 16, 16, 16, 0,   // r
    0,  0,  17, 17, 17, 19, 13, 0,   // u
    16, 16, 22, 25, 17, 17, 30, 0,   // b
    0,  0,  14, 16, 16, 17, 14, 0,   // c
    6,  9,  8,  28, 8,  8,  8,  0,   // f
    4,  0,  12, 4,  4,  4,  14, 0,   // i
    2,  0,  6,  2,  2,  2,  18, 12,  // j
    16, 16, 18, 20, 24, 20, 18, 0,   // k
    12, 4,  4,  4,  4,  4,  14, 0,   // l
    0,  0,  26, 21, 21, 17, 17, 0,   // m
    0,  0,  30, 17, 17, 30, 16, 16,  // p
    0,  0,  15, 17, 17, 15, 1,  1,   // q
    0,  0,  15, 16, 14, 1,  30, 0,   // s
    8,  8,  28, 8,  8,  9,  6,  0,   // t
    0,  0,  17, 17, 17, 10, 4,  0,   // v
    0,  0,  17, 17, 21, 21, 10, 0,   // w
    0,  0,  17, 10, 4,  10, 17, 0,   // x
    0,  0,  17, 17, 17, 15, 1,  14,  // y
    0,  0,  31, 2,  4,  8,  31, 0,   // z
    0,  1,  2,  4,  8,  16, 0,  0,   // /
};

/// Appends labels as glyph indices; a label that does not fit the block is left out.
class Writer {
  public:
    Writer(AnnotationBlock& block, int scale) : block_(block), scale_(scale) {}

    int width_of(std::string_view text) const {
        return text.empty() ? 0 : int(text.size()) * kGlyphAdvance * scale_ - scale_;
    }
    int height() const { return kGlyphHeight * scale_; }

    void add(int32_t x, int32_t y, std::string_view text) {
        if (count_ == kMaxLabels || used_ + int(text.size()) > kMaxTextBytes) {
            return;
        }
        const int first = used_;
        for (char c : text) {
            const size_t glyph = kGlyphs.find(c);
            const uint32_t index = glyph == std::string_view::npos ? 0u : uint32_t(glyph);
            block_.text[size_t(used_ / 4)] |= index << (8 * (used_ % 4));
            ++used_;
        }
        const size_t at = size_t(count_) * 4;
        block_.labels[at] = x;
        block_.labels[at + 1] = y;
        block_.labels[at + 2] = first;
        block_.labels[at + 3] = int32_t(text.size());
        ++count_;
        block_.misc[0] = count_;
    }

  private:
    AnnotationBlock& block_;
    int scale_;
    int count_ = 0;
    int used_ = 0;
};

/// The labels of the two images: "Phong" and "Gouraud", or "mistake" and "correct".
std::array<std::string_view, 2> side_names(const ViewSettings& s) {
    if (s.contrast == Contrast::kMistake) {
        return {"mistake", "correct"};
    }
    return {"Phong", "Gouraud"};
}

void split_annotations(const ViewSettings& s, uint32_t width, uint32_t height, int scale,
                       AnnotationBlock& block) {
    Writer w(block, scale);
    const float split_x = s.split * float(width);
    const int line = std::max(2, scale);
    const int x0 = int(std::lround(split_x)) - line / 2;
    block.misc[2] = x0;
    block.misc[3] = x0 + line;
    const int margin = 4 * scale;
    const int y = int(height) - margin - w.height();
    const auto [left, right] = side_names(s);
    w.add(x0 - margin - w.width_of(left), y, left);
    w.add(x0 + line + margin, y, right);
}

void difference_annotations(const ViewSettings& s, uint32_t width, uint32_t height, int scale,
                            AnnotationBlock& block) {
    Writer w(block, scale);
    const int margin = 8 * scale, pad = 4 * scale, gap = 2 * scale;
    // Three thirds, each wide enough for "0.000333", the longest number the scale can show.
    const int bar_width = 3 * 50 * scale, bar_height = kGlyphHeight * scale;
    PixelRect box;
    box.x1 = int(width) - margin;
    box.y1 = int(height) - margin;
    box.x0 = box.x1 - bar_width - 2 * pad;
    box.y0 = box.y1 - (2 * pad + 2 * w.height() + 2 * gap + bar_height);
    const PixelRect bar{box.x0 + pad, box.y0 + pad + w.height() + gap, box.x1 - pad,
                        box.y0 + pad + w.height() + gap + bar_height};
    block.box = {box.x0, box.y0, box.x1, box.y1};
    block.bar = {bar.x0, bar.y0, bar.x1, bar.y1};
    const auto [first, second] = side_names(s);
    w.add(bar.x0, box.y0 + pad, "|" + std::string(first) + " - " + std::string(second) + "|");
    const int numbers_y = bar.y1 + gap;
    // 0, a third, two thirds and all of the scale under the bar: the ends align with the bar's
    // ends (so the last number never leaves the box), the middle two centre on their thirds and
    // move left as far as the number after them needs.
    std::array<std::string, 4> text;
    std::array<int, 4> x{};
    for (int i = 0; i <= 3; ++i) {
        char buffer[32];
        std::snprintf(buffer, sizeof(buffer), "%.3g", double(s.diff_scale) * i / 3.0);
        text[size_t(i)] = buffer;
        const int at = bar.x0 + (bar.x1 - bar.x0) * i / 3;
        const int text_width = w.width_of(buffer);
        x[size_t(i)] = i == 0 ? at : i == 3 ? at - text_width : at - text_width / 2;
    }
    for (int i = 2; i >= 1; --i) {
        const int next = x[size_t(i) + 1] - 2 * gap;
        x[size_t(i)] = std::min(x[size_t(i)], next - w.width_of(text[size_t(i)]));
    }
    for (int i = 0; i <= 3; ++i) {
        w.add(x[size_t(i)], numbers_y, text[size_t(i)]);
    }
}

void pair_annotations(const ViewSettings& s, uint32_t width, uint32_t height, int scale,
                      AnnotationBlock& block) {
    Writer w(block, scale);
    const PairLayout layout = pair_layout(width, height);
    // Centred under each image, in the black bar below it.
    const int y = layout.left.y1 + 4 * scale;
    const auto under = [&](const PixelRect& image, std::string_view text) {
        w.add((image.x0 + image.x1 - w.width_of(text)) / 2, y, text);
    };
    const auto [left, right] = side_names(s);
    under(layout.left, left);
    under(layout.right, right);
}

void terms_annotations(uint32_t width, uint32_t height, int scale, AnnotationBlock& block) {
    Writer w(block, scale);
    const TermsLayout layout = terms_layout(width, height);
    // In each cell's top-left corner, over the scene's background.
    const int margin = 4 * scale;
    const std::array<std::string_view, 4> names{"ambient", "diffuse", "specular", "sum"};
    for (size_t i = 0; i < names.size(); ++i) {
        w.add(layout.cells[i].x0 + margin, layout.cells[i].y0 + margin, names[i]);
    }
}

/// The region a view's annotations need, in font pixels (annotation_scale divides by these):
/// split: "Gouraud" (the longest label, 7 letters like "mistake" and "correct"), the line and
/// margins on each side of a middle line;
/// difference: the scale's box (150 wide, 36 high) and its margins; pair: "Gouraud" and its
/// margins in each half, and a bar below the images (a quarter of the height) that holds the
/// label and its margin; terms: "specular" and its margins in half the width and the label and
/// its margins in half the height.
struct Footprint {
    int width = 1, height = 1;
};
Footprint footprint(ViewMode mode) {
    switch (mode) {
        case ViewMode::kSplit:
            return {92, 12};
        case ViewMode::kDifference:
            return {174, 44};
        case ViewMode::kPair:
            return {100, 48};
        case ViewMode::kTerms:
            return {112, 32};
        case ViewMode::kSingle:
            break;
    }
    return {1, 1};
}

}  // namespace

int annotation_scale(const ViewSettings& settings, uint32_t width, uint32_t height) {
    constexpr double kImagePixelsPerFontPixel = 150.0;
    const int by_height = std::max(2, int(std::lround(double(height) / kImagePixelsPerFontPixel)));
    const int by_monitor = int(std::lround(2.0 * double(settings.ui_scale)));
    const Footprint need = footprint(settings.mode);
    const int fits = std::min(int(width) / need.width, int(height) / need.height);
    return std::max(1, std::min(std::max(by_height, by_monitor), fits));
}

const char* to_string(ViewMode mode) {
    for (const ViewModeName& v : kViewModeNames) {
        if (v.mode == mode) {
            return v.name;
        }
    }
    return kViewModeNames[0].name;
}

AnnotationBlock annotate(const ViewSettings& settings, uint32_t width, uint32_t height) {
    AnnotationBlock block;
    for (size_t i = 0; i < kFontRows.size(); ++i) {
        block.font[i / 4] |= uint32_t{kFontRows[i]} << (8 * (i % 4));
    }
    const int scale = annotation_scale(settings, width, height);
    block.misc[1] = scale;
    block.misc[2] = block.misc[3] = -1;  // no line
    if (settings.mode == ViewMode::kSplit) {
        split_annotations(settings, width, height, scale, block);
    } else if (settings.mode == ViewMode::kDifference) {
        difference_annotations(settings, width, height, scale, block);
    } else if (settings.mode == ViewMode::kPair) {
        pair_annotations(settings, width, height, scale, block);
    } else if (settings.mode == ViewMode::kTerms) {
        terms_annotations(width, height, scale, block);
    }
    return block;
}

PixelRect label_rect(const AnnotationBlock& block, int index) {
    if (index < 0 || index >= block.misc[0]) {
        return {};
    }
    const size_t at = size_t(index) * 4;
    const int scale = block.misc[1];
    const int32_t x = block.labels[at], y = block.labels[at + 1], n = block.labels[at + 3];
    return {x, y, x + n * kGlyphAdvance * scale - scale, y + kGlyphHeight * scale};
}

}  // namespace engine::view

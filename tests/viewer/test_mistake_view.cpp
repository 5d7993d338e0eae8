// tests/viewer/test_mistake_view.cpp — with a classic mistake drawn (--mistake), the compare views
// show the mistake against the correct image in the scene's own shading, labelled "mistake" and
// "correct" (issue 24: each mistake shown with its difference from the correct image).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "engine/image/image_compare.h"
#include "engine/view/annotations.h"
#include "engine/view/pair_layout.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/view_render.h"

namespace vkshade_test {
namespace {

using engine::Mistake;
using engine::Shading;
using engine::view::Contrast;
using engine::view::ViewMode;
using engine::view::ViewSettings;

engine::SceneParams with_mistake(Shading shading, Mistake mistake = Mistake::kReflectSign) {
    engine::SceneParams p;
    p.width = 320;
    p.height = 240;
    p.shading = shading;
    p.mistake = mistake;
    return p;
}

/// Largest channel difference of the two images over [x0, x1) × [y0, y1).
int max_diff(const engine::ImageRgba8& a, const engine::ImageRgba8& b, int x0, int x1, int y0,
             int y1) {
    int worst = 0;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            for (size_t c = 0; c < 3; ++c) {
                const size_t i = (size_t(y) * a.width + size_t(x)) * 4 + c;
                worst = std::max(worst, std::abs(int(a.bytes[i]) - int(b.bytes[i])));
            }
        }
    }
    return worst;
}

class MistakeView : public GpuTest {};

TEST_F(MistakeView, SplitShowsTheMistakeLeftAndTheCorrectImageRightInTheScenesShading) {
    for (const Shading shading : {Shading::kPhong, Shading::kGouraud}) {
        const engine::SceneParams wrong = with_mistake(shading);
        engine::SceneParams right = wrong;
        right.mistake = Mistake::kNone;
        const auto mistake_image = render(wrong, view(ViewMode::kSingle));
        const auto correct_image = render(right, view(ViewMode::kSingle));
        ASSERT_GT(max_diff(mistake_image, correct_image, 0, 320, 0, 240), 20)
            << "the mistake must show on this scene for the test to mean anything";
        ViewSettings split = view(ViewMode::kSplit);
        split.contrast = Contrast::kMistake;
        const auto block = engine::view::annotate(split, 320, 240);
        const int label_top = engine::view::label_rect(block, 0).y0;
        const auto shown = render(wrong, view(ViewMode::kSplit));
        // ±1: the composite rounds the float image once more (as for Phong | Gouraud).
        EXPECT_LE(max_diff(shown, mistake_image, 0, block.misc[2], 0, label_top), 1);
        EXPECT_LE(max_diff(shown, correct_image, block.misc[3], 320, 0, label_top), 1);
    }
}

TEST_F(MistakeView, DifferenceIsTheHeatMapOfTheMistakeAgainstTheCorrectImage) {
    const engine::SceneParams wrong = with_mistake(Shading::kGouraud, Mistake::kUnclampedDiffuse);
    engine::SceneParams right = wrong;
    right.mistake = Mistake::kNone;
    const ViewSettings diff = view(ViewMode::kDifference);
    const auto expected = engine::difference_heat_map(render_float(wrong), render_float(right), {},
                                                      double(diff.diff_scale));
    const auto shown = render(wrong, diff);
    ViewSettings labelled = diff;
    labelled.contrast = Contrast::kMistake;
    const auto block = engine::view::annotate(labelled, 320, 240);
    EXPECT_LE(max_diff(shown, expected, 0, 320, 0, block.box[1]), 1);
    // Not the Phong | Gouraud heat map of the same (mistaken) scene.
    engine::SceneParams phong = wrong;
    phong.shading = Shading::kPhong;
    const auto shadings = engine::difference_heat_map(render_float(phong), render_float(wrong), {},
                                                      double(diff.diff_scale));
    EXPECT_GT(max_diff(shown, shadings, 0, 320, 0, block.box[1]), 20);
}

TEST_F(MistakeView, PairShowsTheMistakeAndTheCorrectSceneEachAtTheHalfSize) {
    const engine::SceneParams wrong = with_mistake(Shading::kPhong);
    const auto shown = render(wrong, view(ViewMode::kPair));
    const engine::view::PairLayout layout = engine::view::pair_layout(320, 240);
    engine::SceneParams half = wrong;
    half.width = layout.image_width;
    half.height = layout.image_height;
    const auto mistake_half = render(half, view(ViewMode::kSingle));
    half.mistake = Mistake::kNone;
    const auto correct_half = render(half, view(ViewMode::kSingle));
    const auto cut = [&](const engine::view::PixelRect& r) {
        engine::ImageRgba8 out{uint32_t(r.x1 - r.x0), uint32_t(r.y1 - r.y0), {}};
        for (int y = r.y0; y < r.y1; ++y) {
            const size_t from = (size_t(y) * shown.width + size_t(r.x0)) * 4;
            out.bytes.insert(out.bytes.end(), shown.bytes.begin() + long(from),
                             shown.bytes.begin() + long(from + size_t(r.x1 - r.x0) * 4));
        }
        return out;
    };
    const int w = int(layout.image_width), h = int(layout.image_height);
    EXPECT_LE(max_diff(cut(layout.left), mistake_half, 0, w, 0, h), 1);
    EXPECT_LE(max_diff(cut(layout.right), correct_half, 0, w, 0, h), 1);
}

TEST_F(MistakeView, TheLabelsSayMistakeAndCorrect) {
    ViewSettings split = view(ViewMode::kSplit);
    ViewSettings named = split;
    named.contrast = Contrast::kMistake;
    for (const ViewSettings& s : {split, named}) {
        const auto block = engine::view::annotate(s, 320, 240);
        ASSERT_EQ(block.misc[0], 2);
        // Both labels' glyph indices, one after the other (label i's byte count is labels[4i+3]).
        const int bytes = block.labels[3] + block.labels[7];
        std::string text;
        for (int i = 0; i < bytes; ++i) {
            const uint32_t glyph = (block.text[size_t(i / 4)] >> (8 * (i % 4))) & 0xffu;
            text += engine::view::kGlyphs[glyph];
        }
        EXPECT_EQ(text, s.contrast == Contrast::kMistake ? "mistakecorrect" : "PhongGouraud");
    }
    // Drawn: the label pixels of the mistake scene's split view differ from a Phong | Gouraud
    // label's.
    const auto shown = render(with_mistake(Shading::kPhong), split);
    const auto plain = render(with_mistake(Shading::kPhong, Mistake::kNone), split);
    const auto block = engine::view::annotate(named, 320, 240);
    const auto r = engine::view::label_rect(block, 1);
    EXPECT_GT(max_diff(shown, plain, r.x0, r.x1, r.y0, r.y1), 100) << "\"correct\" for \"Gouraud\"";
}

TEST(AnnotationFont, EveryGlyphButTheSpaceIsDrawnAndNoTwoAreAlike) {
    const auto block = engine::view::annotate(view(ViewMode::kSplit), 320, 240);
    std::set<std::vector<uint32_t>> seen;
    for (size_t g = 0; g < engine::view::kGlyphs.size(); ++g) {
        std::vector<uint32_t> rows;
        for (size_t r = 0; r < size_t(engine::view::kGlyphHeight); ++r) {
            const size_t byte = g * size_t(engine::view::kGlyphHeight) + r;
            rows.push_back((block.font[byte / 4] >> (8 * (byte % 4))) & 0xffu);
        }
        const bool blank = std::ranges::all_of(rows, [](uint32_t row) { return row == 0; });
        EXPECT_EQ(blank, g == 0) << "glyph '" << engine::view::kGlyphs[g] << "'";
        EXPECT_TRUE(seen.insert(rows).second) << "glyph '" << engine::view::kGlyphs[g] << "'";
        EXPECT_TRUE(std::ranges::all_of(rows, [](uint32_t row) { return row < 32; }))
            << "5 columns";
    }
}

}  // namespace
}  // namespace vkshade_test

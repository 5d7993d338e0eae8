// tests/viewer/test_terms_view.cpp — the terms view headless (`--view terms`, issue 23.1): a 2×2
// grid of ambient | diffuse | specular | sum with one camera, each cell the single view of that
// term (--terms) at terms_layout's size, labelled in its corner; the labels grow with the image
// height as the pair view's do (annotation_scale, docs/views.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "engine/view/annotations.h"
#include "engine/view/render_view.h"
#include "engine/view/terms_layout.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/view_render.h"

namespace vkshade_test {
namespace {

using engine::Terms;
using engine::view::PixelRect;
using engine::view::ViewMode;

engine::SceneParams scene(uint32_t width, uint32_t height, Terms terms = {}) {
    engine::SceneParams p;
    p.width = width;
    p.height = height;
    p.terms = terms;
    return p;
}

const uint8_t* pixel(const engine::ImageRgba8& img, int x, int y) {
    return &img.bytes[(size_t(y) * img.width + size_t(x)) * 4];
}

/// Largest channel difference between `shown`'s rectangle `r` and `single` (its size), outside
/// the rectangle `skip` (the label drawn over the cell).
int max_diff_in(const engine::ImageRgba8& shown, const PixelRect& r,
                const engine::ImageRgba8& single, const PixelRect& skip) {
    if (int(single.width) != r.x1 - r.x0 || int(single.height) != r.y1 - r.y0) {
        return 256;
    }
    int worst = 0;
    for (int y = r.y0; y < r.y1; ++y) {
        for (int x = r.x0; x < r.x1; ++x) {
            if (x >= skip.x0 && x < skip.x1 && y >= skip.y0 && y < skip.y1) {
                continue;
            }
            const uint8_t* a = pixel(shown, x, y);
            const uint8_t* b = pixel(single, x - r.x0, y - r.y0);
            for (int c = 0; c < 3; ++c) {
                worst = std::max(worst, std::abs(int(a[c]) - int(b[c])));
            }
        }
    }
    return worst;
}

int white_rows(const engine::ImageRgba8& img, const PixelRect& r) {
    int top = r.y1, bottom = r.y0;
    for (int y = r.y0; y < r.y1; ++y) {
        for (int x = r.x0; x < r.x1; ++x) {
            const uint8_t* p = pixel(img, x, y);
            if (p[0] == 255 && p[1] == 255 && p[2] == 255) {
                top = std::min(top, y);
                bottom = std::max(bottom, y + 1);
            }
        }
    }
    return std::max(0, bottom - top);
}

class TermsView : public GpuTest {};

TEST_F(TermsView, EachCellIsTheSingleViewOfItsTermAtTheQuarterSize) {
    for (const auto& [width, height] : {std::pair{320u, 240u}, std::pair{501u, 281u}}) {
        SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
        const auto layout = engine::view::terms_layout(width, height);
        ASSERT_EQ(layout.image_width, width / 2);
        ASSERT_EQ(layout.image_height, height / 2);
        const auto shown = render(scene(width, height), view(ViewMode::kTerms));
        ASSERT_EQ(shown.width, width);
        ASSERT_EQ(shown.height, height);
        const auto block = engine::view::annotate(view(ViewMode::kTerms), width, height);
        ASSERT_EQ(block.misc[0], 4) << "four labels";
        const std::array<Terms, 4> cells{Terms{true, false, false}, Terms{false, true, false},
                                         Terms{false, false, true}, Terms{}};
        std::array<engine::ImageRgba8, 4> singles;
        for (size_t i = 0; i < cells.size(); ++i) {
            singles[i] = render(scene(layout.image_width, layout.image_height, cells[i]),
                                view(ViewMode::kSingle));
            const PixelRect label = engine::view::label_rect(block, int(i));
            EXPECT_TRUE(layout.cells[i].contains(label)) << "label " << i << " in its cell";
            EXPECT_GT(white_rows(shown, label), 0) << "label " << i << " is drawn";
            // ±1: the composite rounds the float image once more (as the pair view's test says).
            EXPECT_LE(max_diff_in(shown, layout.cells[i], singles[i], label), 1) << "cell " << i;
        }
        // The cells are told apart: the ambient cell is not the diffuse term's.
        EXPECT_GT(max_diff_in(shown, layout.cells[0], singles[1], {}), 20);
    }
}

TEST_F(TermsView, LabelsGrowWithTheImageHeight) {
    const auto label_height = [&](uint32_t width, uint32_t height) {
        const auto shown = render(scene(width, height), view(ViewMode::kTerms));
        const auto block = engine::view::annotate(view(ViewMode::kTerms), width, height);
        // "diffuse": the f's top to the baseline, 7 of the font's 8 rows.
        return white_rows(shown, engine::view::label_rect(block, 1));
    };
    EXPECT_EQ(label_height(640, 360), 7 * 2) << "at least 2 screen pixels a font pixel";
    EXPECT_EQ(label_height(1920, 1080), 7 * 7) << "1080 / 150 = 7.2 pixels a font pixel";
}

TEST_F(TermsView, TheViewIsNamedTerms) {
    EXPECT_STREQ(engine::view::to_string(ViewMode::kTerms), "terms");
}

}  // namespace
}  // namespace vkshade_test

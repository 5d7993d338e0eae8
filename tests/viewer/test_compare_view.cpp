// tests/viewer/test_compare_view.cpp — the compare views headless (engine/view/): what the viewer
// shows in split and difference view is Phong beside Gouraud and the heat map of their float
// images, with its line, labels and scale inside the view, and a float target is made only for a
// view that needs one. The viewer's window is checked against the same renders in
// test_viewer.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "engine/image/image_compare.h"
#include "engine/rendering/render_target.h"
#include "engine/view/annotations.h"
#include "engine/view/compare_view.h"
#include "engine/view/render_view.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/view_render.h"

namespace vkshade_test {
namespace {

using engine::view::ViewMode;
using engine::view::ViewSettings;

engine::SceneParams scene(uint32_t width = 320, uint32_t height = 240) {
    engine::SceneParams p;
    p.width = width;
    p.height = height;
    return p;
}

struct Rgb {
    int r, g, b;
};
Rgb at(const engine::ImageRgba8& img, int x, int y) {
    const size_t i = (size_t(y) * img.width + size_t(x)) * 4;
    return {img.bytes[i], img.bytes[i + 1], img.bytes[i + 2]};
}

/// Largest channel difference over [x0, x1) × [y0, y1).
int max_diff(const engine::ImageRgba8& a, const engine::ImageRgba8& b, int x0, int x1, int y0,
             int y1) {
    int worst = 0;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            const Rgb p = at(a, x, y), q = at(b, x, y);
            worst =
                std::max({worst, std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
        }
    }
    return worst;
}

int white_pixels(const engine::ImageRgba8& img, const engine::view::PixelRect& r) {
    int n = 0;
    for (int y = r.y0; y < r.y1; ++y) {
        for (int x = r.x0; x < r.x1; ++x) {
            const Rgb p = at(img, x, y);
            n += p.r == 255 && p.g == 255 && p.b == 255;
        }
    }
    return n;
}

class CompareView : public GpuTest {};

TEST_F(CompareView, SplitShowsPhongLeftOfTheLineAndGouraudRightOfIt) {
    const engine::SceneParams p = scene();
    engine::SceneParams gouraud_params = p;
    gouraud_params.shading = engine::Shading::kGouraud;
    const auto phong = render(p, view(ViewMode::kSingle));
    const auto gouraud = render(gouraud_params, view(ViewMode::kSingle));
    ViewSettings split = view(ViewMode::kSplit);
    split.split = 0.5f;
    const auto shown = render(p, split);
    ASSERT_EQ(shown.width, 320u);
    const auto block = engine::view::annotate(split, 320, 240);
    const int label_top = engine::view::label_rect(block, 0).y0;
    // ±1: the single view rounds the shader's output to UNORM, the composite rounds the float
    // image's value (the same number) once more through its own write.
    EXPECT_LE(max_diff(shown, phong, 0, block.misc[2], 0, label_top), 1);
    EXPECT_LE(max_diff(shown, gouraud, block.misc[3], 320, 0, label_top), 1);
    // The line and both labels are drawn.
    EXPECT_EQ(at(shown, block.misc[2], 120).r, 230);
    EXPECT_GT(white_pixels(shown, engine::view::label_rect(block, 0)), 20) << "Phong";
    EXPECT_GT(white_pixels(shown, engine::view::label_rect(block, 1)), 20) << "Gouraud";
}

TEST_F(CompareView, DifferenceIsTheHeatMapOfTheFloatImagesWithItsScaleInsideTheView) {
    const engine::SceneParams p = scene();
    engine::SceneParams gouraud_params = p;
    gouraud_params.shading = engine::Shading::kGouraud;
    const auto a = render_float(p);
    const auto b = render_float(gouraud_params);
    const ViewSettings diff = view(ViewMode::kDifference);
    const auto expected = engine::difference_heat_map(a, b, {}, double(diff.diff_scale));
    const auto shown = render(p, diff);
    const auto block = engine::view::annotate(diff, 320, 240);
    // Above the scale's box the two agree (±1: the GPU and the CPU round x·255 each).
    EXPECT_LE(max_diff(shown, expected, 0, 320, 0, block.box[1]), 1);
    // Somewhere the modes differ: the heat map is not black everywhere.
    EXPECT_GT(max_diff(shown, render(p, view(ViewMode::kSingle)), 0, 320, 0, block.box[1]), 100);
    // The bar runs black to white; every label is white text inside the box.
    const int y = (block.bar[1] + block.bar[3]) / 2;
    EXPECT_LE(at(shown, block.bar[0], y).r, 8);
    EXPECT_GE(at(shown, block.bar[2] - 1, y).b, 247);
    const engine::view::PixelRect box{block.box[0], block.box[1], block.box[2], block.box[3]};
    for (int i = 0; i < block.misc[0]; ++i) {
        EXPECT_TRUE(box.contains(engine::view::label_rect(block, i))) << "label " << i;
        EXPECT_GT(white_pixels(shown, engine::view::label_rect(block, i)), 5) << "label " << i;
    }
}

TEST(Annotations, EveryLabelOfTheScaleFitsTheViewDownTo400PixelsAndAtAnyScale) {
    for (float full_scale : {0.001f, 0.0123f, 0.1f, 1.0f}) {
        for (uint32_t width : {400u, 800u, 1920u}) {
            ViewSettings s = view(ViewMode::kDifference);
            s.diff_scale = full_scale;
            const auto block = engine::view::annotate(s, width, 300);
            const engine::view::PixelRect region{0, 0, int(width), 300};
            ASSERT_EQ(block.misc[0], 5);  // the title and four numbers
            for (int i = 0; i < block.misc[0]; ++i) {
                const auto r = engine::view::label_rect(block, i);
                EXPECT_TRUE(region.contains(r)) << full_scale << " " << width << " label " << i;
                // Neighbouring numbers do not overlap.
                if (i >= 2) {
                    EXPECT_LT(engine::view::label_rect(block, i - 1).x1, r.x0) << full_scale;
                }
            }
        }
    }
}

TEST_F(CompareView, SrgbSingleViewMatchesTheSrgbCapture) {
    engine::SceneParams p = scene();
    p.srgb = true;
    const auto shown = render(p, view(ViewMode::kSingle));
    auto capture = engine::OffscreenRenderer::create(context(), engine::ColorFormat::kRgba8Srgb,
                                                     p.width, p.height, 1);
    ASSERT_TRUE(capture.has_value()) << capture.error().message;
    auto expected = capture->render_rgba8(p);
    ASSERT_TRUE(expected.has_value()) << expected.error().message;
    EXPECT_LE(max_diff(shown, *expected, 0, 320, 0, 240), 1);
}

TEST_F(CompareView, MakesFloatTargetsOnlyForTheViewsThatNeedThem) {
    auto target = engine::RenderTarget::create(context(), engine::ColorFormat::kRgba8Unorm, 64, 48);
    ASSERT_TRUE(target.has_value());
    auto made = engine::view::CompareView::create(context(), target->render_pass(), 1);
    ASSERT_TRUE(made.has_value()) << made.error().message;
    engine::view::CompareView& v = *made;
    const engine::SceneParams p = scene(64, 48);
    const auto record = [&](const ViewSettings& s) {
        ASSERT_TRUE(v.prepare(p, s, 0.0).has_value());
        engine::Result<void> recorded;
        ASSERT_TRUE(context()
                        .submit_and_wait([&](VkCommandBuffer cmd) {
                            recorded = v.record_scenes(cmd, 0, p, s, 0.0);
                        })
                        .has_value());
        ASSERT_TRUE(recorded.has_value()) << recorded.error().message;
    };
    EXPECT_FALSE(engine::view::needs_float_targets(view(ViewMode::kSingle), false));
    EXPECT_TRUE(engine::view::needs_float_targets(view(ViewMode::kSingle), true));
    record(view(ViewMode::kSingle));  // sRGB's single view: one image
    EXPECT_EQ(v.targets_created(), 1u);
    record(view(ViewMode::kSplit));  // Gouraud's image joins it
    EXPECT_EQ(v.targets_created(), 2u);
    record(view(ViewMode::kDifference));  // the same two
    EXPECT_EQ(v.targets_created(), 2u);
    EXPECT_EQ(v.scene().pipelines().created().size(), 2u);  // Phong and Gouraud, no lamp in view
}

}  // namespace
}  // namespace vkshade_test

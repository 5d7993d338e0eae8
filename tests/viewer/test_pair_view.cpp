// tests/viewer/test_pair_view.cpp — the pair view headless (engine/view/): two whole views, Phong
// left and Gouraud right, each the single view of the same scene at pair_layout's size, in black
// bars with their labels below; and the labels, the split line and the colour scale grow with the
// view's height (annotation_scale, docs/views.md). The validation layer watches every render
// (GpuTest's TearDown fails a test on any message).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "engine/view/annotations.h"
#include "engine/view/pair_layout.h"
#include "engine/view/render_view.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/view_render.h"

namespace vkshade_test {
namespace {

using engine::view::PixelRect;
using engine::view::ViewMode;
using engine::view::ViewSettings;

/// The default scene: the front face's highlight lies inside the face, where Gouraud loses it.
engine::SceneParams scene(uint32_t width, uint32_t height,
                          engine::Shading shading = engine::Shading::kPhong) {
    engine::SceneParams p;
    p.width = width;
    p.height = height;
    p.shading = shading;
    return p;
}

const uint8_t* pixel(const engine::ImageRgba8& img, int x, int y) {
    return &img.bytes[(size_t(y) * img.width + size_t(x)) * 4];
}

/// Largest channel difference between `shown`'s rectangle `r` and all of `single` (its size).
int max_diff_in(const engine::ImageRgba8& shown, const PixelRect& r,
                const engine::ImageRgba8& single) {
    if (int(single.width) != r.x1 - r.x0 || int(single.height) != r.y1 - r.y0) {
        return 256;
    }
    int worst = 0;
    for (int y = r.y0; y < r.y1; ++y) {
        for (int x = r.x0; x < r.x1; ++x) {
            const uint8_t* a = pixel(shown, x, y);
            const uint8_t* b = pixel(single, x - r.x0, y - r.y0);
            for (int c = 0; c < 3; ++c) {
                worst = std::max(worst, std::abs(int(a[c]) - int(b[c])));
            }
        }
    }
    return worst;
}

/// The brightest channel over `r`.
int brightest(const engine::ImageRgba8& img, const PixelRect& r) {
    int most = 0;
    for (int y = r.y0; y < r.y1; ++y) {
        for (int x = r.x0; x < r.x1; ++x) {
            const uint8_t* p = pixel(img, x, y);
            most = std::max({most, int(p[0]), int(p[1]), int(p[2])});
        }
    }
    return most;
}

/// The bounding box of the pure white pixels (the labels' text: the scenes here draw none) in
/// `r`; empty when there are none.
PixelRect white_box(const engine::ImageRgba8& img, const PixelRect& r) {
    PixelRect box{r.x1, r.y1, r.x0, r.y0};
    for (int y = r.y0; y < r.y1; ++y) {
        for (int x = r.x0; x < r.x1; ++x) {
            const uint8_t* p = pixel(img, x, y);
            if (p[0] == 255 && p[1] == 255 && p[2] == 255) {
                box = {std::min(box.x0, x), std::min(box.y0, y), std::max(box.x1, x + 1),
                       std::max(box.y1, y + 1)};
            }
        }
    }
    return box;
}

bool overlaps(const PixelRect& a, const PixelRect& b) {
    return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

class PairView : public GpuTest {};

TEST_F(PairView, EachHalfIsTheWholeSingleViewOfItsShadingAtTheHalfSize) {
    for (const auto& [width, height] : {std::pair{320u, 240u}, std::pair{500u, 280u}}) {
        SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
        const auto layout = engine::view::pair_layout(width, height);
        // The scene's aspect is kept: each image is half the width, and as high as that aspect
        // makes it, centred between two black bars.
        ASSERT_EQ(layout.image_width, width / 2);
        EXPECT_NEAR(double(layout.image_width) / layout.image_height, double(width) / height,
                    double(width) / height / layout.image_height);
        const auto shown = render(scene(width, height), view(ViewMode::kPair));
        ASSERT_EQ(shown.width, width);
        ASSERT_EQ(shown.height, height);
        const ViewSettings single = view(ViewMode::kSingle);
        const auto phong = render(scene(layout.image_width, layout.image_height), single);
        const auto gouraud = render(
            scene(layout.image_width, layout.image_height, engine::Shading::kGouraud), single);
        // ±1: the single view rounds the shader's output to UNORM, the composite rounds the float
        // image's value (the same number) once more through its own write.
        EXPECT_LE(max_diff_in(shown, layout.left, phong), 1) << "left: the Phong view";
        EXPECT_LE(max_diff_in(shown, layout.right, gouraud), 1) << "right: the Gouraud view";
        // The halves are told apart: Phong and Gouraud differ on this cube.
        EXPECT_GT(max_diff_in(shown, layout.left, gouraud), 20);
        // Above the images: black bars; below them the labels, off the images, in white.
        EXPECT_EQ(brightest(shown, {0, 0, int(width), layout.left.y0}), 0);
        const auto block = engine::view::annotate(view(ViewMode::kPair), width, height);
        ASSERT_EQ(block.misc[0], 2);
        for (int i = 0; i < 2; ++i) {
            const PixelRect label = engine::view::label_rect(block, i);
            EXPECT_FALSE(overlaps(label, layout.left) || overlaps(label, layout.right)) << i;
            EXPECT_TRUE((PixelRect{0, 0, int(width), int(height)}.contains(label))) << i;
            const PixelRect text = white_box(shown, label);
            EXPECT_FALSE(text.empty()) << "label " << i << " is drawn";
        }
        // "Phong" under the left image, "Gouraud" under the right one.
        EXPECT_LT(engine::view::label_rect(block, 0).x1, int(width) / 2);
        EXPECT_GT(engine::view::label_rect(block, 1).x0, int(width) / 2);
    }
}

TEST_F(PairView, LabelGlyphsGrowWithTheImageHeight) {
    // The label's bounding box in the output: "Phong" and "Gouraud" run from the top of the P to
    // the g's descender, the font's 8 rows, each row `scale` pixels.
    const auto label_height = [&](ViewMode mode, uint32_t width, uint32_t height) {
        const auto shown = render(scene(width, height), view(mode));
        const auto block = engine::view::annotate(view(mode), width, height);
        const PixelRect text = white_box(shown, engine::view::label_rect(block, 0));
        EXPECT_EQ(text.y1 - text.y0,
                  engine::view::label_rect(block, 0).y1 - engine::view::label_rect(block, 0).y0);
        return text.y1 - text.y0;
    };
    const int small = label_height(ViewMode::kPair, 640, 360);
    const int large = label_height(ViewMode::kPair, 1920, 1080);
    EXPECT_EQ(small, 8 * 2) << "at least 2 screen pixels a font pixel";
    EXPECT_EQ(large, 8 * 7) << "1 font pixel per 150 pixels of height: 1080 / 150 = 7.2";
    // On a 1080-line projector the text is 5 % of the height, as it is at any height from 300.
    EXPECT_GE(double(large) / 1080.0, 0.05);
    // The split view's labels follow the same rule.
    EXPECT_EQ(label_height(ViewMode::kSplit, 1920, 1080), 8 * 7);
}

TEST(Annotations, TheScaleIsOneFontPixelPer150PixelsOfHeightAtLeast2AndFitsTheRegion) {
    using engine::view::annotation_scale;
    for (const ViewMode mode : {ViewMode::kSplit, ViewMode::kDifference, ViewMode::kPair}) {
        const ViewSettings s = view(mode);
        EXPECT_EQ(annotation_scale(s, 400, 300), 2) << to_string(mode);
        EXPECT_EQ(annotation_scale(s, 800, 600), 4) << to_string(mode);
        EXPECT_EQ(annotation_scale(s, 1920, 1080), 7) << to_string(mode);
        EXPECT_EQ(annotation_scale(s, 3840, 2160), 14) << to_string(mode);
    }
    // The colour scale's box is 174 font pixels wide with its margins: 320 pixels hold it at 1.
    EXPECT_EQ(annotation_scale(view(ViewMode::kDifference), 320, 240), 1);
    EXPECT_EQ(annotation_scale(view(ViewMode::kPair), 320, 240), 2);
    // The line and the colour scale grow with it.
    const auto split = engine::view::annotate(view(ViewMode::kSplit), 1920, 1080);
    EXPECT_EQ(split.misc[3] - split.misc[2], 7) << "the split line is one font pixel wide";
    const auto diff = engine::view::annotate(view(ViewMode::kDifference), 1920, 1080);
    EXPECT_EQ(diff.bar[3] - diff.bar[1], 8 * 7) << "the colour bar is a glyph high";
    EXPECT_EQ(diff.bar[2] - diff.bar[0], 150 * 7);
    // A narrow region caps the scale so that every label and the scale's box stay inside it.
    for (const ViewMode mode : {ViewMode::kSplit, ViewMode::kDifference, ViewMode::kPair}) {
        for (const auto& [width, height] :
             {std::pair{300u, 1080u}, std::pair{200u, 2000u}, std::pair{1920u, 100u}}) {
            const auto block = engine::view::annotate(view(mode), width, height);
            const PixelRect region{0, 0, int(width), int(height)};
            for (int i = 0; i < block.misc[0]; ++i) {
                EXPECT_TRUE(region.contains(engine::view::label_rect(block, i)))
                    << to_string(mode) << " " << width << "x" << height << " label " << i;
            }
            if (mode == ViewMode::kDifference) {
                EXPECT_TRUE(
                    region.contains({block.box[0], block.box[1], block.box[2], block.box[3]}))
                    << width << "x" << height;
            }
        }
    }
    // The monitor's content scale sets a floor (a small view on a HiDPI monitor).
    ViewSettings hidpi = view(ViewMode::kSplit);
    hidpi.ui_scale = 2.0f;
    EXPECT_EQ(annotation_scale(hidpi, 640, 300), 4);
}

TEST_F(PairView, EachImageOfThePairGetsTheOverlays) {
    // The pair draws the scene twice, so --wireframe and --show-normals show in both images.
    engine::SceneParams p = scene(800, 600);
    p.overlays.wireframe = true;
    p.overlays.normals = engine::NormalsOverlay::kFace;
    const engine::ImageRgba8 shown = render(p, view(ViewMode::kPair));
    ASSERT_EQ(shown.width, 800u);
    for (const int half : {0, 1}) {
        int cyan = 0, magenta = 0;
        for (int y = 0; y < 600; ++y) {
            for (int x = half * 400; x < half * 400 + 400; ++x) {
                const uint8_t* c = pixel(shown, x, y);
                cyan += c[0] == 0 && c[1] == 255 && c[2] == 255;
                magenta += c[0] == 255 && c[1] == 0 && c[2] == 255;
            }
        }
        EXPECT_GT(cyan, 100) << (half == 0 ? "Phong" : "Gouraud") << ": the wireframe";
        EXPECT_GT(magenta, 5) << (half == 0 ? "Phong" : "Gouraud") << ": the normals";
    }
}

}  // namespace
}  // namespace vkshade_test

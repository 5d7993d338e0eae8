// tests/viewer/test_capture_views.cpp — `--view split|diff|pair` in a capture: every frame is the
// compare view engine/view renders for the viewer (render_view, the image F12 saves), at the
// frame's time, through the capture's frames in flight; split is Phong left of the line and
// Gouraud right of it as the single-view captures draw them; diff follows --diff-scale; and
// capture.json records the view. The capture runs in this process (app::run_capture) on the
// tests' shared context, so the validation layer watches it. The viewer's own window is checked
// against the same frames in test_viewer.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/capture/capture.h"
#include "app/cli/options.h"
#include "engine/image/png.h"
#include "engine/view/annotations.h"
#include "engine/view/render_view.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/test_dir.h"

namespace vkshade_test {
namespace {

namespace fs = std::filesystem;
using engine::view::ViewMode;

constexpr uint32_t kWidth = 320, kHeight = 240;
constexpr int kFrames = 4;

app::Options capture_options(const fs::path& out, ViewMode mode) {
    app::Options o;
    o.mode = app::Mode::kCapture;
    o.frames = kFrames;
    o.out_dir = out;
    o.quiet = true;
    o.scene.width = kWidth;
    o.scene.height = kHeight;
    o.scene.light.moving = true;  // every frame is another image
    // Three faces in view: the orbit starts at (1, 1, 0), behind the front face's plane, which
    // alone is seen from (0, 0, 3) (ambient only: Phong equals Gouraud there).
    o.scene.camera.eye = {2.0, 2.0, 3.0};
    o.scene.fps = 4.0;  // t = 0, 0.25, 0.5, 0.75: the light moves visibly
    o.view.mode = mode;
    return o;
}

std::string capture(const app::Options& o) {
    std::ostringstream summary;
    auto done = app::run_capture(o, GpuTest::context(), summary);
    EXPECT_TRUE(done.has_value()) << (done ? "" : done.error().message);
    return summary.str();
}

engine::ImageRgba8 frame(const fs::path& out, int k) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%04d.png", k);
    std::ifstream in(out / name, std::ios::binary);
    const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
    auto decoded = engine::decode_png(bytes, name);
    EXPECT_TRUE(decoded.has_value()) << (decoded ? "" : decoded.error().message);
    return decoded ? std::move(decoded->image) : engine::ImageRgba8{};
}

nlohmann::json capture_json(const fs::path& out) {
    std::ifstream in(out / "capture.json");
    return nlohmann::json::parse(in, nullptr, false);
}

/// Largest channel difference over [x0, x1) × [y0, y1); 256 when the sizes differ.
int max_diff(const engine::ImageRgba8& a, const engine::ImageRgba8& b, int x0, int x1, int y0,
             int y1) {
    if (a.width != b.width || a.height != b.height) {
        return 256;
    }
    int worst = 0;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            for (int c = 0; c < 3; ++c) {
                const size_t i = (size_t(y) * a.width + size_t(x)) * 4 + size_t(c);
                worst = std::max(worst, std::abs(int(a.bytes[i]) - int(b.bytes[i])));
            }
        }
    }
    return worst;
}
int max_diff(const engine::ImageRgba8& a, const engine::ImageRgba8& b) {
    return max_diff(a, b, 0, int(a.width), 0, int(a.height));
}

class CaptureView : public GpuTest {};

TEST_F(CaptureView, SplitFramesAreTheViewersSplitViewAtEachFramesTime) {
    const fs::path out = fresh_dir("split");
    app::Options o = capture_options(out, ViewMode::kSplit);
    o.view.split = 0.4f;
    const std::string summary = capture(o);
    EXPECT_NE(summary.find("4 frames (split, 320x240)"), std::string::npos) << summary;
    for (int k = 0; k < kFrames; ++k) {
        auto expected = engine::view::render_view(context(), o.scene, k / o.scene.fps, o.view);
        ASSERT_TRUE(expected.has_value()) << expected.error().message;
        EXPECT_EQ(max_diff(frame(out, k), *expected), 0) << "frame " << k;
    }
    const nlohmann::json doc = capture_json(out);
    EXPECT_EQ(doc["view"]["mode"], "split");
    EXPECT_EQ(doc["view"]["split"], 0.4);
    // Both shading modes, and no re-upload per frame.
    EXPECT_GE(doc["engine"]["pipelines_created"].size(), 2u) << doc["engine"].dump();
    EXPECT_EQ(doc["engine"]["mesh_uploads"], 1);
    EXPECT_EQ(doc["engine"]["frames_submitted"], kFrames);
}

TEST_F(CaptureView, SplitIsThePhongCaptureLeftOfTheLineAndTheGouraudCaptureRightOfIt) {
    const fs::path phong_out = fresh_dir("phong"), gouraud_out = fresh_dir("gouraud"),
                   split_out = fresh_dir("split");
    app::Options phong = capture_options(phong_out, ViewMode::kSingle);
    app::Options gouraud = capture_options(gouraud_out, ViewMode::kSingle);
    gouraud.scene.shading = engine::Shading::kGouraud;
    const app::Options split = capture_options(split_out, ViewMode::kSplit);
    capture(phong);
    capture(gouraud);
    capture(split);
    const auto block = engine::view::annotate(split.view, kWidth, kHeight);
    const int line_x0 = block.misc[2], line_x1 = block.misc[3];
    const int label_top = engine::view::label_rect(block, 0).y0;
    ASSERT_EQ(line_x0, 159);  // split 0.5 of 320, a 2-pixel line
    for (int k = 0; k < kFrames; ++k) {
        const auto shown = frame(split_out, k);
        // ±1: the single view rounds the shader's output to UNORM, the composite rounds the
        // float image's value once more through its own write (test_compare_view.cpp).
        EXPECT_LE(max_diff(shown, frame(phong_out, k), 0, line_x0, 0, label_top), 1) << k;
        EXPECT_LE(max_diff(shown, frame(gouraud_out, k), line_x1, int(kWidth), 0, label_top), 1)
            << k;
        EXPECT_EQ(shown.bytes[(size_t(kHeight / 2) * kWidth + size_t(line_x0)) * 4], 230)
            << "the line";
    }
    // The two single captures differ where the split shows each: the test can tell them apart.
    EXPECT_GT(max_diff(frame(phong_out, 0), frame(gouraud_out, 0)), 20);
    EXPECT_EQ(capture_json(phong_out)["view"]["mode"], "single");
}

TEST_F(CaptureView, DiffFramesAreTheDifferenceViewAtTheirDiffScale) {
    const fs::path out = fresh_dir("diff"), coarse_out = fresh_dir("coarse");
    app::Options o = capture_options(out, ViewMode::kDifference);
    o.view.diff_scale = 0.05f;
    capture(o);
    app::Options coarse = capture_options(coarse_out, ViewMode::kDifference);
    coarse.view.diff_scale = 0.5f;
    capture(coarse);
    for (int k = 0; k < kFrames; ++k) {
        auto expected = engine::view::render_view(context(), o.scene, k / o.scene.fps, o.view);
        ASSERT_TRUE(expected.has_value()) << expected.error().message;
        EXPECT_EQ(max_diff(frame(out, k), *expected), 0) << "frame " << k;
    }
    // Ten times the scale is a darker heat map (and other numbers under the bar).
    const auto block = engine::view::annotate(o.view, kWidth, kHeight);
    EXPECT_GT(max_diff(frame(out, 0), frame(coarse_out, 0), 0, int(kWidth), 0, block.box[1]), 50);
    const nlohmann::json doc = capture_json(out);
    EXPECT_EQ(doc["view"]["mode"], "difference");
    EXPECT_EQ(doc["view"]["difference_full_scale"], 0.05);
}

TEST_F(CaptureView, PairFramesAreThePairViewAtEachFramesTime) {
    const fs::path out = fresh_dir("pair");
    const app::Options o = capture_options(out, ViewMode::kPair);
    const std::string summary = capture(o);
    EXPECT_NE(summary.find("4 frames (pair, 320x240)"), std::string::npos) << summary;
    for (int k = 0; k < kFrames; ++k) {
        auto expected = engine::view::render_view(context(), o.scene, k / o.scene.fps, o.view);
        ASSERT_TRUE(expected.has_value()) << expected.error().message;
        EXPECT_EQ(max_diff(frame(out, k), *expected), 0) << "frame " << k;
    }
    // The light moves: the frames differ (the test can tell a frame from another).
    EXPECT_GT(max_diff(frame(out, 0), frame(out, 2)), 20);
    const nlohmann::json doc = capture_json(out);
    EXPECT_EQ(doc["view"]["mode"], "pair");
    EXPECT_GE(doc["engine"]["pipelines_created"].size(), 2u) << doc["engine"].dump();
}

TEST_F(CaptureView, SrgbSplitEncodesInTheCompositeLikeTheViewer) {
    const fs::path out = fresh_dir("srgb");
    app::Options o = capture_options(out, ViewMode::kSplit);
    o.frames = 1;
    o.scene.srgb = true;
    capture(o);
    auto expected = engine::view::render_view(context(), o.scene, 0.0, o.view);
    ASSERT_TRUE(expected.has_value()) << expected.error().message;
    EXPECT_EQ(max_diff(frame(out, 0), *expected), 0);
}

}  // namespace
}  // namespace vkshade_test

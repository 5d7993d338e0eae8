// tests/gpu/test_shortcuts.cpp — the throughput shortcuts (engine/rendering/shortcuts.h) change no
// byte of any frame.
//
// One sequence of scenes, rendered the way a capture renders (two frames in flight, t = k / fps)
// by a renderer with every shortcut on and by one with none, must give byte-identical RGBA8
// frames; and each shortcut must have been taken somewhere in it (or not at all without the
// layer), so that the equality says something about every one of them. The sequence passes
// through what makes a shortcut apply or stop: a moving light, the lamp coming into view, camera
// and clear-colour changes, a mesh too heavy for the flat inputs, Gouraud, a torus, a two-sided
// sphere seen from inside, the wireframe overlay and the way back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <deque>
#include <string>
#include <vector>

#include "engine/rendering/offscreen.h"
#include "engine/rendering/shortcuts.h"
#include "tests/support/gpu_fixture.h"

namespace vkshade_test {
namespace {

struct Step {
    const char* what;
    void (*change)(engine::SceneParams&);
    int frames;
};

const Step kSteps[] = {
    {"moving light", [](engine::SceneParams& p) { p.light.moving = true; }, 6},
    {"lamp in view",
     [](engine::SceneParams& p) {
         p.light.position = {0.5, 0.5, 1.0};
     },
     3},
    {"camera moved",
     [](engine::SceneParams& p) {
         p.camera.eye = {0.4, 0.3, 2.8};
     },
     3},
    {"clear colour",
     [](engine::SceneParams& p) {
         p.clear_color = {0.3, 0.2, 0.1};
     },
     3},
    {"object colour",
     [](engine::SceneParams& p) {
         p.object_color = {0.2, 0.9, 0.3};
     },
     2},
    {"heavy moving sphere",
     [](engine::SceneParams& p) {
         p.mesh.kind = engine::MeshKind::kSphere;
         p.mesh.sphere_rings = 96;  // 18,240 triangles: beyond the flat inputs' limit
         p.mesh.sphere_segments = 96;
         p.light.moving = true;
     },
     3},
    {"Gouraud", [](engine::SceneParams& p) { p.shading = engine::Shading::kGouraud; }, 2},
    {"torus", [](engine::SceneParams& p) { p.mesh.kind = engine::MeshKind::kTorus; }, 2},
    {"two-sided sphere from inside",
     [](engine::SceneParams& p) {
         p.mesh.kind = engine::MeshKind::kSphere;
         p.two_sided = true;
         p.camera.eye = {0.0, 0.0, 0.3};
     },
     2},
    {"wireframe", [](engine::SceneParams& p) { p.overlays.wireframe = true; }, 2},
    {"back to the default", [](engine::SceneParams&) {}, 3},
};

struct Rendered {
    std::vector<engine::ImageRgba8> frames;
    std::vector<std::string> names;  // the step and frame of each
};

/// Renders every step's frames through `r`, two in flight, and reads each frame back once its
/// fence has signalled.
Rendered render_sequence(engine::OffscreenRenderer& r) {
    Rendered out;
    std::deque<uint32_t> pending;
    const auto collect = [&] {
        const uint32_t slot = pending.front();
        pending.pop_front();
        auto timing = r.wait(slot);
        EXPECT_TRUE(timing.has_value()) << timing.error().message;
        auto image = r.read_rgba8(slot);
        EXPECT_TRUE(image.has_value()) << image.error().message;
        out.frames.push_back(image ? std::move(*image) : engine::ImageRgba8{});
    };
    int k = 0;
    for (const Step& step : kSteps) {
        engine::SceneParams params;
        params.width = 96;
        params.height = 72;
        step.change(params);
        for (int i = 0; i < step.frames; ++i, ++k) {
            if (pending.size() == r.frames_in_flight()) {
                collect();
            }
            auto slot = r.submit(params, double(k) / params.fps);
            EXPECT_TRUE(slot.has_value()) << slot.error().message;
            if (!slot) {
                return out;
            }
            pending.push_back(*slot);
            out.names.push_back(std::string(step.what) + ", frame " + std::to_string(k));
        }
    }
    while (!pending.empty()) {
        collect();
    }
    return out;
}

engine::OffscreenRenderer make_renderer(const engine::Shortcuts& shortcuts) {
    auto r = engine::OffscreenRenderer::create(GpuTest::context(), engine::ColorFormat::kRgba8Unorm,
                                               96, 72, 2);
    EXPECT_TRUE(r.has_value()) << (r ? "" : r.error().message);
    r->set_shortcuts(shortcuts);
    return std::move(*r);
}

bool any_variant(const engine::OffscreenRenderer& r, bool (*pick)(const engine::PipelineKey&)) {
    return std::ranges::any_of(r.scene().variants_used(), pick);
}

TEST_F(GpuTest, EveryShortcutLeavesEveryFrameByteIdentical) {
    engine::OffscreenRenderer with = make_renderer(engine::Shortcuts::all());
    engine::OffscreenRenderer without = make_renderer(engine::Shortcuts::none());
    const Rendered a = render_sequence(with);
    const Rendered b = render_sequence(without);
    ASSERT_EQ(a.frames.size(), a.names.size());
    ASSERT_EQ(a.frames.size(), b.frames.size());
    for (size_t i = 0; i < a.frames.size(); ++i) {
        EXPECT_TRUE(a.frames[i].bytes == b.frames[i].bytes && !a.frames[i].bytes.empty())
            << a.names[i] << ": the shortcuts changed the frame";
        if (HasFailure()) {
            expect_images_equal(a.frames[i], b.frames[i], "shortcuts_" + std::to_string(i));
            break;  // the first differing frame, its images kept
        }
    }
    const auto flat = [](const engine::PipelineKey& k) { return k.flat_lighting; };
    const auto no_depth = [](const engine::PipelineKey& k) { return !k.depth_test; };
    const uint64_t frames = with.counters().frames_submitted;
    // With the layer every shortcut was taken, and not everywhere.
    EXPECT_TRUE(any_variant(with, flat)) << "no frame had the flat inputs";
    EXPECT_TRUE(any_variant(with, no_depth)) << "no frame was depth-free";
    EXPECT_TRUE(std::ranges::any_of(with.scene().variants_used(),
                                    [](const engine::PipelineKey& k) { return k.depth_test; }));
    EXPECT_GT(with.counters().colour_kept_frames, 0u) << "no frame kept its colour";
    EXPECT_LT(with.counters().colour_kept_frames, frames);
    EXPECT_LT(with.counters().command_buffers_recorded, frames) << "no frame was re-submitted";
    // Without it none was.
    EXPECT_FALSE(any_variant(without, flat));
    EXPECT_FALSE(any_variant(without, no_depth));
    EXPECT_EQ(without.counters().colour_kept_frames, 0u);
    EXPECT_EQ(without.counters().command_buffers_recorded, without.counters().frames_submitted);
}

TEST_F(GpuTest, ShortcutsAreOffUntilSetAndTheirPartsApplyAlone) {
    auto r = engine::OffscreenRenderer::create(GpuTest::context(), engine::ColorFormat::kRgba8Unorm,
                                               64, 48, 1);
    ASSERT_TRUE(r.has_value()) << r.error().message;
    EXPECT_EQ(r->shortcuts(), engine::Shortcuts::none());
    engine::SceneParams params;
    params.width = 64;
    params.height = 48;
    ASSERT_TRUE(r->prepare(params, 0.0).has_value());
    EXPECT_EQ(engine::describe(r->scene().object_key()), "phong[ambient+diffuse+specular, ccw]");
    engine::Shortcuts flat_only;
    flat_only.flat_inputs_max_triangles = engine::kFlatLightingMaxTriangles;
    r->set_shortcuts(flat_only);
    ASSERT_TRUE(r->prepare(params, 0.0).has_value());
    EXPECT_EQ(engine::describe(r->scene().object_key()),
              "phong[ambient+diffuse+specular, ccw, flat inputs]");
    engine::Shortcuts depth_only;
    depth_only.depth_free = true;
    r->set_shortcuts(depth_only);
    ASSERT_TRUE(r->prepare(params, 0.0).has_value());
    EXPECT_EQ(engine::describe(r->scene().object_key()),
              "phong[ambient+diffuse+specular, ccw, no depth]");
    // Kept colour without the depth-free pass: nothing to keep.
    engine::Shortcuts keep_only;
    keep_only.keep_colour = true;
    keep_only.resubmit = true;
    r->set_shortcuts(keep_only);
    for (int k = 0; k < 3; ++k) {
        ASSERT_TRUE(r->render_rgba8(params, 0.0).has_value());
    }
    EXPECT_EQ(r->counters().colour_kept_frames, 0u);
    EXPECT_EQ(r->counters().command_buffers_recorded, 1u) << "re-submitted alone";
}

}  // namespace
}  // namespace vkshade_test

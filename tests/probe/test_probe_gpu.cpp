// tests/probe/test_probe_gpu.cpp — the GPU side of `vkshade probe` (engine/rendering/
// probe_readback.h): the fragment inputs the probe variants read back agree with the CPU
// reference at the same pixel, the twin evaluated at them gives the colour the real pipeline
// produced, and a pixel off the object says so. The fixture fails a test on any validation
// message.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>

#include "engine/rendering/offscreen.h"
#include "engine/rendering/probe_readback.h"
#include "engine/scene/frame_desc.h"
#include "engine/scene/lighting_probe.h"
#include "engine/scene/mesh.h"
#include "tests/probe/probe_pixels.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/scene_flags.h"

namespace vkshade_test {
namespace {

using engine::ReferencePixel;

// The GPU's float against the reference's double (tests/gpu/test_reference_match.cpp): colours
// and terms within 1e-4 (the sphere's normals are interpolated from float vertex normals);
// positions carry ~1e-7 of their distance from the eye (about 3 here).
constexpr double kColorTolerance = 1e-4;
constexpr double kPositionTolerance = 1e-5;

double distance(const glm::dvec3& a, const glm::dvec3& b) {
    return glm::length(a - b);
}

class ProbeGpu : public GpuTest {};

TEST_F(ProbeGpu, FragmentInputsAndTermsMatchTheReferenceOnCubeAndSphereInBothModes) {
    for (const ProbeScene& scene : kProbeScenes) {
        for (const char* shading : {"phong", "gouraud"}) {
            std::vector<std::string> flags = scene.flags;
            flags.insert(flags.end(), {"--shading", shading});
            const engine::SceneParams params = scene_of(flags);
            auto mesh = engine::make_mesh(params.mesh);
            ASSERT_TRUE(mesh.has_value());
            const engine::FrameDesc frame = engine::describe_frame(params, *mesh, 0.0);
            const auto pixels = object_pixels(engine::render_reference(frame, *mesh), 6);
            ASSERT_EQ(pixels.size(), 6u) << scene.name;
            for (const auto& [x, y] : pixels) {
                const std::string at = scene.name + " " + shading + " (" + std::to_string(x) +
                                       ", " + std::to_string(y) + ")";
                auto gpu = engine::probe_gpu_pixel(context(), params, *mesh, 0.0, x, y);
                ASSERT_TRUE(gpu.has_value()) << gpu.error().message;
                const ReferencePixel ref = engine::reference_pixel(frame, *mesh, x, y);
                ASSERT_TRUE(gpu->on_object) << at;
                ASSERT_EQ(ref.hit, ReferencePixel::Hit::kObject) << at;
                EXPECT_LE(distance(gpu->position, ref.inputs.position), kPositionTolerance) << at;
                // Directions: the GPU's normal matrix carries a power-of-two scale (README).
                EXPECT_LE(distance(glm::normalize(gpu->normal), glm::normalize(ref.inputs.normal)),
                          kColorTolerance)
                    << at;
                EXPECT_LE(distance(gpu->color, ref.color), kColorTolerance) << at;
                // The twin at the GPU's inputs: the colour the real pipeline produced.
                engine::LightingInputs in = ref.inputs;
                in.position = gpu->position;
                in.normal = gpu->normal;
                const engine::LightingExplained e = engine::explain_lighting(in);
                EXPECT_NEAR(glm::length(e.normal), 1.0, 1e-12) << at;
                if (params.shading == engine::Shading::kPhong) {
                    EXPECT_FALSE(gpu->has_terms);
                    EXPECT_LE(distance(e.color, gpu->color), kColorTolerance) << at;
                    continue;
                }
                // Gouraud: the GPU's interpolated terms are the reference's, and add up to the
                // colour the pipeline interpolated.
                ASSERT_TRUE(gpu->has_terms) << at;
                EXPECT_LE(distance(gpu->ambient, ref.ambient), kColorTolerance) << at;
                EXPECT_LE(distance(gpu->diffuse, ref.diffuse), kColorTolerance) << at;
                EXPECT_LE(distance(gpu->specular, ref.specular), kColorTolerance) << at;
                EXPECT_LE(distance((gpu->ambient + gpu->diffuse + gpu->specular) * in.object_color,
                                   gpu->color),
                          kColorTolerance)
                    << at;
            }
        }
    }
}

TEST_F(ProbeGpu, BackgroundAndLampPixelsAreOffTheObject) {
    const engine::SceneParams params = scene_of(kProbeScenes.front().flags);
    auto mesh = engine::make_mesh(params.mesh);
    ASSERT_TRUE(mesh.has_value());
    const engine::ReferenceImage ref = engine::render_reference(params, *mesh, 0.0);
    for (const int32_t patch : {engine::kBackgroundPatch, engine::kLampPatch}) {
        const auto [x, y] = pixel_of_patch(ref, patch);
        ASSERT_LT(x, params.width) << "no pixel of patch " << patch;
        auto gpu = engine::probe_gpu_pixel(context(), params, *mesh, 0.0, x, y);
        ASSERT_TRUE(gpu.has_value()) << gpu.error().message;
        EXPECT_FALSE(gpu->on_object) << "patch " << patch;
        const glm::dvec3 expected =
            patch == engine::kLampPatch ? params.light.color : params.clear_color;
        EXPECT_LE(distance(gpu->color, expected), 1e-6) << "patch " << patch;
    }
}

TEST_F(ProbeGpu, ProbePipelinesAreBuiltOnlyWhenAskedFor) {
    for (const char* shading : {"phong", "gouraud"}) {
        const engine::SceneParams params =
            scene_of({"--shading", shading, "--size", "64x48", "--camera-pos", "1.5,1.8,2.6"});
        auto renderer = engine::OffscreenRenderer::create(context(), engine::ColorFormat::kRgba32f,
                                                          params.width, params.height, 1);
        ASSERT_TRUE(renderer.has_value()) << renderer.error().message;
        const auto probes = [&] {
            return std::count_if(
                renderer->scene().pipelines().created().begin(),
                renderer->scene().pipelines().created().end(),
                [](const engine::PipelineKey& k) { return k.probe != engine::ProbeOutput::kNone; });
        };
        auto plain = renderer->render_rgba32f(params);
        ASSERT_TRUE(plain.has_value()) << plain.error().message;
        EXPECT_EQ(probes(), 0) << shading << ": a frame builds no probe pipeline";
        renderer->set_probe_output(engine::ProbeOutput::kNormal);
        auto normals = renderer->render_rgba32f(params);
        ASSERT_TRUE(normals.has_value()) << normals.error().message;
        EXPECT_EQ(probes(), 1) << shading;
        // Back to the colour: the same image as before the probe.
        renderer->set_probe_output(engine::ProbeOutput::kNone);
        auto again = renderer->render_rgba32f(params);
        ASSERT_TRUE(again.has_value()) << again.error().message;
        EXPECT_EQ(again->pixels, plain->pixels) << shading;
        EXPECT_NE(normals->pixels, plain->pixels) << shading;
    }
}

}  // namespace
}  // namespace vkshade_test

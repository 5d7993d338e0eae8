// tests/gpu/test_render_default.cpp — the seed's default scene renders in both modes, upright and
// lit.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "engine/rendering/renderer.h"
#include "tests/support/gpu_fixture.h"

namespace vkshade_test {
namespace {

using engine::Shading;

class DefaultScene : public GpuTest, public ::testing::WithParamInterface<Shading> {};

TEST_P(DefaultScene, CubeIsCentredLitAndFramedByTheClearColour) {
    engine::SceneParams params;
    params.shading = GetParam();
    const engine::ImageRgba32f image = render_float(params);
    ASSERT_EQ(image.width, 800u);
    ASSERT_EQ(image.height, 600u);
    EXPECT_EQ(engine::count_non_finite(image), 0u);

    // Corners show the clear colour exactly (0.1, 0.1, 0.1).
    for (const auto& [x, y] : {std::pair{2u, 2u}, {797u, 2u}, {2u, 597u}, {797u, 597u}}) {
        const glm::vec4 c = image.at(x, y);
        EXPECT_NEAR(c.r, 0.1f, 1e-6f) << x << "," << y;
        EXPECT_NEAR(c.g, 0.1f, 1e-6f);
        EXPECT_NEAR(c.b, 0.1f, 1e-6f);
    }
    // The centre is the cube's front face: coral, lit from the upper right-front light, so red
    // dominates and the pixel is brighter than ambient alone (0.1 × coral).
    const glm::vec4 centre = average(image, 400, 300);
    EXPECT_GT(centre.r, 0.5f);
    EXPECT_GT(centre.r, centre.g);
    EXPECT_GT(centre.g, centre.b);
}

TEST_P(DefaultScene, ImageIsUprightWithTheLampWhereTheLightProjects) {
    engine::SceneParams params;
    params.shading = GetParam();
    // The seed's light (1.2, 1, 2) is outside the seed camera's view; move it into view, above and
    // to the right, so the lamp must appear in the upper-right quadrant of an upright image.
    params.light.position = {0.6, 0.5, 1.5};
    const engine::FrameDesc frame = engine::describe_frame(params, {}, 0, 0.0);
    const glm::dvec4 clip =
        frame.view_proj() * glm::dvec4(frame.lights.front().position - frame.eye, 1.0);
    const double x = (clip.x / clip.w * 0.5 + 0.5) * 800.0;
    const double y = (clip.y / clip.w * 0.5 + 0.5) * 600.0;
    ASSERT_GT(x, 400.0);
    ASSERT_LT(y, 300.0) << "+Y must be up in the image";

    const engine::ImageRgba32f image = render_float(params);
    const glm::vec4 lamp = image.at(uint32_t(x), uint32_t(y));
    EXPECT_FLOAT_EQ(lamp.r, 1.0f);
    EXPECT_FLOAT_EQ(lamp.g, 1.0f);
    EXPECT_FLOAT_EQ(lamp.b, 1.0f);
    // Mirrored about the centre there is no lamp.
    const glm::vec4 mirrored = image.at(uint32_t(800.0 - x), uint32_t(600.0 - y));
    EXPECT_LT(mirrored.g, 0.9f);
}

TEST_P(DefaultScene, EightBitOutputIsTheClampedFloatImage) {
    engine::SceneParams params;
    params.shading = GetParam();
    params.width = 160;
    params.height = 120;
    const engine::ImageRgba32f f = render_float(params);
    const engine::ImageRgba8 b = render_8bit(params);
    const engine::ImageRgba8 expected = engine::to_rgba8(f);
    ASSERT_EQ(b.bytes.size(), expected.bytes.size());
    int worst = 0;
    for (size_t i = 0; i < b.bytes.size(); ++i) {
        worst = std::max(worst, std::abs(int(b.bytes[i]) - int(expected.bytes[i])));
    }
    // UNORM conversion rounds to nearest within the spec's tolerance: ±1 LSB.
    EXPECT_LE(worst, 1);
}

INSTANTIATE_TEST_SUITE_P(BothModes, DefaultScene,
                         ::testing::Values(Shading::kPhong, Shading::kGouraud),
                         [](const auto& param_info) {
                             return std::string(engine::to_string(param_info.param));
                         });

TEST_F(GpuTest, PhongAndGouraudDifferOnTheDefaultCube) {
    engine::SceneParams params;
    const engine::ImageRgba32f phong = render_float(params);
    params.shading = Shading::kGouraud;
    const engine::ImageRgba32f gouraud = render_float(params);
    // The cube's 4-vertex faces cannot carry Phong's highlight: the two modes must differ visibly.
    expect_images_differ(phong, gouraud, 0.05, "phong and gouraud");
}

TEST_F(GpuTest, OnlyThePipelinesTheSceneUsesAreCreated) {
    engine::SceneParams params;
    params.light.position = {0.6, 0.5, 1.5};  // lamp in view
    auto renderer =
        engine::OffscreenRenderer::create(context(), engine::ColorFormat::kRgba8Unorm, 64, 48, 1);
    ASSERT_TRUE(renderer.has_value());
    ASSERT_TRUE(renderer->render_rgba8(params).has_value());
    const auto& created = renderer->scene().pipelines().created();
    ASSERT_EQ(created.size(), 2u);
    EXPECT_EQ(created[0].program, engine::Program::kPhong);
    EXPECT_EQ(created[1].program, engine::Program::kLamp);

    params.light.position = engine::SceneParams{}.light.position;  // the seed's: out of view
    params.shading = Shading::kGouraud;
    auto second =
        engine::OffscreenRenderer::create(context(), engine::ColorFormat::kRgba8Unorm, 64, 48, 1);
    ASSERT_TRUE(second->render_rgba8(params).has_value());
    ASSERT_EQ(second->scene().pipelines().created().size(), 1u);
    EXPECT_EQ(second->scene().pipelines().created()[0].program, engine::Program::kGouraud);
    EXPECT_EQ(second->scene().counters().lamp_draws, 0u);
}

}  // namespace
}  // namespace vkshade_test

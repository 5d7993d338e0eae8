// tests/gpu/test_two_sided_reference.cpp — two-sided lighting seen from behind: the GPU image
// equals the C++ reference, which draws the back faces and lights them with the flipped normal.
//
// Two scenes show only back faces: the plane seen from below (its normal is +Y) and the cube seen
// from inside, each with the light on the eye's side. One-sided, both are the background alone;
// two-sided, the back faces are lit (diffuse well above the ambient floor), and the GPU must
// agree with the reference within the tolerance of the flat GPU-vs-reference cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <string>

#include "engine/reference/reference_renderer.h"
#include "engine/scene/mesh.h"
#include "tests/support/gpu_fixture.h"

namespace vkshade_test {
namespace {

using engine::Shading;

// Flat faces, as the cube of test_reference_match.cpp: float against double stays below 1e-5.
constexpr double kTolerance = 1e-5;

struct TwoSidedCase {
    const char* name;
    Shading shading;
    std::function<void(engine::SceneParams&)> scene;
};

void plane_from_below(engine::SceneParams& p) {
    p.mesh.kind = engine::MeshKind::kPlane;
    p.transform.scale = {2.0, 2.0, 2.0};
    p.camera.eye = {0.3, -1.6, 1.2};
    p.light.position = {-0.4, -1.0, 0.6};
}

void cube_from_inside(engine::SceneParams& p) {
    p.mesh.kind = engine::MeshKind::kCube;
    p.camera.eye = {0.1, 0.15, 0.2};
    p.camera.target = {-0.2, -0.1, -1.0};
    p.light.position = {-0.2, 0.3, 0.1};
}

engine::SceneParams scene_of(const TwoSidedCase& c, bool two_sided) {
    engine::SceneParams p;
    p.shading = c.shading;
    p.light.draw_lamp = false;
    p.width = 320;
    p.height = 240;
    c.scene(p);
    p.two_sided = two_sided;
    return p;
}

size_t object_pixels(const engine::ReferenceImage& image) {
    return static_cast<size_t>(
        std::count_if(image.patch.begin(), image.patch.end(),
                      [](int32_t id) { return id != engine::kBackgroundPatch; }));
}

class TwoSidedReference : public GpuTest, public ::testing::WithParamInterface<TwoSidedCase> {};

TEST_P(TwoSidedReference, OneSidedTheSceneShowsOnlyTheBackground) {
    const engine::SceneParams params = scene_of(GetParam(), false);
    auto mesh = engine::make_mesh(params.mesh);
    ASSERT_TRUE(mesh.has_value());
    EXPECT_EQ(object_pixels(engine::render_reference(params, *mesh)), 0u)
        << "every face seen is a back face, culled";
    const engine::ImageRgba32f gpu = render_float(params);
    const glm::vec4 clear(glm::vec3(params.clear_color), 1.0f);
    EXPECT_TRUE(std::all_of(gpu.pixels.begin(), gpu.pixels.end(),
                            [&](const glm::vec4& px) { return px == clear; }));
}

TEST_P(TwoSidedReference, TheGpuImageMatchesTheReferenceWithBackFacesLit) {
    const engine::SceneParams params = scene_of(GetParam(), true);
    auto mesh = engine::make_mesh(params.mesh);
    ASSERT_TRUE(mesh.has_value());
    const engine::ReferenceImage expected = engine::render_reference(params, *mesh);
    EXPECT_GT(object_pixels(expected), expected.patch.size() / 4) << "the back faces fill the view";
    // Lit from the eye's side with the flipped normal: far above ka · objectColor (0.1 · 1.0).
    float brightest = 0.0f;
    for (size_t i = 0; i < expected.patch.size(); ++i) {
        if (expected.patch[i] != engine::kBackgroundPatch) {
            brightest = std::max(brightest, expected.color.pixels[i].r);
        }
    }
    EXPECT_GT(brightest, 0.5f) << "the back faces get diffuse light";
    EXPECT_LT(expected.masked_fraction(), 0.05);
    expect_images_near(render_float(params), expected.color, expected.mask, kTolerance,
                       std::string(GetParam().name) + " two-sided");
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, TwoSidedReference,
    ::testing::Values(TwoSidedCase{"phong_plane_from_below", Shading::kPhong, plane_from_below},
                      TwoSidedCase{"gouraud_plane_from_below", Shading::kGouraud, plane_from_below},
                      TwoSidedCase{"phong_cube_from_inside", Shading::kPhong, cube_from_inside},
                      TwoSidedCase{"gouraud_cube_from_inside", Shading::kGouraud,
                                   cube_from_inside}),
    [](const ::testing::TestParamInfo<TwoSidedCase>& param_info) {
        return std::string(param_info.param.name);
    });

}  // namespace
}  // namespace vkshade_test

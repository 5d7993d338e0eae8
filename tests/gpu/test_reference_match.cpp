// tests/gpu/test_reference_match.cpp — the GPU image equals the C++ reference of the lighting
// model.
//
// Rendered to RGBA32F and compared per channel with engine::render_reference (double, pixel
// centres, exact perspective-correct barycentrics), masking only the 1-pixel band where patch ids
// differ (silhouettes, the cube's edges). The tolerance covers float arithmetic in the shaders and
// the rasteriser's fixed-point barycentrics, not modelling differences.
#include <gtest/gtest.h>

#include "engine/scene/mesh.h"
#include "tests/support/gpu_fixture.h"

namespace vkshade_test {
namespace {

using engine::Shading;

struct MatchCase {
    const char* name;
    Shading shading;
    engine::MeshKind mesh;
    double tolerance;  ///< max |GPU − reference| per channel, unmasked pixels
};

class ReferenceMatch : public GpuTest, public ::testing::WithParamInterface<MatchCase> {};

TEST_P(ReferenceMatch, GpuEqualsReferenceOutsideTheSilhouetteBand) {
    const MatchCase& c = GetParam();
    engine::SceneParams params;
    params.shading = c.shading;
    params.mesh.kind = c.mesh;
    params.mesh.sphere_rings = 16;
    params.mesh.sphere_segments = 32;
    params.camera.eye = {1.5, 1.8, 2.6};      // three faces of the cube, the sphere's highlight
    params.light.position = {0.6, 0.5, 1.5};  // lamp in view too
    params.width = 400;
    params.height = 300;

    const engine::ImageRgba32f actual = render_float(params);
    auto mesh = engine::make_mesh(params.mesh);
    ASSERT_TRUE(mesh.has_value());
    const engine::ReferenceImage expected = engine::render_reference(params, *mesh);
    ASSERT_EQ(actual.pixels.size(), expected.color.pixels.size());

    EXPECT_EQ(engine::count_non_finite(actual), 0u);
    const engine::ImageErrorStats stats =
        engine::compare_images(actual, expected.color, expected.mask);
    const double masked = expected.masked_fraction();
    RecordProperty("masked_fraction", std::to_string(masked));
    RecordProperty("max_abs", std::to_string(stats.max_abs));
    std::printf("[ %s ] masked fraction %.4f, max |diff| %.2e, rmse %.2e at (%d, %d)\n", c.name,
                masked, stats.max_abs, stats.rmse, stats.worst_x, stats.worst_y);
    EXPECT_LT(masked, 0.05) << "the mask may only cover a thin band";
    EXPECT_LE(stats.max_abs, c.tolerance)
        << "worst pixel at (" << stats.worst_x << ", " << stats.worst_y << ")";
    if (stats.max_abs > c.tolerance) {
        ADD_FAILURE() << "images written to "
                      << save_failure_images(actual, expected.color, expected);
    }
}

// The GPU computes in float what the reference computes in double: ~1e-7 relative per operation.
// On the flat cube that stays below 1e-5 (measured on lavapipe: 2.4e-7). The sphere's highlight
// amplifies the float error of v·r by the specular power (32·x^31 near the peak), and its normals
// are interpolated from float vertex normals: 1e-4 (measured: 6e-6).
INSTANTIATE_TEST_SUITE_P(
    Scenes, ReferenceMatch,
    ::testing::Values(MatchCase{"phong_cube", Shading::kPhong, engine::MeshKind::kCube, 1e-5},
                      MatchCase{"gouraud_cube", Shading::kGouraud, engine::MeshKind::kCube, 1e-5},
                      MatchCase{"phong_sphere", Shading::kPhong, engine::MeshKind::kSphere, 1e-4},
                      MatchCase{"gouraud_sphere", Shading::kGouraud, engine::MeshKind::kSphere,
                                1e-4}),
    [](const ::testing::TestParamInfo<MatchCase>& param_info) {
        return std::string(param_info.param.name);
    });

}  // namespace
}  // namespace vkshade_test

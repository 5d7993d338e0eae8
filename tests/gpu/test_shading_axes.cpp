// tests/gpu/test_shading_axes.cpp — the two axes and the tint: every reflection model (phong,
// blinn-phong) × shading frequency (flat, gouraud, phong) × specular tint (object, light) on the
// GPU equals the C++ reference on the cube, the sphere and a rotated, non-uniformly scaled,
// mirrored sphere; flat shading shows the sphere's facets; the light tint makes the highlight the
// light's colour.
//
// Compared as tests/gpu/test_reference_match.cpp compares: RGBA32F against the reference in
// double, masking the 1-pixel band where patch ids differ; with flat shading every triangle is
// its own patch (its own colour), so the band runs along every triangle edge.
#include <gtest/gtest.h>

#include <glm/vec3.hpp>

#include <cstdio>
#include <set>
#include <string>
#include <tuple>

#include "engine/scene/enum_names.h"
#include "engine/scene/mesh.h"
#include "tests/support/gpu_fixture.h"

namespace vkshade_test {
namespace {

using engine::LightingModel;
using engine::Shading;
using engine::SpecularTint;

enum class AxesScene { kCube, kSphere, kTransformedSphere };

const char* scene_name(AxesScene scene) {
    switch (scene) {
        case AxesScene::kCube:
            return "cube";
        case AxesScene::kSphere:
            return "sphere";
        case AxesScene::kTransformedSphere:
            return "transformed_sphere";
    }
    return "?";
}

// The tolerances of test_reference_match.cpp: float shading against double, amplified by the
// specular power near the highlight on the sphere. Measured on lavapipe: the cube at most 4.8e-7,
// the sphere 6.0e-6, the transformed sphere 6.0e-6 but for Gouraud with Blinn-Phong, 3.6e-5 (above
// test_transformed_reference.cpp's 2e-5, so both spheres get the sphere's 1e-4).
double tolerance(AxesScene scene) {
    return scene == AxesScene::kCube ? 1e-5 : 1e-4;
}

engine::SceneParams axes_scene(AxesScene scene) {
    engine::SceneParams p;
    p.camera.eye = {1.5, 1.8, 2.6};  // three faces of the cube, the sphere's highlight
    p.light.position = {0.6, 0.5, 1.5};
    p.width = 400;
    p.height = 300;
    if (scene != AxesScene::kCube) {
        p.mesh.kind = engine::MeshKind::kSphere;
        p.mesh.sphere_rings = 16;
        p.mesh.sphere_segments = 32;
    }
    if (scene == AxesScene::kTransformedSphere) {
        p.transform.translate = {0.1, -0.05, 0.2};
        p.transform.rotate_deg = 35.0;
        p.transform.rotate_axis = {1.0, 2.0, 3.0};
        p.transform.scale = {1.4, -0.7, 0.9};  // det < 0: a mirror too
        p.light.draw_lamp = false;
    }
    return p;
}

using AxesCase = std::tuple<AxesScene, Shading, LightingModel, SpecularTint>;

class ShadingAxes : public GpuTest, public ::testing::WithParamInterface<AxesCase> {};

TEST_P(ShadingAxes, GpuEqualsReferenceOutsideTheEdgeBand) {
    const auto [scene, shading, lighting, tint] = GetParam();
    engine::SceneParams params = axes_scene(scene);
    params.shading = shading;
    params.lighting = lighting;
    params.specular_tint = tint;

    const engine::ImageRgba32f actual = render_float(params);
    auto mesh = engine::make_mesh(params.mesh);
    ASSERT_TRUE(mesh.has_value());
    const engine::ReferenceImage expected = engine::render_reference(params, *mesh);
    ASSERT_EQ(actual.pixels.size(), expected.color.pixels.size());

    size_t compared_object = 0;  // object pixels outside the band: what the comparison covers
    for (size_t i = 0; i < expected.patch.size(); ++i) {
        compared_object += expected.patch[i] >= 0 && expected.mask[i] == 0 ? 1u : 0u;
    }
    const double masked = expected.masked_fraction();
    // Flat shading masks a band along every triangle edge: on the 16x32 sphere at 400x300, 6.7%
    // of the image and all but ~1800 of its ~10000 pixels (measured); 8000 are compared otherwise.
    EXPECT_LT(masked, shading == Shading::kFlat ? 0.08 : 0.05) << "the mask may only cover a band";
    EXPECT_GT(compared_object, shading == Shading::kFlat ? 1500u : 7500u)
        << "too little of the object is compared";
    const std::string what = std::string(scene_name(scene)) + "_" + engine::name_of(shading) + "_" +
                             engine::name_of(lighting) + "_" + engine::name_of(tint);
    const engine::ImageErrorStats stats =
        expect_images_near(actual, expected.color, expected.mask, tolerance(scene), what);
    std::printf("[ %s ] masked %.4f, compared object pixels %zu, max |diff| %.2e\n", what.c_str(),
                masked, compared_object, stats.max_abs);
}

INSTANTIATE_TEST_SUITE_P(
    EveryCombination, ShadingAxes,
    ::testing::Combine(::testing::Values(AxesScene::kCube, AxesScene::kSphere,
                                         AxesScene::kTransformedSphere),
                       ::testing::Values(Shading::kFlat, Shading::kGouraud, Shading::kPhong),
                       ::testing::Values(LightingModel::kPhong, LightingModel::kBlinnPhong),
                       ::testing::Values(SpecularTint::kObject, SpecularTint::kLight)),
    [](const ::testing::TestParamInfo<AxesCase>& param_info) {
        std::string name = std::string(scene_name(std::get<0>(param_info.param))) + "_" +
                           engine::name_of(std::get<1>(param_info.param)) + "_" +
                           engine::name_of(std::get<2>(param_info.param)) + "_" +
                           engine::name_of(std::get<3>(param_info.param));
        for (char& c : name) {
            c = c == '-' ? '_' : c;
        }
        return name;
    });

class ShadingAxesLook : public GpuTest {};

glm::vec3 rgb_at(const engine::ImageRgba32f& image, size_t i) {
    return glm::vec3(image.pixels[i]);
}

// Within a triangle flat shading is one colour, so every pair of horizontal neighbours outside
// the triangle-edge band is equal; across the sphere the colours step from facet to facet, by
// far more than Phong shading's smooth gradient changes between two pixels.
TEST_F(ShadingAxesLook, FlatShadingShowsTheSpheresFacets) {
    engine::SceneParams params = axes_scene(AxesScene::kSphere);
    params.light.draw_lamp = false;
    params.width = 800;  // the sphere ~100 pixels across: thousands of pairs inside its facets
    params.height = 600;
    auto mesh = engine::make_mesh(params.mesh);
    ASSERT_TRUE(mesh.has_value());
    params.shading = Shading::kFlat;
    const engine::ImageRgba32f flat = render_float(params);
    const engine::ReferenceImage flat_ref = engine::render_reference(params, *mesh);
    params.shading = Shading::kPhong;
    const engine::ImageRgba32f phong = render_float(params);
    const engine::ReferenceImage phong_ref = engine::render_reference(params, *mesh);

    size_t pairs = 0, equal = 0;
    double flat_step = 0.0, phong_step = 0.0;  // the largest step between object neighbours
    std::set<std::tuple<float, float, float>> colours;
    for (uint32_t y = 0; y < params.height; ++y) {
        for (uint32_t x = 0; x + 1 < params.width; ++x) {
            const size_t i = size_t{y} * params.width + x;
            if (phong_ref.patch[i] < 0 || phong_ref.mask[i] != 0 || phong_ref.mask[i + 1] != 0) {
                continue;  // off the sphere or at its silhouette
            }
            const glm::vec3 c = rgb_at(flat, i);
            colours.insert({c.r, c.g, c.b});
            const glm::vec3 d = glm::abs(rgb_at(flat, i + 1) - c);
            flat_step = std::max(flat_step, double(std::max({d.r, d.g, d.b})));
            const glm::vec3 e = glm::abs(rgb_at(phong, i + 1) - rgb_at(phong, i));
            phong_step = std::max(phong_step, double(std::max({e.r, e.g, e.b})));
            if (flat_ref.mask[i] == 0 && flat_ref.mask[i + 1] == 0) {
                ++pairs;
                equal += d == glm::vec3(0.0f) ? 1u : 0u;
            }
        }
    }
    std::printf("flat: %zu of %zu neighbour pairs equal, %zu colours, steps flat %.3f phong %.3f\n",
                equal, pairs, colours.size(), flat_step, phong_step);
    ASSERT_GT(pairs, 2000u);
    EXPECT_EQ(equal, pairs) << "a triangle is one colour";
    EXPECT_GT(colours.size(), 100u) << "facets";
    EXPECT_LE(colours.size(), mesh->triangle_count()) << "at most one colour per triangle";
    EXPECT_GT(flat_step, 5.0 * phong_step) << "the facets' edges show";
}

// The light tint adds the highlight in the light's colour: the image minus the same image without
// the specular term is grey under a white light; with the object tint it is the object colour's
// hue (blue at 0.31 of red for coral).
TEST_F(ShadingAxesLook, TheLightTintMakesAWhiteLightsHighlightWhite) {
    for (LightingModel lighting : {LightingModel::kPhong, LightingModel::kBlinnPhong}) {
        engine::SceneParams params = axes_scene(AxesScene::kSphere);
        params.light.draw_lamp = false;
        params.lighting = lighting;
        engine::SceneParams dull = params;
        dull.material.specular = 0.0;
        const engine::ImageRgba32f base = render_float(dull);
        for (SpecularTint tint : {SpecularTint::kObject, SpecularTint::kLight}) {
            params.specular_tint = tint;
            const engine::ImageRgba32f shiny = render_float(params);
            glm::vec3 peak(0.0f);
            for (size_t i = 0; i < shiny.pixels.size(); ++i) {
                const glm::vec3 highlight = rgb_at(shiny, i) - rgb_at(base, i);
                peak = highlight.r > peak.r ? highlight : peak;
            }
            SCOPED_TRACE(std::string(engine::name_of(lighting)) + ", " + engine::name_of(tint));
            EXPECT_GT(peak.r, 0.3f) << "a highlight of ks 0.5";
            if (tint == SpecularTint::kLight) {
                EXPECT_NEAR(peak.g, peak.r, 1e-5);
                EXPECT_NEAR(peak.b, peak.r, 1e-5);
            } else {
                EXPECT_NEAR(peak.g, 0.5f * peak.r, 1e-5);
                EXPECT_NEAR(peak.b, 0.31f * peak.r, 1e-5);
            }
        }
    }
}

// Blinn-Phong's lobe at the same exponent is wider than Phong's: the images differ.
TEST_F(ShadingAxesLook, BlinnPhongDiffersFromPhongAtTheSameExponent) {
    engine::SceneParams params = axes_scene(AxesScene::kSphere);
    const engine::ImageRgba32f phong = render_float(params);
    params.lighting = LightingModel::kBlinnPhong;
    const engine::ImageRgba32f blinn = render_float(params);
    expect_images_differ(phong, blinn, 0.05, "phong_vs_blinn_phong");
    EXPECT_GT(total_brightness(blinn), total_brightness(phong)) << "the wider lobe adds light";
}

}  // namespace
}  // namespace vkshade_test

// tests/gpu/test_seed_observations.cpp — what the seed shows about Phong and Gouraud, as
// assertions.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "tests/support/gpu_fixture.h"

namespace vkshade_test {
namespace {

using engine::Shading;

bool is_background(const glm::vec4& p, const engine::SceneParams& params) {
    return p.r == float(params.clear_color.r) && p.g == float(params.clear_color.g) &&
           p.b == float(params.clear_color.b);
}

/// The cube's front face seen head-on, the light straight in front of its centre: the mirror
/// direction at the face centre points at the eye, so the highlight is centred on the face, far
/// from all four of its vertices. Doubling the cube makes the face large on screen.
engine::SceneParams highlight_in_face_centre(Shading shading) {
    engine::SceneParams params;
    params.shading = shading;
    params.transform.scale = {2.0, 2.0, 2.0};
    params.camera.eye = {0.0, 0.0, 4.0};
    params.light.position = {0.0, 0.0, 3.0};
    params.light.draw_lamp = false;
    params.width = 320;
    params.height = 240;
    return params;
}

TEST_F(GpuTest, PhongShowsAHighlightInsideAFaceThatGouraudLoses) {
    const engine::ImageRgba32f phong = render_float(highlight_in_face_centre(Shading::kPhong));
    const engine::ImageRgba32f gouraud = render_float(highlight_in_face_centre(Shading::kGouraud));
    const glm::vec4 p = average(phong, 160, 120);
    const glm::vec4 g = average(gouraud, 160, 120);
    // At the centre Phong's specular term is ks·1 = 0.5 (times coral): ambient + diffuse + specular
    // = (0.1 + 1 + 0.5)·1.0 in red. Gouraud only interpolates the corners, where the highlight
    // (shininess 32) has fallen to a few percent of its peak.
    EXPECT_NEAR(p.r, 1.6f, 0.01f);
    EXPECT_LT(g.r, 1.3f);
    EXPECT_GT(p.r - g.r, 0.3f) << "Gouraud must lose the face-centre highlight";
}

TEST_F(GpuTest, RaisingAmbientBrightensEveryLitPixelByTheSameAmount) {
    for (Shading shading : {Shading::kPhong, Shading::kGouraud}) {
        engine::SceneParams params = highlight_in_face_centre(shading);
        params.camera.eye = {2.0, 2.5, 5.0};  // three faces in view
        params.light.position = {1.2, 1.0, 2.0};
        const engine::ImageRgba32f dim = render_float(params);
        params.material.ambient = 0.3;
        const engine::ImageRgba32f bright = render_float(params);
        int lit = 0;
        for (size_t i = 0; i < dim.pixels.size(); ++i) {
            const glm::vec4 a = dim.pixels[i];
            const glm::vec4 b = bright.pixels[i];
            if (is_background(a, params) && is_background(b, params)) {
                continue;
            }
            ++lit;
            // Ambient adds (0.3 − 0.1)·lightColour·objectColour to every pixel of the object; the
            // float target is unclamped, so the step is exact up to float rounding.
            ASSERT_NEAR(b.r - a.r, 0.2f * 1.0f, 1e-4f) << "pixel " << i;
            ASSERT_NEAR(b.g - a.g, 0.2f * 0.5f, 1e-4f) << "pixel " << i;
            ASSERT_NEAR(b.b - a.b, 0.2f * 0.31f, 1e-4f) << "pixel " << i;
        }
        EXPECT_GT(lit, 5000) << engine::to_string(shading);
    }
}

/// Pixels whose specular contribution exceeds `threshold`: the image with ks minus without.
int highlight_pixels(GpuTest& test, engine::SceneParams params, double shininess) {
    params.material.shininess = shininess;
    const engine::ImageRgba32f with = test.render_float(params);
    params.material.specular = 0.0;
    const engine::ImageRgba32f without = test.render_float(params);
    int count = 0;
    for (size_t i = 0; i < with.pixels.size(); ++i) {
        count += (with.pixels[i].r - without.pixels[i].r) > 0.05f;
    }
    return count;
}

TEST_F(GpuTest, Shininess256MakesASmallerHighlightThan32) {
    const engine::SceneParams params = highlight_in_face_centre(Shading::kPhong);
    const int wide = highlight_pixels(*this, params, 32.0);
    const int narrow = highlight_pixels(*this, params, 256.0);
    EXPECT_GT(narrow, 20) << "the highlight must still be there";
    // The lobe cos^s θ narrows as 1/sqrt(s): 8× the shininess gives about a third of the radius,
    // a ninth of the area. Assert a clear reduction with margin.
    EXPECT_LT(narrow * 3, wide) << "wide=" << wide << " narrow=" << narrow;
}

TEST_F(GpuTest, MovingLightChangesTheImageAndRepeatsExactly) {
    engine::SceneParams params;
    params.light.moving = true;
    params.width = 200;
    params.height = 150;
    const engine::ImageRgba32f a = render_float(params, 0.0);
    const engine::ImageRgba32f b = render_float(params, 1.0 / 60.0 * 30);
    const engine::ImageRgba32f a_again = render_float(params, 0.0);
    expect_images_differ(a, b, 0.01, "t = 0 and t = 0.5");
    expect_images_near(a_again, a, {}, 0.0, "t = 0 twice");
}

}  // namespace
}  // namespace vkshade_test

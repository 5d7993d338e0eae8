// tests/gpu/test_lighting_numbers.cpp — the shaders against numbers computed by hand (issue 13.6):
// the centre pixel of an odd-sized image sees the origin of the unit plane (normal +Y), which is a
// vertex of its 2 × 2 grid (so Gouraud lights that very point too), and each case places the light
// and the eye so that n·l, v·r and the expected colour are written out from the formula
// (tests/unit/test_lighting_numbers.cpp holds the same cases for the C++ twin, with the plane's
// normal as +Z there).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/report/report_extreme.h"
#include "engine/scene/mesh.h"
#include "tests/support/gpu_fixture.h"

namespace vkshade_test {
namespace {

using engine::Shading;

const glm::dvec3 kObject{1.0, 0.5, 0.31};
// The centre pixel's point is the origin to float rounding, and the shader computes in float:
// measured at most 5.5e-8 off the hand-computed values (lavapipe, both modes); allowed about 5
// times that, 2.5 float steps at 1.0.
constexpr double kTolerance = 3e-7;

engine::SceneParams plane_scene(Shading shading, const glm::dvec3& eye, const glm::dvec3& light,
                                double shininess) {
    engine::SceneParams p;
    p.shading = shading;
    p.object_color = kObject;
    p.material = {0.1, 1.0, 0.5, shininess};
    p.camera.eye = eye;
    p.camera.target = {0.0, 0.0, 0.0};
    p.camera.up = eye.x == 0.0 ? glm::dvec3(0.0, 0.0, -1.0) : glm::dvec3(0.0, 1.0, 0.0);
    p.light.position = light;
    p.light.draw_lamp = false;
    p.width = 51;
    p.height = 51;
    return p;
}

class LightingNumbers : public GpuTest, public ::testing::WithParamInterface<Shading> {
  protected:
    void expect_centre(const engine::SceneParams& p, double brightness, const char* what) {
        auto image = app::render_mesh(context(), p, engine::make_plane(2));
        ASSERT_TRUE(image.has_value()) << image.error().message;
        ASSERT_EQ(image->pixels.size(), size_t{51} * 51);
        const glm::vec4 centre = image->at(25, 25);
        double worst = 0.0;
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(double(centre[c]), brightness * kObject[c], kTolerance)
                << what << ", channel " << c;
            worst = std::max(worst, std::abs(double(centre[c]) - brightness * kObject[c]));
        }
        std::printf("[ %s, %s ] off the hand-computed value by %.2e\n", what,
                    engine::to_string(p.shading), worst);
    }
};

TEST_P(LightingNumbers, LightAt45DegreesEyeOnTheNormal) {
    // n·l = v·r = 1/√2: 0.1 + 1/√2 + 0.5 · (1/√2)² and, at shininess 32, 0.1 + 1/√2 + 0.5 · 2^-16.
    const engine::SceneParams p = plane_scene(GetParam(), {0, 2, 0}, {1, 1, 0}, 2.0);
    expect_centre(p, 1.0571067811865475, "shininess 2");
    engine::SceneParams sharp = p;
    sharp.material.shininess = 32.0;
    expect_centre(sharp, 0.80711441058107877, "shininess 32");
}

TEST_P(LightingNumbers, GrazingLightKeepsItsSpecularUntilItCrossesThePlane) {
    // n·l = 0.01/√100.0001 = 9.99999500000375e-4; v·r = 10.01/(√2·√100.0001) = 0.7078135340610554.
    const engine::SceneParams above = plane_scene(GetParam(), {-2, 2, 0}, {10, 0.01, 0}, 1.0);
    expect_centre(above, 0.45490676653052810, "light 0.001 rad above the plane");
    // Below the plane: n·l < 0 cuts the specular (0.354 above) and the diffuse to 0.
    const engine::SceneParams below = plane_scene(GetParam(), {-2, 2, 0}, {10, -0.01, 0}, 1.0);
    expect_centre(below, 0.1, "light 0.001 rad below the plane");
}

TEST_P(LightingNumbers, LightBehindTheSurfaceLeavesAmbientOnly) {
    expect_centre(plane_scene(GetParam(), {0, 2, 0}, {1, -1, 0}, 1.0), 0.1, "light below");
}

INSTANTIATE_TEST_SUITE_P(Shading, LightingNumbers,
                         ::testing::Values(Shading::kPhong, Shading::kGouraud),
                         [](const ::testing::TestParamInfo<Shading>& param_info) {
                             return std::string(engine::to_string(param_info.param));
                         });

}  // namespace
}  // namespace vkshade_test

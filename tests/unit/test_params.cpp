// tests/unit/test_params.cpp — engine::validate refuses every bad SceneParams with a structured
// error (which parameter, which rule, which bound) and no flag spelling, and light_position_at
// follows the seed's orbit.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "engine/scene/scene_params.h"

namespace {

using engine::Param;
using engine::SceneParams;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Applies `edit` to the default scene and expects validate() to refuse it with a one-line
/// kInvalidInput error about `param`, worded with the engine's name for it.
engine::Error expect_refused(Param param, const std::function<void(SceneParams&)>& edit) {
    SceneParams params;
    edit(params);
    const auto result = engine::validate(params);
    EXPECT_FALSE(result.has_value()) << "accepted a bad " << engine::param_name(param);
    if (result.has_value()) {
        return {};
    }
    const engine::Error& e = result.error();
    EXPECT_EQ(e.kind, engine::Error::Kind::kInvalidInput);
    EXPECT_EQ(e.param, param) << e.message;
    EXPECT_EQ(e.message, std::string(engine::param_name(param)) + ": " + e.detail);
    EXPECT_EQ(e.message.find('\n'), std::string::npos) << e.message;
    return e;
}

void expect_accepted(const std::function<void(SceneParams&)>& edit) {
    SceneParams params;
    edit(params);
    const auto result = engine::validate(params);
    EXPECT_TRUE(result.has_value()) << result.error().message;
}

TEST(ValidateParams, AcceptsTheDefaultScene) {
    EXPECT_TRUE(engine::validate(SceneParams{}).has_value());
}

TEST(ValidateParams, MessageNamesParameterRuleAndValue) {
    SceneParams params;
    params.material.shininess = -1.0;
    const auto result = engine::validate(params);
    ASSERT_FALSE(result.has_value());
    EXPECT_EQ(result.error().message, "shininess: must be a finite number >= 0, got -1");
    EXPECT_EQ(result.error().detail, "must be a finite number >= 0, got -1");
    EXPECT_EQ(result.error().param, Param::kShininess);
    EXPECT_EQ(result.error().limit, 0.0) << "the bound it crossed";
}

TEST(ValidateParams, NoMessageSpellsAFlag) {
    // The engine knows nothing of the command line (issue 14.5): the app words errors with flags.
    std::vector<std::function<void(SceneParams&)>> edits{
        [](SceneParams& p) { p.material.ambient = -1; },
        [](SceneParams& p) { p.camera.far_plane = 0.01; },
        [](SceneParams& p) { p.camera.target = p.camera.eye; },
        [](SceneParams& p) { p.width = 0; },
        [](SceneParams& p) { p.mesh.torus_major = 0; },
        [](SceneParams& p) { p.transform.scale = glm::dvec3(1e10); }};
    for (const auto& edit : edits) {
        SceneParams params;
        edit(params);
        const auto result = engine::validate(params);
        ASSERT_FALSE(result.has_value());
        EXPECT_EQ(result.error().message.find("--"), std::string::npos) << result.error().message;
    }
}

TEST(ValidateParams, RefusesNegativeOrNonFiniteMaterial) {
    for (const double bad : {-1.0, -1e-9, kNan, kInf, -kInf}) {
        expect_refused(Param::kAmbient, [&](SceneParams& p) { p.material.ambient = bad; });
        expect_refused(Param::kDiffuse, [&](SceneParams& p) { p.material.diffuse = bad; });
        expect_refused(Param::kSpecular, [&](SceneParams& p) { p.material.specular = bad; });
        expect_refused(Param::kShininess, [&](SceneParams& p) { p.material.shininess = bad; });
    }
    // Zero strengths and a zero exponent (a flat lobe) are legal.
    expect_accepted([](SceneParams& p) { p.material = {0.0, 0.0, 0.0, 0.0}; });
}

TEST(ValidateParams, StrengthsAndColoursHaveALargestAcceptedValue) {
    // 1e6 each: a strength times two colours stays finite in float (3e18 < 3.4e38).
    const double max = engine::limits::kMaxStrength;
    expect_accepted([&](SceneParams& p) {
        p.material = {max, max, max, 1e300};  // any finite shininess is carried
        p.light.color = glm::dvec3(engine::limits::kMaxColor);
        p.object_color = glm::dvec3(engine::limits::kMaxColor);
        p.clear_color = glm::dvec3(engine::limits::kMaxColor);
    });
    const engine::Error e =
        expect_refused(Param::kSpecular, [](SceneParams& p) { p.material.specular = 1e300; });
    EXPECT_EQ(e.limit, max);
    EXPECT_EQ(e.detail, "must be a finite number in [0, 1e6], got 1e300");
    const engine::Error c = expect_refused(Param::kLightColor, [](SceneParams& p) {
        p.light.color = {1.0, 2e6, 1.0};
    });
    EXPECT_EQ(c.limit, engine::limits::kMaxColor);
    EXPECT_NE(c.detail.find("[0, 1e6]"), std::string::npos) << c.detail;
}

TEST(ValidateParams, RefusesNegativeOrNonFiniteColours) {
    for (const glm::dvec3 bad :
         {glm::dvec3(-0.1, 0, 0), glm::dvec3(0, kNan, 0), glm::dvec3(0, 0, kInf)}) {
        expect_refused(Param::kObjectColor, [&](SceneParams& p) { p.object_color = bad; });
        expect_refused(Param::kLightColor, [&](SceneParams& p) { p.light.color = bad; });
        expect_refused(Param::kClearColor, [&](SceneParams& p) { p.clear_color = bad; });
    }
    // Colours above 1 are HDR strengths, not mistakes.
    expect_accepted([](SceneParams& p) { p.light.color = {4.0, 4.0, 4.0}; });
}

TEST(ValidateParams, RefusesNonFiniteLight) {
    expect_refused(Param::kLightPos, [](SceneParams& p) { p.light.position.y = kNan; });
    expect_refused(Param::kLightSpeed, [](SceneParams& p) { p.light.speed = kInf; });
    for (const double bad : {0.0, -0.2, kNan}) {
        expect_refused(Param::kLampSize, [&](SceneParams& p) { p.light.lamp_size = bad; });
    }
    expect_accepted([](SceneParams& p) { p.light.speed = -2.0; });  // runs the orbit backwards
}

TEST(ValidateParams, PositionsAndDistancesHaveALargestAcceptedValue) {
    const double max = engine::limits::kMaxCoordinate;
    expect_accepted([&](SceneParams& p) {
        p.transform.translate = glm::dvec3(-max);
        p.light.position = glm::dvec3(max);
        p.camera.eye = {max, max, max};
        p.camera.target = {-max, -max, -max};
        p.camera.up = {0.0, 1.0, 0.0};
        p.camera.near_plane = max / 2;
        p.camera.far_plane = max;
        p.light.lamp_size = max;
        p.transform.scale = glm::dvec3(-engine::limits::kMaxScale);
    });
    for (const double bad : {1.0000001e9, -2e9, 1e300}) {
        const engine::Error e = expect_refused(
            Param::kTranslate, [&](SceneParams& p) { p.transform.translate.z = bad; });
        EXPECT_EQ(e.limit, bad > 0 ? max : -max);
        expect_refused(Param::kLightPos, [&](SceneParams& p) { p.light.position.x = bad; });
        expect_refused(Param::kCameraPos, [&](SceneParams& p) { p.camera.eye.y = bad; });
        expect_refused(Param::kCameraTarget, [&](SceneParams& p) { p.camera.target.x = bad; });
        expect_refused(Param::kScale, [&](SceneParams& p) { p.transform.scale.x = bad; });
    }
    expect_refused(Param::kFar, [](SceneParams& p) { p.camera.far_plane = 2e9; });
    expect_refused(Param::kNear, [](SceneParams& p) { p.camera.near_plane = 2e9; });
    expect_refused(Param::kLampSize, [](SceneParams& p) { p.light.lamp_size = 2e9; });
    expect_refused(Param::kLightSpeed, [](SceneParams& p) { p.light.speed = -1e10; });
}

TEST(ValidateParams, RefusesBadProjection) {
    for (const double bad : {0.0, 180.0, -10.0, 200.0, kNan, 1e-5}) {
        expect_refused(Param::kFov, [&](SceneParams& p) { p.camera.fov_deg = bad; });
    }
    expect_accepted([](SceneParams& p) { p.camera.fov_deg = engine::limits::kMinFovDeg; });
    for (const double bad : {0.0, -0.1, kInf}) {
        expect_refused(Param::kNear, [&](SceneParams& p) { p.camera.near_plane = bad; });
    }
    expect_refused(Param::kFar, [](SceneParams& p) { p.camera.far_plane = 0.1; });  // == near
    expect_refused(Param::kFar, [](SceneParams& p) { p.camera.far_plane = 0.05; });
    expect_refused(Param::kFar, [](SceneParams& p) { p.camera.far_plane = kInf; });
}

TEST(ValidateParams, RefusesDegenerateCamera) {
    expect_refused(Param::kCameraPos, [](SceneParams& p) { p.camera.eye.x = kNan; });
    expect_refused(Param::kCameraTarget, [](SceneParams& p) { p.camera.target.z = -kInf; });
    expect_refused(Param::kCameraUp, [](SceneParams& p) { p.camera.up.x = kNan; });
    expect_refused(Param::kCameraTarget, [](SceneParams& p) { p.camera.target = p.camera.eye; });
    expect_refused(Param::kCameraUp, [](SceneParams& p) { p.camera.up = {0, 0, 0}; });
    // The default camera looks down -Z; an up of ±Z is parallel to that.
    expect_refused(Param::kCameraUp, [](SceneParams& p) { p.camera.up = {0, 0, 1}; });
    expect_refused(Param::kCameraUp, [](SceneParams& p) { p.camera.up = {0, 0, -1e-30}; });
    // A tiny or huge but not parallel up vector is a direction like any other.
    expect_accepted([](SceneParams& p) { p.camera.up = {0, 1e-30, 0}; });
    expect_accepted([](SceneParams& p) { p.camera.up = {0, 1e300, 0}; });
}

TEST(ValidateParams, RefusesNonFiniteTransform) {
    expect_refused(Param::kTranslate, [](SceneParams& p) { p.transform.translate.x = kInf; });
    expect_refused(Param::kRotateAngle, [](SceneParams& p) { p.transform.rotate_deg = kNan; });
    expect_refused(Param::kRotateAxis, [](SceneParams& p) { p.transform.rotate_axis.y = kNan; });
    expect_refused(Param::kScale, [](SceneParams& p) { p.transform.scale.z = kNan; });
}

TEST(ValidateParams, RefusesZeroRotationAxisOnlyWhenRotating) {
    expect_refused(Param::kRotateAxis, [](SceneParams& p) {
        p.transform.rotate_deg = 30.0;
        p.transform.rotate_axis = {0, 0, 0};
    });
    expect_accepted([](SceneParams& p) { p.transform.rotate_axis = {0, 0, 0}; });
}

TEST(ValidateParams, AcceptsSingularAndMirroredScale) {
    expect_accepted([](SceneParams& p) { p.transform.scale = {0.0, 1.0, 1.0}; });
    expect_accepted([](SceneParams& p) { p.transform.scale = {-1.0, 1.0, 1.0}; });
}

TEST(ValidateParams, RefusesBadImageSize) {
    expect_refused(Param::kWidth, [](SceneParams& p) { p.width = 0; });
    expect_refused(Param::kHeight, [](SceneParams& p) { p.height = 0; });
    const engine::Error e = expect_refused(Param::kWidth, [](SceneParams& p) { p.width = 16385; });
    EXPECT_EQ(e.limit, 16384.0);
    expect_refused(Param::kHeight, [](SceneParams& p) { p.height = 99999; });
    expect_accepted([](SceneParams& p) {
        p.width = 16384;
        p.height = 1;
    });
}

TEST(ValidateParams, RefusesBadFps) {
    for (const double bad : {0.0, -60.0, kNan, kInf, 1e-4, 5e-324}) {
        expect_refused(Param::kFps, [&](SceneParams& p) { p.fps = bad; });
    }
    expect_accepted([](SceneParams& p) { p.fps = engine::limits::kMinFps; });
    expect_accepted([](SceneParams& p) { p.fps = std::numeric_limits<double>::max(); });
}

TEST(ValidateParams, RefusesBadTessellation) {
    expect_refused(Param::kSphereRings, [](SceneParams& p) { p.mesh.sphere_rings = 1; });
    expect_refused(Param::kSphereSegments, [](SceneParams& p) { p.mesh.sphere_segments = 2; });
    expect_refused(Param::kTorusRings, [](SceneParams& p) { p.mesh.torus_rings = 2; });
    expect_refused(Param::kTorusSegments, [](SceneParams& p) { p.mesh.torus_segments = -3; });
    expect_refused(Param::kSphereRings, [](SceneParams& p) { p.mesh.sphere_rings = 4097; });
    expect_refused(Param::kTorusSegments, [](SceneParams& p) { p.mesh.torus_segments = 100000; });
    // 1025 per side would be 32 · 1025² · 2 > 2^26 triangles (std::bad_alloc at 4096).
    const engine::Error e = expect_refused(Param::kTeapotSegments,
                                           [](SceneParams& p) { p.mesh.teapot_segments = 1025; });
    EXPECT_EQ(e.limit, 1024.0);
    expect_accepted([](SceneParams& p) {
        p.mesh.sphere_rings = 2;
        p.mesh.sphere_segments = 3;
        p.mesh.torus_rings = 4096;
        p.mesh.torus_segments = 3;
        p.mesh.teapot_segments = 1024;
    });
}

TEST(ValidateParams, RefusesBadTorusRadii) {
    for (const double bad : {0.0, -0.1, kNan, kInf, 2e6}) {
        expect_refused(Param::kTorusMajor, [&](SceneParams& p) { p.mesh.torus_major = bad; });
        expect_refused(Param::kTorusMinor, [&](SceneParams& p) { p.mesh.torus_minor = bad; });
    }
}

TEST(ValidateParams, RefusesObjMeshWithoutPath) {
    expect_refused(Param::kObjPath, [](SceneParams& p) { p.mesh.kind = engine::MeshKind::kObj; });
    expect_accepted([](SceneParams& p) {
        p.mesh.kind = engine::MeshKind::kObj;
        p.mesh.obj_path = "model.obj";
    });
}

TEST(FormatNumber, WritesExponentsAsPeopleDo) {
    EXPECT_EQ(engine::format_number(1e6), "1e6");
    EXPECT_EQ(engine::format_number(1e-4), "1e-4");
    EXPECT_EQ(engine::format_number(-2.5e-300), "-2.5e-300");
    EXPECT_EQ(engine::format_number(0.1), "0.1");
    EXPECT_EQ(engine::format_number(-1.0), "-1");
    EXPECT_EQ(engine::format_number(kNan), "nan");
}

TEST(LightPosition, IsTheFixedPositionWhenNotMoving) {
    engine::Light light;
    light.position = {3.0, -2.0, 0.5};
    for (const double t : {0.0, 1.0, 12.5}) {
        EXPECT_EQ(engine::light_position_at(light, t), light.position);
    }
}

TEST(LightPosition, FollowsTheSeedOrbitWhenMoving) {
    engine::Light light;
    light.moving = true;
    light.position = {9.0, 9.0, 9.0};  // ignored: the orbit is absolute
    for (const double t : {0.0, 0.5, 1.0, 3.14159, 10.0}) {
        const glm::dvec3 p = engine::light_position_at(light, t);
        EXPECT_DOUBLE_EQ(p.x, 1.0 + 2.0 * std::sin(t)) << "t = " << t;
        EXPECT_DOUBLE_EQ(p.y, 1.0) << "t = " << t;
        EXPECT_DOUBLE_EQ(p.z, 2.0 * std::sin(t / 2.0)) << "t = " << t;
    }
    EXPECT_EQ(engine::light_position_at(light, 0.0), glm::dvec3(1.0, 1.0, 0.0));
}

TEST(LightPosition, SpeedScalesTime) {
    engine::Light light;
    light.moving = true;
    light.speed = 2.0;
    const glm::dvec3 fast = engine::light_position_at(light, 0.75);
    light.speed = 1.0;
    const glm::dvec3 slow = engine::light_position_at(light, 1.5);
    EXPECT_DOUBLE_EQ(fast.x, slow.x);
    EXPECT_DOUBLE_EQ(fast.z, slow.z);
}

TEST(EnumNames, MatchTheFlagSpellings) {
    EXPECT_STREQ(engine::to_string(engine::Shading::kPhong), "phong");
    EXPECT_STREQ(engine::to_string(engine::Shading::kGouraud), "gouraud");
    EXPECT_STREQ(engine::to_string(engine::MeshKind::kCube), "cube");
    EXPECT_STREQ(engine::to_string(engine::MeshKind::kSphere), "sphere");
    EXPECT_STREQ(engine::to_string(engine::MeshKind::kTorus), "torus");
    EXPECT_STREQ(engine::to_string(engine::MeshKind::kPlane), "plane");
    EXPECT_STREQ(engine::to_string(engine::MeshKind::kObj), "obj");
}

}  // namespace

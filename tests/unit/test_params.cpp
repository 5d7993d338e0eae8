// tests/unit/test_params.cpp — engine::validate refuses every bad SceneParams with a message naming
// the flag, and light_position_at follows the seed's orbit.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "engine/scene/scene_params.h"

namespace {

using engine::SceneParams;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Applies `edit` to the default scene and expects validate() to refuse it with a one-line
/// kInvalidInput message that starts with `flag`.
void expect_refused(const std::string& flag, const std::function<void(SceneParams&)>& edit) {
    SceneParams params;
    edit(params);
    const auto result = engine::validate(params);
    ASSERT_FALSE(result.has_value()) << "accepted a bad " << flag;
    EXPECT_EQ(result.error().kind, engine::Error::Kind::kInvalidInput);
    EXPECT_TRUE(result.error().message.starts_with(flag + ": ")) << result.error().message;
    EXPECT_EQ(result.error().message.find('\n'), std::string::npos) << result.error().message;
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

TEST(ValidateParams, MessageNamesFlagRuleAndValue) {
    SceneParams params;
    params.material.shininess = -1.0;
    const auto result = engine::validate(params);
    ASSERT_FALSE(result.has_value());
    EXPECT_EQ(result.error().message, "--shininess: must be a finite number >= 0, got -1");
}

TEST(ValidateParams, RefusesNegativeOrNonFiniteMaterial) {
    for (const double bad : {-1.0, -1e-9, kNan, kInf, -kInf}) {
        expect_refused("--ambient", [&](SceneParams& p) { p.material.ambient = bad; });
        expect_refused("--diffuse", [&](SceneParams& p) { p.material.diffuse = bad; });
        expect_refused("--specular", [&](SceneParams& p) { p.material.specular = bad; });
        expect_refused("--shininess", [&](SceneParams& p) { p.material.shininess = bad; });
    }
    // Zero strengths and a zero exponent (a flat lobe) are legal.
    expect_accepted([](SceneParams& p) { p.material = {0.0, 0.0, 0.0, 0.0}; });
}

TEST(ValidateParams, RefusesNegativeOrNonFiniteColours) {
    for (const glm::dvec3 bad :
         {glm::dvec3(-0.1, 0, 0), glm::dvec3(0, kNan, 0), glm::dvec3(0, 0, kInf)}) {
        expect_refused("--object-color", [&](SceneParams& p) { p.object_color = bad; });
        expect_refused("--light-color", [&](SceneParams& p) { p.light.color = bad; });
        expect_refused("--clear-color", [&](SceneParams& p) { p.clear_color = bad; });
    }
    // Colours above 1 are HDR strengths, not mistakes.
    expect_accepted([](SceneParams& p) { p.light.color = {4.0, 4.0, 4.0}; });
}

TEST(ValidateParams, RefusesNonFiniteLight) {
    expect_refused("--light-pos", [](SceneParams& p) { p.light.position.y = kNan; });
    expect_refused("--light-speed", [](SceneParams& p) { p.light.speed = kInf; });
    for (const double bad : {0.0, -0.2, kNan}) {
        expect_refused("--lamp-size", [&](SceneParams& p) { p.light.lamp_size = bad; });
    }
    expect_accepted([](SceneParams& p) { p.light.speed = -2.0; });  // runs the orbit backwards
}

TEST(ValidateParams, RefusesBadProjection) {
    for (const double bad : {0.0, 180.0, -10.0, 200.0, kNan}) {
        expect_refused("--fov", [&](SceneParams& p) { p.camera.fov_deg = bad; });
    }
    for (const double bad : {0.0, -0.1, kInf}) {
        expect_refused("--near", [&](SceneParams& p) { p.camera.near_plane = bad; });
    }
    expect_refused("--far", [](SceneParams& p) { p.camera.far_plane = 0.1; });  // == near
    expect_refused("--far", [](SceneParams& p) { p.camera.far_plane = 0.05; });
    expect_refused("--far", [](SceneParams& p) { p.camera.far_plane = kInf; });
}

TEST(ValidateParams, RefusesDegenerateCamera) {
    expect_refused("--camera-pos", [](SceneParams& p) { p.camera.eye.x = kNan; });
    expect_refused("--camera-target", [](SceneParams& p) { p.camera.target.z = -kInf; });
    expect_refused("--camera-up", [](SceneParams& p) { p.camera.up.x = kNan; });
    expect_refused("--camera-target", [](SceneParams& p) { p.camera.target = p.camera.eye; });
    expect_refused("--camera-up", [](SceneParams& p) { p.camera.up = {0, 0, 0}; });
    // The default camera looks down -Z; an up of ±Z is parallel to that.
    expect_refused("--camera-up", [](SceneParams& p) { p.camera.up = {0, 0, 1}; });
    expect_refused("--camera-up", [](SceneParams& p) { p.camera.up = {0, 0, -1e-30}; });
    // A tiny but not parallel up vector is a direction like any other.
    expect_accepted([](SceneParams& p) { p.camera.up = {0, 1e-30, 0}; });
}

TEST(ValidateParams, RefusesNonFiniteTransform) {
    expect_refused("--translate", [](SceneParams& p) { p.transform.translate.x = kInf; });
    expect_refused("--rotate", [](SceneParams& p) { p.transform.rotate_deg = kNan; });
    expect_refused("--rotate", [](SceneParams& p) { p.transform.rotate_axis.y = kNan; });
    expect_refused("--scale", [](SceneParams& p) { p.transform.scale.z = kNan; });
}

TEST(ValidateParams, RefusesZeroRotationAxisOnlyWhenRotating) {
    expect_refused("--rotate", [](SceneParams& p) {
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
    expect_refused("--size", [](SceneParams& p) { p.width = 0; });
    expect_refused("--size", [](SceneParams& p) { p.height = 0; });
    expect_refused("--size", [](SceneParams& p) { p.width = 16385; });
    expect_refused("--size", [](SceneParams& p) { p.height = 99999; });
    expect_accepted([](SceneParams& p) {
        p.width = 16384;
        p.height = 1;
    });
}

TEST(ValidateParams, RefusesBadFps) {
    for (const double bad : {0.0, -60.0, kNan, kInf}) {
        expect_refused("--fps", [&](SceneParams& p) { p.fps = bad; });
    }
}

TEST(ValidateParams, RefusesBadTessellation) {
    expect_refused("--sphere-rings", [](SceneParams& p) { p.mesh.sphere_rings = 1; });
    expect_refused("--sphere-segments", [](SceneParams& p) { p.mesh.sphere_segments = 2; });
    expect_refused("--torus-rings", [](SceneParams& p) { p.mesh.torus_rings = 2; });
    expect_refused("--torus-segments", [](SceneParams& p) { p.mesh.torus_segments = -3; });
    expect_refused("--sphere-rings", [](SceneParams& p) { p.mesh.sphere_rings = 4097; });
    expect_refused("--torus-segments", [](SceneParams& p) { p.mesh.torus_segments = 100000; });
    expect_accepted([](SceneParams& p) {
        p.mesh.sphere_rings = 2;
        p.mesh.sphere_segments = 3;
        p.mesh.torus_rings = 4096;
        p.mesh.torus_segments = 3;
    });
}

TEST(ValidateParams, RefusesBadTorusRadii) {
    for (const double bad : {0.0, -0.1, kNan, kInf}) {
        expect_refused("--torus-radii", [&](SceneParams& p) { p.mesh.torus_major = bad; });
        expect_refused("--torus-radii", [&](SceneParams& p) { p.mesh.torus_minor = bad; });
    }
}

TEST(ValidateParams, RefusesObjMeshWithoutPath) {
    expect_refused("--mesh", [](SceneParams& p) { p.mesh.kind = engine::MeshKind::kObj; });
    expect_accepted([](SceneParams& p) {
        p.mesh.kind = engine::MeshKind::kObj;
        p.mesh.obj_path = "model.obj";
    });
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

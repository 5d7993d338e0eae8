// tests/unit/test_view_framing.cpp — the viewer's camera placement (app/viewer/view_framing.h) and
// the lamp's near-range rule (engine/rendering/renderer.h), without a window or a GPU.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "app/viewer/view_framing.h"
#include "engine/rendering/draw_constants.h"
#include "engine/rendering/renderer.h"

namespace {

TEST(FirstView, TheTorusAndThePlaneAreSeenFromAboveTheOthersFromTheStartCamera) {
    const engine::Camera start;  // the seed's: eye (0, 0, 3) looking at the origin
    for (engine::MeshKind kind : {engine::MeshKind::kCube, engine::MeshKind::kSphere,
                                  engine::MeshKind::kTeapot, engine::MeshKind::kObj}) {
        EXPECT_EQ(viewer::first_view(kind, start), start) << engine::to_string(kind);
    }
    for (engine::MeshKind kind : {engine::MeshKind::kTorus, engine::MeshKind::kPlane}) {
        const engine::Camera view = viewer::first_view(kind, start);
        EXPECT_EQ(view.target, start.target);
        EXPECT_NEAR(glm::length(view.eye - view.target), 3.0, 1e-12) << "the same distance";
        const double pitch = glm::degrees(std::asin(view.eye.y / 3.0));
        EXPECT_NEAR(pitch, viewer::kFlatMeshPitchDeg, 1e-9) << engine::to_string(kind);
        EXPECT_NEAR(view.eye.x, 0.0, 1e-12);
        EXPECT_GT(view.eye.z, 0.0) << "still from the front";
    }
}

TEST(FrameBounds, TheModelsBoundingSphereFitsTheNarrowerFieldOfView) {
    engine::Camera camera;
    camera.eye = {0.0, 0.0, 40.0};  // far off and looking at the wrong place
    camera.target = {0.0, 0.0, 30.0};
    const engine::MeshBounds bounds{{-1.0, -2.0, -0.5}, {1.0, 2.0, 0.5}};
    engine::Transform transform;
    transform.translate = {5.0, 0.0, 0.0};
    transform.scale = {2.0, 2.0, 2.0};
    for (double aspect : {0.5, 1.0, 2.0}) {
        const engine::Camera framed = viewer::frame_bounds(camera, bounds, transform, aspect);
        EXPECT_NEAR(glm::length(framed.target - glm::dvec3(5.0, 0.0, 0.0)), 0.0, 1e-9);
        // World box 4 x 8 x 2 around (5, 0, 0): radius sqrt(84) / 2; the direction is kept (+Z).
        const double radius = std::sqrt(84.0) / 2.0;
        const double half_v = glm::radians(camera.fov_deg) / 2.0;
        const double half_h = std::atan(std::tan(half_v) * aspect);
        const double distance = glm::length(framed.eye - framed.target);
        EXPECT_NEAR(distance, radius / std::sin(std::min(half_v, half_h)), 1e-9) << aspect;
        EXPECT_NEAR(framed.eye.x, 5.0, 1e-9);
        EXPECT_GT(framed.eye.z, distance - 1e-9);
        EXPECT_GE(framed.far_plane, distance + radius) << "the far side is not cut";
        EXPECT_LE(framed.near_plane, distance - radius) << "nor the near side";
        EXPECT_GT(framed.near_plane, 0.0);
    }
}

TEST(LampNearRange, TheLampIsNotDrawnWhereItWouldFillMoreThanAFifthOfTheView) {
    engine::SceneParams params;  // eye (0, 0, 3), fov 45, lamp 0.2: hidden nearer than 1.21
    params.light.position = {0.0, 0.0, 2.2};  // 0.8 in front of the eye: 30% of the view
    EXPECT_FALSE(engine::lamp_in_view(engine::describe_frame(params, {}, 0, 0.0)));
    params.light.position = {0.6, 0.5, 1.6};  // 1.6 away: 16% of the view
    EXPECT_TRUE(engine::lamp_in_view(engine::describe_frame(params, {}, 0, 0.0)));
    // Either side of 0.2 / (0.2 * 2 * tan(22.5 deg)) = 1.207 straight ahead.
    params.light.position = {0.0, 0.0, 3.0 - 1.25};
    EXPECT_TRUE(engine::lamp_in_view(engine::describe_frame(params, {}, 0, 0.0)));
    params.light.position = {0.0, 0.0, 3.0 - 1.15};
    EXPECT_FALSE(engine::lamp_in_view(engine::describe_frame(params, {}, 0, 0.0)));
    params.light.lamp_size = 0.05;  // a smaller lamp may come nearer: 0.8 is 7.5% of the view
    params.light.position = {0.0, 0.0, 2.2};
    EXPECT_TRUE(engine::lamp_in_view(engine::describe_frame(params, {}, 0, 0.0)));
}

}  // namespace

// tests/unit/test_frame_key.cpp — what the recorder decides from the FrameDesc alone: the object's
// pipeline key (key_for) and the depth-free shortcut's coverage rule (single_coverage), each case
// of their rules on a frame described from a scene, no GPU.
#include <gtest/gtest.h>

#include <vector>

#include "engine/rendering/pipelines.h"
#include "engine/rendering/shortcuts.h"
#include "engine/scene/frame_desc.h"
#include "engine/scene/mesh.h"
#include "engine/scene/scene_params.h"

namespace {

using engine::MeshKind;
using engine::SceneParams;

/// The frame of `params` at t = 0 drawing a 12-triangle mesh without material parts.
engine::FrameDesc frame_of(const SceneParams& params) {
    return engine::describe_frame(params, std::vector<engine::MeshPart>{}, 12, 0.0);
}

bool covers_once(const SceneParams& params) {
    return engine::single_coverage(frame_of(params));
}

TEST(ShortcutSingleCoverage, TheDefaultCubeAndTheOtherConvexMeshesCoverEachPixelOnce) {
    SceneParams p;
    EXPECT_TRUE(covers_once(p)) << "the default cube";
    for (const MeshKind kind : {MeshKind::kSphere, MeshKind::kPlane}) {
        p.mesh.kind = kind;
        EXPECT_TRUE(covers_once(p)) << engine::to_string(kind);
    }
}

TEST(ShortcutSingleCoverage, TwoSidedAndNonConvexMeshesDoNot) {
    SceneParams p;
    p.two_sided = true;
    EXPECT_FALSE(covers_once(p)) << "two-sided: the back faces are drawn too";
    for (const MeshKind kind : {MeshKind::kTorus, MeshKind::kTeapot, MeshKind::kObj}) {
        SceneParams q;
        q.mesh.kind = kind;
        q.mesh.obj_path = "model.obj";
        EXPECT_FALSE(frame_of(q).convex) << engine::to_string(kind);
        EXPECT_FALSE(covers_once(q)) << engine::to_string(kind);
    }
}

TEST(ShortcutSingleCoverage, AnExtremeScaleRatioOrAZeroScaleDoesNot) {
    SceneParams p;
    p.transform.scale = {1.0, 1.0, 1e-2};  // a ratio of 100
    EXPECT_TRUE(covers_once(p));
    p.transform.scale = {1.0, 1.0, 1e-4};  // 10^4 > 10^3
    EXPECT_FALSE(covers_once(p));
    p.transform.scale = {1.0, 0.0, 1.0};
    EXPECT_FALSE(covers_once(p)) << "a flattened cube";
    // The ratio is read from the model's axes, so a rotation does not hide it, and a mirror (a
    // negative scale) counts by its size.
    p.transform.rotate_deg = 30.0;
    p.transform.rotate_axis = {1.0, 1.0, 0.0};
    p.transform.scale = {-2.0, 1.0, 5e-3};  // 400
    EXPECT_TRUE(covers_once(p));
    p.transform.scale = {-2.0, 1.0, 5e-4};  // 4000
    EXPECT_FALSE(covers_once(p));
}

TEST(ShortcutSingleCoverage, AnObjectFarFromTheEyeForItsSizeDoesNot) {
    SceneParams p;
    p.camera.far_plane = 1e4;
    p.transform.translate = {0.0, 0.0, -900.0};  // 903 from the eye, a unit cube
    EXPECT_TRUE(covers_once(p));
    p.transform.translate = {0.0, 0.0, -5000.0};
    EXPECT_FALSE(covers_once(p));
    p.transform.scale = {10.0, 10.0, 10.0};  // 5003 from the eye at size 10
    EXPECT_TRUE(covers_once(p));
}

TEST(ShortcutSingleCoverage, DepthFreeOnlyWithTheLayerOnAndNothingBesideTheObject) {
    const engine::FrameDesc frame = frame_of(SceneParams{});
    EXPECT_TRUE(engine::depth_free(engine::Shortcuts::all(), frame, false));
    EXPECT_FALSE(engine::depth_free(engine::Shortcuts::none(), frame, false));
    EXPECT_FALSE(engine::depth_free(engine::Shortcuts::all(), frame, true)) << "the lamp in view";
    SceneParams wire;
    wire.overlays.wireframe = true;
    EXPECT_FALSE(engine::depth_free(engine::Shortcuts::all(), frame_of(wire), false));
    EXPECT_EQ(engine::Shortcuts::from(true), engine::Shortcuts::all());
    EXPECT_EQ(engine::Shortcuts::from(false), engine::Shortcuts::none());
}

TEST(PipelineKeyOfFrame, TermsNeedAStrengthInSomeObjectMaterialNotTheLamp) {
    SceneParams p;
    p.material.specular = 0.0;
    engine::FrameDesc frame = frame_of(p);
    ASSERT_NE(frame.lamp(), nullptr);
    EXPECT_EQ(engine::key_for(frame).terms, engine::kTermAmbient | engine::kTermDiffuse);
    // A second object draw in a material with Ks: the term is compiled in.
    engine::FrameMaterial shiny = frame.materials.front();
    shiny.material.specular = 0.8;
    frame.materials.push_back(shiny);
    engine::FrameDraw second = frame.draws.front();
    second.material = 1;
    frame.draws.insert(frame.draws.begin() + 1, second);
    EXPECT_EQ(engine::key_for(frame).terms, engine::kAllTerms);
    // --terms leaves it out again.
    frame.terms.specular = false;
    EXPECT_EQ(engine::key_for(frame).terms, engine::kTermAmbient | engine::kTermDiffuse);
}

TEST(PipelineKeyOfFrame, TheWindingFollowsTheObjectsModelNotTheLamps) {
    SceneParams p;
    p.transform.scale = {1.0, -1.0, 1.0};
    EXPECT_FALSE(engine::key_for(frame_of(p)).front_ccw);
    p.transform.rotate_deg = 180.0;  // a rotation keeps the mirror a mirror
    EXPECT_FALSE(engine::key_for(frame_of(p)).front_ccw);
    p.transform.scale = {-1.0, -1.0, 1.0};  // two mirrors: a rotation
    EXPECT_TRUE(engine::key_for(frame_of(p)).front_ccw);
}

}  // namespace

// tests/gpu/test_leave_out.cpp — the engine does no work a scene does not need, by its own
// counters.
//
// Pipelines only for the modes and terms a run uses, the lamp only in view, the mesh uploaded once,
// no window-system library in a headless process: assertions read a counter or a list the engine
// keeps, never a timing. Where the engine reuses earlier work (recorded commands, a kept colour
// image), the assertion is on the images: each frame equals a fresh renderer's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <deque>
#include <string>
#include <vector>

#include "app/capture/capture.h"
#include "engine/reference/reference_renderer.h"
#include "engine/rendering/offscreen.h"
#include "engine/rendering/pipelines.h"
#include "engine/scene/mesh.h"
#include "tests/support/gpu_fixture.h"

namespace vkshade_test {
namespace {

using engine::Program;

engine::SceneParams small_scene() {
    engine::SceneParams p;
    p.width = 64;
    p.height = 48;
    return p;
}

engine::OffscreenRenderer make_renderer(uint32_t frames_in_flight = 2) {
    auto r = engine::OffscreenRenderer::create(GpuTest::context(), engine::ColorFormat::kRgba8Unorm,
                                               64, 48, frames_in_flight);
    EXPECT_TRUE(r.has_value()) << (r ? "" : r.error().message);
    r->set_shortcuts(engine::Shortcuts::all());  // as the capture renders
    return std::move(*r);
}

/// Every shortcut on, but the flat inputs up to `max_triangles` only.
engine::Shortcuts flat_inputs_up_to(size_t max_triangles) {
    engine::Shortcuts s = engine::Shortcuts::all();
    s.flat_inputs_max_triangles = max_triangles;
    return s;
}

/// Every shortcut on but the depth-free pass (and so the kept colour).
engine::Shortcuts with_depth() {
    engine::Shortcuts s = engine::Shortcuts::all();
    s.depth_free = false;
    return s;
}

/// Renders `frames` frames at t = k / fps, two in flight, the way a capture does.
void render_frames(engine::OffscreenRenderer& r, const engine::SceneParams& params, int frames) {
    std::deque<uint32_t> pending;
    for (int k = 0; k < frames; ++k) {
        if (pending.size() == r.frames_in_flight()) {
            ASSERT_TRUE(r.wait(pending.front()).has_value());
            pending.pop_front();
        }
        auto slot = r.submit(params, double(k) / params.fps);
        ASSERT_TRUE(slot.has_value()) << slot.error().message;
        pending.push_back(*slot);
    }
    for (uint32_t slot : pending) {
        ASSERT_TRUE(r.wait(slot).has_value());
    }
}

size_t count_program(const std::vector<engine::PipelineKey>& keys, Program program) {
    return static_cast<size_t>(std::ranges::count_if(
        keys, [&](const engine::PipelineKey& k) { return k.program == program; }));
}

class LeaveOut : public GpuTest {};

TEST_F(LeaveOut, PhongCaptureCreatesNoGouraudPipeline) {
    engine::OffscreenRenderer r = make_renderer();
    render_frames(r, small_scene(), 4);
    const auto& created = r.scene().pipelines().created();
    EXPECT_EQ(count_program(created, Program::kPhong), 1u);
    EXPECT_EQ(count_program(created, Program::kGouraud), 0u);
}

TEST_F(LeaveOut, GouraudPipelineIsCreatedOnFirstUseOnly) {
    engine::OffscreenRenderer r = make_renderer();
    engine::SceneParams params = small_scene();
    render_frames(r, params, 2);
    ASSERT_EQ(count_program(r.scene().pipelines().created(), Program::kGouraud), 0u);
    params.shading = engine::Shading::kGouraud;
    render_frames(r, params, 2);
    EXPECT_EQ(count_program(r.scene().pipelines().created(), Program::kGouraud), 1u);
    params.shading = engine::Shading::kPhong;  // switching back reuses what exists
    render_frames(r, params, 2);
    EXPECT_EQ(r.scene().pipelines().created().size(), 2u);
}

struct TermCase {
    double ambient, diffuse, specular;
    uint32_t expected_terms;
    const char* name;
};

class ZeroStrengthTerm : public GpuTest, public ::testing::WithParamInterface<TermCase> {};

TEST_P(ZeroStrengthTerm, SelectsTheVariantWithoutIt) {
    engine::OffscreenRenderer r = make_renderer();
    engine::SceneParams params = small_scene();
    params.material.ambient = GetParam().ambient;
    params.material.diffuse = GetParam().diffuse;
    params.material.specular = GetParam().specular;
    render_frames(r, params, 2);
    const auto& used = r.scene().variants_used();
    ASSERT_EQ(used.size(), 1u);
    EXPECT_EQ(used[0].program, Program::kPhong);
    EXPECT_EQ(used[0].terms, GetParam().expected_terms) << engine::describe(used[0]);
    ASSERT_EQ(r.scene().pipelines().created().size(), 1u);
    EXPECT_EQ(r.scene().pipelines().created()[0].terms, GetParam().expected_terms);
}

INSTANTIATE_TEST_SUITE_P(
    Terms, ZeroStrengthTerm,
    ::testing::Values(
        TermCase{0.1, 1.0, 0.5, engine::kAllTerms, "AllTerms"},
        TermCase{0.1, 1.0, 0.0, engine::kTermAmbient | engine::kTermDiffuse, "NoSpecular"},
        TermCase{0.1, 0.0, 0.0, engine::kTermAmbient, "AmbientOnly"},
        TermCase{0.0, 1.0, 0.5, engine::kTermDiffuse | engine::kTermSpecular, "NoAmbient"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

// --- the Phong variant with flat lighting inputs (pipelines.h, lighting.glsl) ---

TEST_F(LeaveOut, APhongMeshOfFewTrianglesGetsTheFlatLightingVariant) {
    engine::OffscreenRenderer r = make_renderer();
    render_frames(r, small_scene(), 2);  // the cube: 12 triangles
    ASSERT_EQ(r.scene().variants_used().size(), 1u);
    EXPECT_TRUE(r.scene().variants_used()[0].flat_lighting)
        << engine::describe(r.scene().variants_used()[0]);
    EXPECT_EQ(engine::describe(r.scene().variants_used()[0]),
              "phong[ambient+diffuse+specular, ccw, flat inputs, no depth]");
}

// A cube of two material parts (for kObj meshes; no file is read): for "dull.obj" both with Ks
// 0, for any other path the first in the scene's material and the second with Ks 0.8.
engine::Result<engine::Mesh> cube_of_two_parts(const engine::MeshParams& params) {
    engine::Mesh mesh = engine::make_cube();
    const bool dull = params.obj_path == "dull.obj";
    engine::PartMaterial part;
    part.name = dull ? "dull" : "shiny";
    part.specular = dull ? 0.0 : 0.8;
    mesh.parts = {engine::MeshPart{0, 6, dull, part}, engine::MeshPart{6, 6, true, part}};
    return mesh;
}

/// `key` with the fields the frame does not decide (the shortcut layer's and the probe's) as
/// key_for() leaves them.
engine::PipelineKey frame_fields(engine::PipelineKey key) {
    key.flat_lighting = false;
    key.depth_test = true;
    key.probe = engine::ProbeOutput::kNone;
    return key;
}

struct KeyCase {
    const char* name;
    engine::SceneParams params;
    const char* key;  ///< describe(key_for(frame)), the choices the frame makes
};

std::vector<KeyCase> key_cases() {
    std::vector<KeyCase> cases;
    const engine::SceneParams base = small_scene();
    cases.push_back({"default cube", base, "phong[ambient+diffuse+specular, ccw]"});
    engine::SceneParams p = base;
    p.shading = engine::Shading::kGouraud;
    cases.push_back({"gouraud", p, "gouraud[ambient+diffuse+specular, ccw]"});
    p = base;
    p.shading = engine::Shading::kFlat;
    cases.push_back({"flat", p, "flat[ambient+diffuse+specular, ccw]"});
    p = base;
    p.mesh.kind = engine::MeshKind::kSphere;
    p.two_sided = true;
    cases.push_back({"two-sided sphere", p, "phong[ambient+diffuse+specular, ccw, two-sided]"});
    p = base;
    p.mesh.kind = engine::MeshKind::kObj;
    p.mesh.obj_path = "shiny.obj";
    p.material.specular = 0.0;  // the shiny part's Ks still needs the term
    cases.push_back({"a part's Ks, scene specular 0", p, "phong[ambient+diffuse+specular, ccw]"});
    p.mesh.obj_path = "dull.obj";
    p.material.specular = 0.5;  // no part draws with it: every Ks is 0
    cases.push_back({"every part Ks 0, scene specular 0.5", p, "phong[ambient+diffuse, ccw]"});
    p = base;
    p.transform.scale = {-1.0, 1.0, 1.0};
    cases.push_back({"mirrored", p, "phong[ambient+diffuse+specular, cw]"});
    p = base;
    p.terms.diffuse = false;
    p.material.ambient = 0.0;
    cases.push_back({"terms left out", p, "phong[specular, ccw]"});
    return cases;
}

TEST_F(LeaveOut, TheObjectKeyIsTheFramesKeyPlusOnlyTheShortcutAndProbeFields) {
    // What the viewer's pipeline label and the bench's table show is the pipeline drawn: every
    // choice but flat inputs, the depth test and the probe is key_for(frame()).
    for (const engine::Shortcuts& shortcuts :
         {engine::Shortcuts::all(), engine::Shortcuts::none()}) {
        auto made = engine::OffscreenRenderer::create(
            GpuTest::context(), engine::ColorFormat::kRgba8Unorm, 64, 48, 2, cube_of_two_parts);
        ASSERT_TRUE(made.has_value()) << made.error().message;
        engine::OffscreenRenderer& r = *made;
        r.set_shortcuts(shortcuts);
        for (const KeyCase& c : key_cases()) {
            SCOPED_TRACE(c.name);
            ASSERT_TRUE(r.prepare(c.params, 0.0).has_value());
            const engine::PipelineKey key = engine::key_for(r.scene().frame());
            EXPECT_EQ(engine::describe(key), c.key);
            EXPECT_EQ(key, frame_fields(r.scene().object_key()))
                << engine::describe(r.scene().object_key());
            if (shortcuts == engine::Shortcuts::none()) {
                EXPECT_EQ(key, r.scene().object_key()) << "no shortcut: the frame decides all";
            }
            render_frames(r, c.params, 1);
            EXPECT_TRUE(std::ranges::find(r.scene().variants_used(), r.scene().object_key()) !=
                        r.scene().variants_used().end())
                << "the key is one the frames were drawn with";
        }
    }
}

TEST_F(LeaveOut, ATermNoMaterialHasAStrengthForIsLeftOutAndTheImageIsTheReferences) {
    // Every part's Ks is 0 while the scene's specular is 0.5: the specular term is compiled out,
    // and the image is still the reference's, which evaluates every term asked for.
    engine::SceneParams params = small_scene();
    params.mesh.kind = engine::MeshKind::kObj;
    params.mesh.obj_path = "dull.obj";
    params.camera.eye = {1.5, 1.8, 2.6};  // faces of both parts
    auto made =
        engine::OffscreenRenderer::create(GpuTest::context(), engine::ColorFormat::kRgba32f,
                                          params.width, params.height, 1, cube_of_two_parts);
    ASSERT_TRUE(made.has_value()) << made.error().message;
    made->set_shortcuts(engine::Shortcuts::all());
    auto image = made->render_rgba32f(params);
    ASSERT_TRUE(image.has_value()) << image.error().message;
    EXPECT_EQ(made->scene().object_key().terms, engine::kTermAmbient | engine::kTermDiffuse);
    auto mesh = cube_of_two_parts(params.mesh);
    ASSERT_TRUE(mesh.has_value());
    const engine::ReferenceImage expected = engine::render_reference(params, *mesh);
    // Float against double without a highlight: 1e-5, as the two-sided reference tests.
    expect_images_near(*image, expected.color, expected.mask, 1e-5, "specular left out");
}

TEST_F(LeaveOut, TheShortcutFieldsOfTheObjectKeyAreTheOnesPrepareChose) {
    engine::OffscreenRenderer r = make_renderer();
    engine::SceneParams params = small_scene();
    ASSERT_TRUE(r.prepare(params, 0.0).has_value());
    EXPECT_EQ(engine::describe(r.scene().object_key()),
              "phong[ambient+diffuse+specular, ccw, flat inputs, no depth]");
    params.shading = engine::Shading::kGouraud;
    params.material.specular = 0.0;
    ASSERT_TRUE(r.prepare(params, 0.0).has_value());
    EXPECT_EQ(engine::describe(r.scene().object_key()), "gouraud[ambient+diffuse, ccw, no depth]");
}

TEST_F(LeaveOut, AHeavyPhongMeshAndGouraudReadTheBlocks) {
    engine::SceneParams params = small_scene();
    params.mesh.kind = engine::MeshKind::kSphere;
    params.mesh.sphere_rings = 96;  // 2 * 96 * 95 = 18,240 triangles > kFlatLightingMaxTriangles
    params.mesh.sphere_segments = 96;
    engine::OffscreenRenderer r = make_renderer();
    render_frames(r, params, 2);
    ASSERT_GT(r.scene().triangle_count(), engine::kFlatLightingMaxTriangles);
    params.shading = engine::Shading::kGouraud;
    params.mesh = engine::MeshParams{};  // the cube, which Phong would draw flat
    render_frames(r, params, 2);
    for (const engine::PipelineKey& key : r.scene().pipelines().created()) {
        EXPECT_FALSE(key.flat_lighting) << engine::describe(key);
    }
    EXPECT_EQ(r.scene().pipelines().created().size(), 2u);
}

/// A named change to small_scene(), for the parametrised tests below.
struct SceneCase {
    const char* name;
    void (*change)(engine::SceneParams&);
};

/// Renders `params` at t = 0 and 1.3 to float images with two renderers, `set_up_a` and
/// `set_up_b` applied to each after creation, and expects the same bits.
void expect_same_bits(const engine::SceneParams& params,
                      void (*set_up_a)(engine::OffscreenRenderer&),
                      void (*set_up_b)(engine::OffscreenRenderer&), const char* name,
                      engine::OffscreenRenderer* a_out = nullptr,
                      engine::OffscreenRenderer* b_out = nullptr) {
    auto make = [&](void (*set_up)(engine::OffscreenRenderer&)) {
        auto r = engine::OffscreenRenderer::create(
            GpuTest::context(), engine::ColorFormat::kRgba32f, params.width, params.height, 1);
        EXPECT_TRUE(r.has_value()) << (r ? "" : r.error().message);
        set_up(*r);
        return std::move(*r);
    };
    engine::OffscreenRenderer a = make(set_up_a);
    engine::OffscreenRenderer b = make(set_up_b);
    for (const double t : {0.0, 1.3}) {
        auto image_a = a.render_rgba32f(params, t);
        auto image_b = b.render_rgba32f(params, t);
        ASSERT_TRUE(image_a.has_value() && image_b.has_value());
        ASSERT_EQ(image_a->pixels.size(), image_b->pixels.size());
        EXPECT_EQ(std::memcmp(image_a->pixels.data(), image_b->pixels.data(),
                              image_a->pixels.size() * sizeof(glm::vec4)),
                  0)
            << name << " at t = " << t;
    }
    if (a_out != nullptr && b_out != nullptr) {
        *a_out = std::move(a);
        *b_out = std::move(b);
    }
}

class FlatLighting : public GpuTest, public ::testing::WithParamInterface<SceneCase> {};

// The flat variant passes the blocks' values on bit for bit: the same scene drawn both ways gives
// the same float image, to the last bit.
TEST_P(FlatLighting, DrawsTheSameImageAsTheBlocks) {
    engine::SceneParams params = small_scene();
    params.light.position = {0.6, 0.5, 1.2};  // the lamp in view too
    GetParam().change(params);
    engine::OffscreenRenderer flat;
    engine::OffscreenRenderer blocks;
    expect_same_bits(
        params, [](engine::OffscreenRenderer& r) { r.set_shortcuts(flat_inputs_up_to(SIZE_MAX)); },
        [](engine::OffscreenRenderer& r) { r.set_shortcuts(flat_inputs_up_to(0)); },
        GetParam().name, &flat, &blocks);
    EXPECT_TRUE(flat.scene().variants_used()[0].flat_lighting);
    EXPECT_FALSE(blocks.scene().variants_used()[0].flat_lighting);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, FlatLighting,
    ::testing::Values(
        SceneCase{"DefaultCube", [](engine::SceneParams&) {}},
        SceneCase{"MovingLight", [](engine::SceneParams& p) { p.light.moving = true; }},
        SceneCase{"TwoSidedSphere",
                  [](engine::SceneParams& p) {
                      p.mesh.kind = engine::MeshKind::kSphere;
                      p.two_sided = true;
                      p.camera.eye = {0.0, 0.0, 0.3};  // inside: the back faces are lit
                  }},
        SceneCase{"MirroredTorusHdrLight",
                  [](engine::SceneParams& p) {
                      p.mesh.kind = engine::MeshKind::kTorus;
                      p.transform.scale = {-1.0, 1.0, 1.0};
                      p.light.color = {4.0, 3.0, 2.0};
                      p.material.shininess = 0.0;
                  }},
        SceneCase{"EyeMovedNoAmbient",
                  [](engine::SceneParams& p) {
                      p.camera.eye = {1.0, 0.5, 2.5};
                      p.material.ambient = 0.0;
                      p.object_color = {0.2, 0.7, 0.9};
                  }}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

// --- drawing without a depth test where the object alone covers each pixel once ---

TEST_F(LeaveOut, TheCubeAloneIsDrawnWithoutDepth) {
    engine::OffscreenRenderer r = make_renderer();
    render_frames(r, small_scene(), 2);  // the lamp is out of view
    ASSERT_EQ(r.scene().variants_used().size(), 1u);
    EXPECT_FALSE(r.scene().variants_used()[0].depth_test);
    engine::SceneParams params = small_scene();
    ASSERT_TRUE(r.prepare(params, 0.0).has_value());
    EXPECT_FALSE(r.scene().pass_for(VK_NULL_HANDLE, {64, 48}).depth);
    render_frames(r, params, 4);
    EXPECT_EQ(r.counters().colour_kept_frames, 5u) << "every frame after the first keeps";
}

class DepthNeeded : public GpuTest, public ::testing::WithParamInterface<SceneCase> {};

TEST_P(DepthNeeded, KeepsTheDepthTest) {
    engine::OffscreenRenderer r = make_renderer();
    engine::SceneParams params = small_scene();
    GetParam().change(params);
    render_frames(r, params, 2);
    ASSERT_FALSE(r.scene().variants_used().empty());
    for (const engine::PipelineKey& key : r.scene().variants_used()) {
        EXPECT_TRUE(key.depth_test) << engine::describe(key);
    }
    EXPECT_TRUE(r.scene().pass_for(VK_NULL_HANDLE, {64, 48}).depth);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, DepthNeeded,
    ::testing::Values(
        SceneCase{"LampInView",
                  [](engine::SceneParams& p) {
                      p.light.position = {0.5, 0.5, 1.0};
                  }},
        SceneCase{"Torus", [](engine::SceneParams& p) { p.mesh.kind = engine::MeshKind::kTorus; }},
        SceneCase{"Teapot",
                  [](engine::SceneParams& p) { p.mesh.kind = engine::MeshKind::kTeapot; }},
        SceneCase{"TwoSided", [](engine::SceneParams& p) { p.two_sided = true; }},
        SceneCase{"FlattenedBeyondAThousand",
                  [](engine::SceneParams& p) {
                      p.transform.scale = {1.0, 1.0, 1e-4};
                  }},
        SceneCase{"FarFromTheEye",
                  [](engine::SceneParams& p) {
                      p.transform.translate = {0.0, 0.0, -5000.0};
                      p.camera.far_plane = 1e4;
                  }}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

class DepthFree : public GpuTest, public ::testing::WithParamInterface<SceneCase> {};

// Without the depth test the object must draw exactly what it draws with it.
TEST_P(DepthFree, DrawsTheSameImageAsWithDepth) {
    engine::SceneParams params = small_scene();
    params.width = 96;
    params.height = 72;
    params.light.draw_lamp = false;
    GetParam().change(params);
    engine::OffscreenRenderer free;
    engine::OffscreenRenderer tested;
    expect_same_bits(
        params, [](engine::OffscreenRenderer& r) { r.set_shortcuts(engine::Shortcuts::all()); },
        [](engine::OffscreenRenderer& r) { r.set_shortcuts(with_depth()); }, GetParam().name, &free,
        &tested);
    EXPECT_FALSE(free.scene().variants_used()[0].depth_test) << GetParam().name;
    EXPECT_TRUE(tested.scene().variants_used()[0].depth_test);
}

INSTANTIATE_TEST_SUITE_P(Scenes, DepthFree,
                         ::testing::Values(SceneCase{"Cube", [](engine::SceneParams&) {}},
                                           SceneCase{"TurnedCubeMovingLight",
                                                     [](engine::SceneParams& p) {
                                                         p.transform.rotate_deg = 37.0;
                                                         p.transform.rotate_axis = {1.0, 1.0, 0.2};
                                                         p.light.moving = true;
                                                     }},
                                           SceneCase{"StretchedMirroredSphere",
                                                     [](engine::SceneParams& p) {
                                                         p.mesh.kind = engine::MeshKind::kSphere;
                                                         p.transform.scale = {-1.5, 0.7, 1.0};
                                                         p.transform.rotate_deg = 20.0;
                                                     }},
                                           SceneCase{"SphereCutByTheNearPlane",
                                                     [](engine::SceneParams& p) {
                                                         p.mesh.kind = engine::MeshKind::kSphere;
                                                         p.camera.eye = {0.0, 0.2, 0.62};
                                                         p.camera.near_plane = 0.3;
                                                     }},
                                           SceneCase{"EyeInsideTheSphere",
                                                     [](engine::SceneParams& p) {
                                                         p.mesh.kind = engine::MeshKind::kSphere;
                                                         p.camera.eye = {0.0, 0.0, 0.2};
                                                     }},
                                           SceneCase{"PlaneFromAbove",
                                                     [](engine::SceneParams& p) {
                                                         p.mesh.kind = engine::MeshKind::kPlane;
                                                         p.camera.eye = {0.3, 2.0, 1.5};
                                                     }},
                                           SceneCase{"WideAngleCubeEdgeOn",
                                                     [](engine::SceneParams& p) {
                                                         p.camera.eye = {2.0, 0.0, 2.0};
                                                         p.camera.fov_deg = 120.0;
                                                     }}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

// A depth-free frame that draws the same pixels as the frame before keeps the colour image
// instead of clearing it. Frame by frame it must equal a frame rendered from scratch, also across
// changes that move the object's pixels (the camera, the clear colour, the lamp coming into view
// and leaving, a resize of the scene's aspect) or change only its colours.
TEST_F(LeaveOut, AKeptColourFrameIsTheFrameRenderedFromScratch) {
    engine::SceneParams params = small_scene();
    params.light.moving = true;  // the lamp's orbit passes through the view
    params.light.speed = 7.0;
    std::vector<engine::SceneParams> sequence;
    for (int k = 0; k < 14; ++k) {
        engine::SceneParams p = params;
        if (k >= 5 && k < 8) {
            p.camera.eye = {0.4, 0.3, 2.8};  // the cube's pixels move
        }
        if (k == 9) {
            p.clear_color = {0.3, 0.2, 0.1};
        }
        if (k >= 11) {
            p.object_color = {0.2, 0.9, 0.3};  // colours only
        }
        sequence.push_back(p);
    }
    engine::OffscreenRenderer kept = make_renderer(1);
    bool some_lamp = false;
    for (size_t k = 0; k < sequence.size(); ++k) {
        const double t = double(k) / params.fps;
        auto image = kept.render_rgba8(sequence[k], t);
        ASSERT_TRUE(image.has_value()) << image.error().message;
        const engine::RecordedPass pass = kept.scene().pass_for(VK_NULL_HANDLE, {64, 48});
        some_lamp = some_lamp || pass.lamp_pipeline != VK_NULL_HANDLE;
        engine::OffscreenRenderer fresh = make_renderer(1);
        auto expected = fresh.render_rgba8(sequence[k], t);
        ASSERT_TRUE(expected.has_value());
        SCOPED_TRACE("frame " + std::to_string(k));
        expect_images_equal(*image, *expected);
    }
    EXPECT_TRUE(some_lamp) << "the lamp never came into view: the test lost its point";
    // Kept: frames 1-4 (before the camera moves), 6-7, 8 is the camera back (cleared), 10 (after
    // the clear colour's frame 9 and its return at 10: cleared), 12-13; the lamp's frames clear.
    EXPECT_GE(kept.counters().colour_kept_frames, 5u);
    EXPECT_LT(kept.counters().colour_kept_frames, sequence.size() - 4);
}

TEST_F(LeaveOut, LampOutOfViewIsNeitherDrawnNorBuilt) {
    engine::OffscreenRenderer r = make_renderer();
    engine::SceneParams params = small_scene();
    params.light.position = {0.0, 0.0, 10.0};  // behind the camera at z = 3
    render_frames(r, params, 3);
    EXPECT_EQ(count_program(r.scene().pipelines().created(), Program::kLamp), 0u);
    EXPECT_EQ(r.scene().counters().lamp_draws, 0u);
    EXPECT_GT(r.scene().counters().object_draws, 0u);
}

TEST_F(LeaveOut, LampSwitchedOffIsNeitherDrawnNorBuilt) {
    engine::OffscreenRenderer r = make_renderer();
    engine::SceneParams params = small_scene();
    params.light.position = {0.5, 0.5, 1.0};  // in view
    params.light.draw_lamp = false;
    render_frames(r, params, 3);
    EXPECT_EQ(count_program(r.scene().pipelines().created(), Program::kLamp), 0u);
    EXPECT_EQ(r.scene().counters().lamp_draws, 0u);
}

TEST_F(LeaveOut, LampInViewIsDrawnWithItsPipeline) {
    engine::OffscreenRenderer r = make_renderer();
    engine::SceneParams params = small_scene();
    params.light.position = {0.5, 0.5, 1.0};
    render_frames(r, params, 3);
    EXPECT_EQ(count_program(r.scene().pipelines().created(), Program::kLamp), 1u);
    EXPECT_GT(r.scene().counters().lamp_draws, 0u);
}

/// Renders frames 0..frames-1 at t = k / fps through `r`, two slots taking turns, and expects
/// each to equal a fresh one-slot renderer's image of the same frame: whatever `r` kept from
/// earlier frames (recorded commands, kept colour) never shows.
void expect_frames_as_fresh(GpuTest& test, engine::OffscreenRenderer& r,
                            const engine::SceneParams& params, int first, int frames) {
    for (int k = first; k < first + frames; ++k) {
        const double t = double(k) / params.fps;
        auto image = r.render_rgba8(params, t);
        ASSERT_TRUE(image.has_value()) << image.error().message;
        engine::OffscreenRenderer fresh = make_renderer(1);
        auto expected = fresh.render_rgba8(params, t);
        ASSERT_TRUE(expected.has_value()) << expected.error().message;
        test.expect_images_equal(*image, *expected, "frame " + std::to_string(k));
    }
}

TEST_F(LeaveOut, SteadyFramesEqualFreshRenders) {
    engine::OffscreenRenderer r = make_renderer();
    expect_frames_as_fresh(*this, r, small_scene(), 0, 6);
    EXPECT_EQ(r.scene().counters().mesh_uploads, 1u) << "the mesh is uploaded once";
    EXPECT_EQ(r.scene().pipelines().created().size(), 1u);
}

TEST_F(LeaveOut, AMovingLightsFramesEqualFreshRenders) {
    engine::OffscreenRenderer r = make_renderer();
    engine::SceneParams params = small_scene();
    params.light.moving = true;
    params.light.draw_lamp = false;
    expect_frames_as_fresh(*this, r, params, 0, 6);
    EXPECT_EQ(r.scene().counters().mesh_uploads, 1u);
}

TEST_F(LeaveOut, FramesAfterAChangedParameterShowTheChange) {
    engine::OffscreenRenderer r = make_renderer();
    engine::SceneParams params = small_scene();
    expect_frames_as_fresh(*this, r, params, 0, 3);
    params.object_color = {0.2, 0.9, 0.3};  // a push constant: part of the recorded commands
    expect_frames_as_fresh(*this, r, params, 3, 3);
    params.clear_color = {0.4, 0.1, 0.1};  // the clear value of a kept colour image
    expect_frames_as_fresh(*this, r, params, 6, 3);
}

TEST_F(LeaveOut, AReusedCommandBufferRendersWhatAFreshRecordingRenders) {
    // The moving light with its lamp in view: frame 5 from a renderer that re-submits recorded
    // commands must equal frame 5 rendered from scratch. The lamp moves through the uniforms.
    engine::SceneParams params = small_scene();
    params.light.moving = true;
    params.light.position = {0.5, 0.5, 1.0};
    const double t5 = 5.0 / params.fps;
    ASSERT_TRUE(engine::lamp_in_view(engine::describe_frame(params, {}, 0, t5)));
    engine::OffscreenRenderer reused = make_renderer(1);
    engine::ImageRgba8 last;
    for (int k = 0; k <= 5; ++k) {
        auto image = reused.render_rgba8(params, double(k) / params.fps);
        ASSERT_TRUE(image.has_value());
        last = std::move(*image);
    }
    EXPECT_LT(reused.counters().command_buffers_recorded, 6u) << "some frames were re-submitted";
    engine::OffscreenRenderer fresh = make_renderer(1);
    auto expected = fresh.render_rgba8(params, t5);
    ASSERT_TRUE(expected.has_value());
    // Exactly equal: the same commands and uniforms.
    expect_images_equal(last, *expected);
}

TEST_F(LeaveOut, AHeadlessProcessMapsNoWindowSystemLibrary) {
    engine::OffscreenRenderer r = make_renderer();
    render_frames(r, small_scene(), 2);
    const std::vector<std::string> libs = app::mapped_window_system_libraries();
    EXPECT_TRUE(libs.empty()) << "mapped: " << (libs.empty() ? "" : libs.front());
}

}  // namespace
}  // namespace vkshade_test

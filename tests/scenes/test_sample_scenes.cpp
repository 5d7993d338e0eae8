// tests/scenes/test_sample_scenes.cpp — every scene in scenes/ renders in both modes and shows what
// it was made to show; every capture.json replays its run exactly; bad scene and OBJ files are
// refused by the binary with one line, exit code 2 and nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "app/scene_io/obj_loader.h"
#include "app/scene_io/scene_file.h"
#include "engine/scene/teapot.h"
#include "tests/support/capture_folder.h"
#include "tests/support/child_process.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/test_dir.h"

namespace vkshade_test {
namespace {

namespace fs = std::filesystem;
using engine::SceneParams;
using engine::Shading;

const fs::path kScenes = VKSHADE_SCENES_DIR;
const std::vector<std::string> kSampleScenes = {"default_cube",
                                                "gouraud_vertex_highlight",
                                                "gouraud_face_highlight",
                                                "sphere_coarse",
                                                "sphere_fine",
                                                "torus_coarse",
                                                "torus_fine",
                                                "moving_light",
                                                "teapot"};

SceneParams load_scene(const std::string& name, uint32_t width, uint32_t height) {
    auto scene = app::read_scene_file(kScenes / (name + ".json"));
    EXPECT_TRUE(scene.has_value()) << scene.error().message;
    SceneParams params = scene ? *scene : SceneParams{};
    params.width = width;
    params.height = height;
    return params;
}

engine::ImageRgba32f render(const SceneParams& params, double t = 0.0) {
    auto loader = app::make_mesh_loader(params.mesh);
    EXPECT_TRUE(loader.has_value()) << loader.error().message;
    auto renderer = engine::OffscreenRenderer::create(
        GpuTest::context(), engine::ColorFormat::kRgba32f, params.width, params.height, 1,
        loader ? std::move(*loader) : engine::MeshLoader{});
    EXPECT_TRUE(renderer.has_value()) << renderer.error().message;
    auto image = renderer ? renderer->render_rgba32f(params, t)
                          : engine::Result<engine::ImageRgba32f>(engine::ImageRgba32f{});
    EXPECT_TRUE(image.has_value()) << image.error().message;
    return image ? std::move(*image) : engine::ImageRgba32f{};
}

SceneParams with_shading(SceneParams params, Shading shading) {
    params.shading = shading;
    return params;
}

size_t object_pixels(const engine::ImageRgba32f& image, const SceneParams& params) {
    const glm::vec4 clear(glm::vec3(params.clear_color), 1.0f);
    return static_cast<size_t>(
        std::ranges::count_if(image.pixels, [&](const glm::vec4& p) { return p != clear; }));
}

TEST(SampleScenes, TheFolderHoldsExactlyTheTestedScenes) {
    std::vector<std::string> found;
    for (const auto& entry : fs::directory_iterator(kScenes)) {
        if (entry.path().extension() == ".json") {
            found.push_back(entry.path().stem().string());
        }
    }
    std::ranges::sort(found);
    std::vector<std::string> listed = kSampleScenes;
    std::ranges::sort(listed);
    EXPECT_EQ(found, listed) << "a new scene file needs its entry in kSampleScenes";
}

class SampleScene : public GpuTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(SampleScene, RendersInBothModesWithTheObjectInViewAndDistinctLooks) {
    const SceneParams params = load_scene(GetParam(), 96, 72);
    // t = 3 s: the moving light's orbit starts level with the cube's centre (z = 0), which leaves
    // the front face in ambient light only; at t = 3 it is at (1.28, 1, 1.99), in front.
    constexpr double kT = 3.0;
    const engine::ImageRgba32f phong = render(with_shading(params, Shading::kPhong), kT);
    const engine::ImageRgba32f gouraud = render(with_shading(params, Shading::kGouraud), kT);
    ASSERT_EQ(phong.pixels.size(), size_t{96} * 72);
    EXPECT_EQ(engine::count_non_finite(phong), 0u);
    EXPECT_EQ(engine::count_non_finite(gouraud), 0u);
    // Every scene frames its object: a tenth of the image at least (the smallest, the torus seen
    // from above, covers about a fifth).
    EXPECT_GT(object_pixels(phong, params), phong.pixels.size() / 10);
    // Per-vertex and per-fragment lighting differ somewhere in every scene by more than rounding.
    expect_images_differ(phong, gouraud, 0.01, "phong and gouraud");
}

INSTANTIATE_TEST_SUITE_P(Scenes, SampleScene, ::testing::ValuesIn(kSampleScenes),
                         [](const auto& param_info) { return param_info.param; });

/// The specular term alone: the image with the scene's ks minus the image with ks = 0.
engine::ImageRgba32f specular_only(SceneParams params) {
    engine::ImageRgba32f with = render(params);
    params.material.specular = 0.0;
    const engine::ImageRgba32f without = render(params);
    for (size_t i = 0; i < with.pixels.size(); ++i) {
        with.pixels[i] -= without.pixels[i];
    }
    return with;
}

TEST_F(GpuTest, VertexHighlightSceneGivesGouraudABrightLineAlongTheDiagonal) {
    // 320×240, eye at z = 4, front face at z = 1 (the cube scaled by 2): one world unit on the
    // face is 240 / (2·3·tan 22.5°) = 96.6 px, and face point (x, y) is pixel (160 + 96.6x,
    // 120 − 96.6y). The highlight sits on the face's (+1, +1) corner, at the diagonal's end.
    const SceneParams params = load_scene("gouraud_vertex_highlight", 320, 240);
    const double px_per_unit = 240.0 / (2.0 * 3.0 * std::tan(std::numbers::pi / 8.0));
    auto at = [&](const engine::ImageRgba32f& image, double x, double y) {
        return static_cast<double>(average(image, static_cast<uint32_t>(160.0 + px_per_unit * x),
                                           static_cast<uint32_t>(120.0 - px_per_unit * y), 0)
                                       .r);
    };
    const engine::ImageRgba32f gouraud = specular_only(with_shading(params, Shading::kGouraud));
    const engine::ImageRgba32f phong = specular_only(with_shading(params, Shading::kPhong));
    // Gouraud: the corner's specular (ks · 1 · red 1.0 = 0.5 at the exact mirror direction) times
    // its barycentric weight, which at (1 − a, 1 − b) is 1 − max(a, b)/2 in either triangle. Its
    // iso-lines are straight and meet at a kink on the diagonal: the bright line. Points 0.5 and
    // 1 from the corner, on the diagonal and 22.5° to either side of it. Sampling the pixel that
    // contains the point moves it up to 1 px (0.01 units): ±0.003 in the value, so ±0.006.
    const std::array<std::pair<double, double>, 6> points{{{0.354, 0.354},
                                                           {0.462, 0.191},
                                                           {0.191, 0.462},
                                                           {0.707, 0.707},
                                                           {0.924, 0.383},
                                                           {0.383, 0.924}}};
    for (const auto& [a, b] : points) {
        EXPECT_NEAR(at(gouraud, 1.0 - a, 1.0 - b), 0.5 * (1.0 - std::max(a, b) / 2.0), 0.006)
            << "a=" << a << " b=" << b;
    }
    // Phong's lobe (shininess 32) stays at the corner: one unit away it has all but vanished,
    // where Gouraud still shows two thirds of the peak.
    EXPECT_LT(at(phong, 1.0 - 0.707, 1.0 - 0.707), 0.01);
    EXPECT_GT(at(gouraud, 1.0 - 0.707, 1.0 - 0.707), 0.3);
}

TEST_F(GpuTest, FaceHighlightSceneShowsTheHighlightOnlyInPhong) {
    const SceneParams params = load_scene("gouraud_face_highlight", 320, 240);
    const float phong = average(render(with_shading(params, Shading::kPhong)), 160, 120).r;
    const float gouraud = average(render(with_shading(params, Shading::kGouraud)), 160, 120).r;
    // Phong's centre: (ka + kd + ks)·1.0 = 1.6 in red; Gouraud interpolates the four corners,
    // where the shininess-32 lobe has fallen to a few percent.
    EXPECT_NEAR(phong, 1.6f, 0.01f);
    EXPECT_GT(phong - gouraud, 0.3f);
}

TEST_F(GpuTest, FinerTessellationBringsGouraudCloserToPhong) {
    for (const auto& [coarse, fine] :
         {std::pair{"sphere_coarse", "sphere_fine"}, std::pair{"torus_coarse", "torus_fine"}}) {
        auto gap = [](const SceneParams& p) {
            return engine::compare_images(render(with_shading(p, Shading::kPhong)),
                                          render(with_shading(p, Shading::kGouraud)), {})
                .rmse;
        };
        const double coarse_gap = gap(load_scene(coarse, 160, 120));
        const double fine_gap = gap(load_scene(fine, 160, 120));
        // Gouraud's error shrinks with the square of the facet size; 8× finer is far more than a
        // factor 3 closer.
        EXPECT_GT(coarse_gap, 3.0 * fine_gap) << coarse << " " << coarse_gap << " vs " << fine_gap;
    }
}

TEST_F(GpuTest, MovingLightSceneChangesWithTimeAndRepeats) {
    const SceneParams params = load_scene("moving_light", 96, 72);
    const engine::ImageRgba32f start = render(params, 0.0);
    expect_images_differ(start, render(params, 0.5), 0.01, "t = 0 and t = 0.5");
    expect_images_near(render(params, 0.0), start, {}, 0.0, "t = 0 twice");
}

TEST(Teapot, IsGeneratedFrom32PatchesFacingOutwardWithFiniteUnitNormals) {
    const engine::Mesh mesh = engine::make_teapot(4);
    EXPECT_EQ(mesh.triangle_count(), size_t{32 * 4 * 4 * 2});
    // Divergence theorem: Σ p0·(p1 × p2)/6 is the enclosed volume, positive when the triangles
    // wind counter-clockwise seen from outside. Newell's teapot is not closed (the spout and
    // the rim gap), but the body dominates: about 0.09 in the unit-box frame.
    double volume = 0.0;
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        const glm::dvec3 a(mesh.vertices[mesh.indices[3 * t]].position);
        const glm::dvec3 b(mesh.vertices[mesh.indices[3 * t + 1]].position);
        const glm::dvec3 c(mesh.vertices[mesh.indices[3 * t + 2]].position);
        volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    EXPECT_GT(volume, 0.05);
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const engine::Vertex& v : mesh.vertices) {
        EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    EXPECT_FLOAT_EQ(hi.x - lo.x, 1.0f) << "spout to handle is the largest side";
    EXPECT_LT(hi.y - lo.y, hi.x - lo.x);
}

// --- the binary ---

using RunResult = vkshade_test::RunOutput;
using vkshade_test::read_file;

using vkshade_test::test_dir;

RunResult run_vkshade(const std::vector<std::string>& args) {
    return vkshade_test::run_child(VKSHADE_BINARY, args, test_dir());
}

class SampleSceneCli : public ::testing::TestWithParam<std::string> {};

TEST_P(SampleSceneCli, ItsCaptureJsonFedBackWithSceneReproducesTheRunExactly) {
    const fs::path first = test_dir() / "first";
    const fs::path replay = test_dir() / "replay";
    fs::remove_all(first);
    fs::remove_all(replay);
    const std::string scene = (kScenes / (GetParam() + ".json")).string();
    const RunResult a = run_vkshade(
        {"--scene", scene, "--size", "64x48", "--frames", "2", "--quiet", "--out", first.string()});
    ASSERT_EQ(a.exit_code, 0) << a.err;
    const RunResult b = run_vkshade({"--scene", (first / "capture.json").string(), "--frames", "2",
                                     "--quiet", "--out", replay.string()});
    ASSERT_EQ(b.exit_code, 0) << b.err;
    for (const char* frame : {"frame_0000.png", "frame_0001.png"}) {
        const std::string original = read_file(first / frame);
        EXPECT_FALSE(original.empty()) << frame;
        EXPECT_EQ(original, read_file(replay / frame)) << frame << " differs in the replay";
    }
    const auto scene_of = [](const fs::path& dir) {
        return nlohmann::json::parse(read_file(dir / "capture.json"))["scene"];
    };
    EXPECT_EQ(scene_of(first), scene_of(replay));
}

INSTANTIATE_TEST_SUITE_P(Scenes, SampleSceneCli, ::testing::ValuesIn(kSampleScenes),
                         [](const auto& param_info) { return param_info.param; });

TEST(SceneCli, SaveSceneWritesTheEffectiveSceneAndExitsWithoutAWindow) {
    const fs::path saved = test_dir() / "saved.json";
    fs::remove(saved);
    const RunResult r = run_vkshade({"--scene", (kScenes / "teapot.json").string(), "--shininess",
                                     "7", "--save-scene", saved.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto scene = app::read_scene_file(saved);
    ASSERT_TRUE(scene.has_value()) << scene.error().message;
    EXPECT_EQ(scene->material.shininess, 7.0) << "the flag over the file";
    EXPECT_EQ(scene->mesh.kind, engine::MeshKind::kTeapot) << "the file over the default";
}

TEST(SceneFiles, AMissingObjNamedInASceneFileNamesTheFileTheKeyAndThePath) {
    // The path is read relative to the scene file's folder, and the line says so.
    const fs::path scene = test_dir() / "points_elsewhere.json";
    std::ofstream(scene) << R"({"mesh": {"kind": "obj", "obj_path": "models/nowhere.obj"}})";
    const RunResult r = run_vkshade(
        {"--scene", scene.string(), "--frames", "1", "--out", (test_dir() / "out").string()});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err, "vkshade: error: " + scene.string() +
                         ": mesh.obj_path: " + (test_dir() / "models" / "nowhere.obj").string() +
                         ": cannot open the OBJ file (No such file or directory)\n");
    // Given by --mesh instead, the flag is named.
    const RunResult flag = run_vkshade(
        {"--scene", scene.string(), "--mesh", (test_dir() / "gone.obj").string(), "--frames", "1"});
    EXPECT_EQ(flag.exit_code, 2) << flag.err;
    EXPECT_TRUE(
        flag.err.starts_with("vkshade: error: --mesh: " + (test_dir() / "gone.obj").string()))
        << flag.err;
}

TEST(BigMeshes, AGeneratedMeshOfMillionsOfTrianglesIsAnnouncedInOneLine) {
    // 2 x 2048 x 1024 = 2^22 triangles, the first count announced; --quiet keeps it silent.
    const std::vector<std::string> args{"--mesh",
                                        "sphere",
                                        "--sphere-rings",
                                        "1025",
                                        "--sphere-segments",
                                        "2048",
                                        "--frames",
                                        "1",
                                        "--size",
                                        "32x24",
                                        "--format",
                                        "none",
                                        "--out",
                                        (test_dir() / "big").string()};
    const RunResult r = run_vkshade(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("vkshade: note: 1025 rings x 2048 segments make a sphere of 4194304 "
                         "triangles (96.0 MiB of vertices and indices): making it takes a while\n"),
              std::string::npos)
        << r.err;
    std::vector<std::string> quiet = args;
    quiet.back() = (test_dir() / "big_quiet").string();
    quiet.push_back("--quiet");
    const RunResult q = run_vkshade(quiet);
    EXPECT_EQ(q.exit_code, 0) << q.err;
    EXPECT_EQ(q.err.find("note:"), std::string::npos) << q.err;
}

struct BadFile {
    std::string name;
    std::string text;
    std::string flag;
    std::string mentions;
};

class RefusedFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(RefusedFile, ExitsWithCode2AndOneLineNamingTheFileAndWritesNothing) {
    const BadFile& bad = GetParam();
    const fs::path dir = test_dir();
    const fs::path input = dir / bad.name;
    if (!bad.text.empty()) {
        std::ofstream(input) << bad.text;
    }
    const fs::path out = dir / "out";
    const fs::path saved = dir / "saved.json";
    fs::remove_all(out);
    const RunResult r = run_vkshade({bad.flag, input.string(), "--frames", "1", "--out",
                                     out.string(), "--save-scene", saved.string()});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(std::ranges::count(r.err, '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(input.string() + bad.mentions), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "no output folder for refused input";
    EXPECT_FALSE(fs::exists(saved)) << "no scene file for refused input";
}

INSTANTIATE_TEST_SUITE_P(
    Files, RefusedFile,
    ::testing::Values(
        BadFile{"missing.json", "", "--scene", ": cannot open"},
        BadFile{"typo.json", R"({"camera": {"fov": 30}})", "--scene", ": unknown key 'camera.fov'"},
        BadFile{"type.json", R"({"width": "wide"})", "--scene", ": 'width' must be"},
        BadFile{"points_nowhere.json", R"({"mesh": {"kind": "obj", "obj_path": "nowhere.obj"}})",
                "--scene", ": mesh.obj_path: "},
        BadFile{"missing.obj", "", "--mesh", ": cannot open"},
        BadFile{"bad.obj", "v 0 0 0\nv 1 x 0\nv 0 1 0\nf 1 2 3\n", "--mesh", ":2: "},
        BadFile{"range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", "--mesh",
                ":4: vertex index 7"}),
    [](const auto& param_info) {
        std::string name = param_info.param.name;
        std::ranges::replace(name, '.', '_');
        return name;
    });

}  // namespace
}  // namespace vkshade_test

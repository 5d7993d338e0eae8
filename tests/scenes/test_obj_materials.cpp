// tests/scenes/test_obj_materials.cpp — OBJ materials (issue 17.5): `usemtl` groups drawn with
// their MTL colours (Kd, Ks, Ns), `--materials none`, an explicit flag over the file, a missing
// .mtl as one warning, a bad value as FILE:LINE, and the record in capture.json. Every model and
// library is a file the test writes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/scene_io/mtl_file.h"
#include "app/scene_io/obj_loader.h"
#include "engine/reference/reference_renderer.h"
#include "engine/rendering/shader_interface.h"
#include "engine/scene/mesh.h"
#include "engine/scene/mesh_parts.h"
#include "tests/support/capture_folder.h"
#include "tests/support/child_process.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/obj_render.h"
#include "tests/support/test_dir.h"

namespace vkshade_test {
namespace {

namespace fs = std::filesystem;
using engine::Mesh;
using engine::SceneParams;

// Two unit-high quads side by side in the z = 0 plane, facing the camera: the left one in
// `left`, the right one in `right` ("" for no usemtl before it).
std::string two_quads_obj(const std::string& mtllib, const std::string& left,
                          const std::string& right) {
    std::string text = mtllib.empty() ? "" : "mtllib " + mtllib + "\n";
    text +=
        "v -0.5 -0.25 0\nv 0 -0.25 0\nv 0 0.25 0\nv -0.5 0.25 0\n"
        "v 0 -0.25 0\nv 0.5 -0.25 0\nv 0.5 0.25 0\nv 0 0.25 0\n";
    text += left.empty() ? "" : "usemtl " + left + "\n";
    text += "f 1 2 3 4\n";
    text += right.empty() ? "" : "usemtl " + right + "\n";
    text += "f 5 6 7 8\n";
    return text;
}

constexpr const char* kTwoColours =
    "# a red and a blue\nnewmtl red\nKd 0.9 0.1 0.1\nnewmtl blue\nKd 0.1 0.2 0.9\n";

fs::path folder() {
    return test_dir("obj_materials");
}

fs::path write_file(const std::string& name, const std::string& text) {
    std::ofstream(folder() / name) << text;
    return folder() / name;
}

SceneParams quads_scene(const fs::path& obj) {
    SceneParams params;
    params.mesh.kind = engine::MeshKind::kObj;
    params.mesh.obj_path = obj.string();
    params.width = 96;
    params.height = 72;
    params.light.draw_lamp = false;
    return params;
}

Mesh load_ok(const SceneParams& params) {
    auto mesh = app::load_obj_mesh(params.mesh);
    EXPECT_TRUE(mesh.has_value()) << mesh.error().message;
    return mesh ? std::move(*mesh) : Mesh{};
}

// The centre pixels of the left and the right quad (the fitted quads span x in [-0.5, 0.5]).
glm::vec4 left_of(const engine::ImageRgba32f& image) {
    return average(image, image.width * 3 / 8, image.height / 2);
}
glm::vec4 right_of(const engine::ImageRgba32f& image) {
    return average(image, image.width * 5 / 8, image.height / 2);
}

// --- parsing ---

TEST(MtlFile, KdKsAndNsAreReadKsAsTheMeanOfItsComponents) {
    const auto lib = app::parse_mtl(
        "newmtl a\nKd 0.5 0.25 1\nKs 0.2 0.4 0.9\nNs 64\nmap_Kd a.png\nbump b.png\nKa 1 1 1\n"
        "newmtl grey\nKd 0.5\n\tillum 2\nnewmtl a\nKd 0 0 0\n",
        "m.mtl");
    ASSERT_TRUE(lib.has_value()) << lib.error().message;
    ASSERT_EQ(lib->materials.size(), 2u) << "a repeated name keeps its first block";
    const app::MtlMaterial& a = lib->materials[0];
    EXPECT_EQ(a.name, "a");
    EXPECT_EQ(a.diffuse, glm::dvec3(0.5, 0.25, 1.0));
    ASSERT_TRUE(a.specular.has_value());
    EXPECT_DOUBLE_EQ(*a.specular, 0.5);
    EXPECT_EQ(a.shininess, 64.0);
    EXPECT_EQ(lib->materials[1].diffuse, glm::dvec3(0.5)) << "one value is grey";
    EXPECT_FALSE(lib->materials[1].specular.has_value());
    EXPECT_FALSE(lib->materials[1].shininess.has_value());
    EXPECT_EQ(lib->texture_statements, 2);
}

TEST(MtlFile, ABadValueIsAnErrorNamingFileAndLine) {
    const struct {
        const char* text;
        const char* message;
    } cases[] = {
        {"newmtl a\nKd nan 0 0\n", "m.mtl:2: Kd: must be a finite number, got 'nan'"},
        {"newmtl a\nKd 0.5 -0.1 0\n", "m.mtl:2: Kd: must be in [0, 1], got '-0.1'"},
        {"newmtl a\n\nKs 1.5 1 1\n", "m.mtl:3: Ks: must be in [0, 1], got '1.5'"},
        {"newmtl a\nNs -1\n", "m.mtl:2: Ns: must be in [0, 1e+30], got '-1'"},
        {"newmtl a\nNs inf\n", "m.mtl:2: Ns: must be a finite number, got 'inf'"},
        {"newmtl a\nKd 1 1\n", "m.mtl:2: Kd: expects 1 or 3 numbers (r [g b]), got 2"},
        {"Kd 1 1 1\n", "m.mtl:1: Kd: comes before any newmtl"},
        {"newmtl\n", "m.mtl:1: newmtl: needs a material name"},
    };
    for (const auto& c : cases) {
        const auto lib = app::parse_mtl(c.text, "m.mtl");
        ASSERT_FALSE(lib.has_value()) << c.text;
        EXPECT_EQ(lib.error().message, c.message);
        EXPECT_EQ(lib.error().kind, engine::Error::Kind::kInvalidInput);
    }
}

/// An in-memory library for parse_obj_mesh: every mtllib name reads `text`.
app::MtlSource library(const std::string& text) {
    return [text](const std::string& name) -> engine::Result<app::MtlText> {
        return app::MtlText{name, text};
    };
}

TEST(ObjMaterials, TrianglesAreGroupedByMaterialAndFacesWithoutOneComeFirst) {
    // red, none (before any usemtl... after an unknown name), blue, red again.
    const std::string text =
        "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
        "f 1 2 3\nusemtl red\nf 2 4 3\nusemtl nosuch\nf 1 3 4\n"
        "usemtl blue\nf 1 2 4\nusemtl red\nf 3 2 1\n";
    engine::MeshParams params;
    params.kind = engine::MeshKind::kObj;
    params.fit = false;
    app::ObjMaterialsUsed used;
    const auto mesh =
        app::parse_obj_mesh(text, "m.obj", params, nullptr, nullptr, &used, library(kTwoColours));
    ASSERT_TRUE(mesh.has_value()) << mesh.error().message;
    ASSERT_EQ(mesh->parts.size(), 3u);
    EXPECT_FALSE(mesh->parts[0].has_material) << "before any usemtl, and an unknown name";
    EXPECT_EQ(mesh->parts[0].triangle_count, 2u);
    EXPECT_EQ(mesh->parts[1].material.name, "red");
    EXPECT_EQ(mesh->parts[1].first_triangle, 2u);
    EXPECT_EQ(mesh->parts[1].triangle_count, 2u);
    EXPECT_EQ(mesh->parts[1].material.color, glm::dvec3(0.9, 0.1, 0.1));
    EXPECT_EQ(mesh->parts[2].material.name, "blue");
    EXPECT_EQ(mesh->parts[2].triangle_count, 1u);
    EXPECT_TRUE(used.warnings.empty());
    // red's triangles in file order: 2 4 3, then 3 2 1.
    EXPECT_EQ(mesh->vertices[mesh->indices[6]].position, glm::vec3(1, 0, 0));
    EXPECT_EQ(mesh->vertices[mesh->indices[9]].position, glm::vec3(0, 1, 0));
    // Patch ids differ across parts: the colour edge is masked in comparisons.
    EXPECT_NE(mesh->patch_ids[1], mesh->patch_ids[2]);
}

TEST(ObjMaterials, AnExplicitValueWinsOverTheFileAndNoneDrawsTheSceneValues) {
    engine::PartMaterial m{"shiny", glm::dvec3(0.2, 0.4, 0.6), 0.9, 8.0};
    SceneParams p;
    engine::Surface s = engine::surface_for(p, &m);
    EXPECT_EQ(s.color, glm::dvec3(0.2, 0.4, 0.6));
    EXPECT_EQ(s.material.specular, 0.9);
    EXPECT_EQ(s.material.shininess, 8.0);
    p.mtl.scene_color = true;  // --object-color
    s = engine::surface_for(p, &m);
    EXPECT_EQ(s.color, p.object_color);
    EXPECT_EQ(s.material.specular, 0.9) << "only the flag's own value";
    p.mtl = {};
    p.mtl.scene_shininess = true;  // --shininess
    EXPECT_EQ(engine::surface_for(p, &m).material.shininess, p.material.shininess);
    p.mtl = {};
    p.mtl.mode = engine::MaterialsMode::kNone;
    s = engine::surface_for(p, &m);
    EXPECT_EQ(s.color, p.object_color);
    EXPECT_EQ(s.material, p.material);
}

// --- rendered ---

TEST_F(GpuTest, ATwoMaterialFileShowsBothColoursAsTheReferenceDoes) {
    write_file("two.mtl", kTwoColours);
    const fs::path obj = write_file("two.obj", two_quads_obj("two.mtl", "red", "blue"));
    for (const engine::Shading shading : {engine::Shading::kPhong, engine::Shading::kGouraud}) {
        SceneParams params = quads_scene(obj);
        params.shading = shading;
        const engine::ImageRgba32f image = render_with_loader(params);
        const engine::ReferenceImage expected = engine::render_reference(params, load_ok(params));
        // Float against double on a flat quad: ~1e-7 relative; 1e-5 leaves room (as the cube's
        // reference match).
        expect_images_near(image, expected.color, expected.mask, 1e-5, "two materials");
        const glm::vec4 left = left_of(image);
        const glm::vec4 right = right_of(image);
        EXPECT_GT(left.r, 2.0f * left.b) << "the left quad is red";
        EXPECT_GT(right.b, 2.0f * right.r) << "the right quad is blue";
        // Lit alike (same normal, nearly the same light direction): the colour ratio is Kd's.
        EXPECT_NEAR(left.g / left.r, 0.1 / 0.9, 0.01);
        EXPECT_NEAR(right.g / right.b, 0.2 / 0.9, 0.01);
    }
}

// `count` quads in a grid of 16 columns, quad i in its own material m<i> whose red is i / count.
void write_many_materials(const std::string& name, int count) {
    std::string mtl;
    std::string obj = "mtllib " + name + ".mtl\n";
    for (int i = 0; i < count; ++i) {
        mtl += "newmtl m" + std::to_string(i) + "\nKd " + std::to_string(double(i) / count) +
               " 0.2 0.3\n";
        const double x0 = (i % 16) / 16.0, x1 = x0 + 1.0 / 16.0;
        const double y0 = (i / 16) / 16.0, y1 = y0 + 1.0 / 16.0;
        const auto vertex = [](double x, double y) {
            return "v " + std::to_string(x) + " " + std::to_string(y) + " 0\n";
        };
        obj += vertex(x0, y0) + vertex(x1, y0) + vertex(x1, y1) + vertex(x0, y1);
        obj += "usemtl m" + std::to_string(i) + "\n";
        const int v = 4 * i + 1;
        obj += "f " + std::to_string(v) + " " + std::to_string(v + 1) + " " +
               std::to_string(v + 2) + " " + std::to_string(v + 3) + "\n";
    }
    write_file(name + ".mtl", mtl);
    write_file(name + ".obj", obj);
}

TEST_F(GpuTest, AsManyMaterialsAsTheFrameBlockHoldsAreDrawnAndOneMoreIsRefused) {
    // The frame uniforms hold engine::kMaxMaterials materials, each draw indexes one.
    const int most = static_cast<int>(engine::kMaxMaterials);
    write_many_materials("most", most);
    SceneParams params = quads_scene(folder() / "most.obj");
    params.width = 480;  // about 12 pixels per quad
    params.height = 480;
    const engine::ImageRgba32f image = render_with_loader(params);
    const engine::ReferenceImage expected = engine::render_reference(params, load_ok(params));
    // Flat quads, float against double: 1e-5 as the two-material case.
    expect_images_near(image, expected.color, expected.mask, 1e-5, "256 materials");
    EXPECT_LT(expected.masked_fraction(), 0.5) << "the quads' insides are compared";

    write_many_materials("too_many", most + 1);
    params.mesh.obj_path = (folder() / "too_many.obj").string();
    auto loader = app::make_mesh_loader(params.mesh);
    ASSERT_TRUE(loader.has_value()) << loader.error().message;
    auto renderer =
        engine::OffscreenRenderer::create(context(), engine::ColorFormat::kRgba32f, params.width,
                                          params.height, 1, std::move(*loader));
    ASSERT_TRUE(renderer.has_value()) << renderer.error().message;
    const auto refused = renderer->render_rgba32f(params);
    ASSERT_FALSE(refused.has_value());
    EXPECT_EQ(refused.error().kind, engine::Error::Kind::kInvalidInput);
    EXPECT_NE(refused.error().message.find("257 material parts; at most 256"), std::string::npos)
        << refused.error().message;
    params.mtl.mode = engine::MaterialsMode::kNone;  // the way out the message names
    EXPECT_TRUE(renderer->render_rgba32f(params).has_value());
}

TEST_F(GpuTest, MaterialsNoneDrawsTheWholeModelInTheObjectColour) {
    write_file("two.mtl", kTwoColours);
    SceneParams params =
        quads_scene(write_file("two.obj", two_quads_obj("two.mtl", "red", "blue")));
    params.mtl.mode = engine::MaterialsMode::kNone;
    const SceneParams plain = quads_scene(write_file("plain.obj", two_quads_obj("", "", "")));
    const engine::ImageRgba32f none = render_with_loader(params);
    expect_images_near(none, render_with_loader(plain), {}, 1e-6,
                       "--materials none and the file without materials");
    const glm::vec4 left = left_of(none);
    EXPECT_NEAR(left.g / left.r, 0.5 / 1.0, 0.01) << "coral";
    // An explicit --object-color over a file that gives only Kd: the same single colour.
    SceneParams explicit_color = quads_scene(params.mesh.obj_path);
    explicit_color.mtl.scene_color = true;
    expect_images_near(render_with_loader(explicit_color), none, {}, 1e-6,
                       "--object-color over the file's Kd");
}

TEST_F(GpuTest, KsAndNsChangeTheHighlight) {
    // One quad in each: dull (Ks 0) and shiny (Ks 1, Ns 4, a wide lobe), the scene's specular
    // 0.5 at shininess 32 otherwise. The light and eye sit so the highlight is on the quads.
    write_file("shine.mtl",
               "newmtl dull\nKd 0.5 0.5 0.5\nKs 0 0 0\n"
               "newmtl shiny\nKd 0.5 0.5 0.5\nKs 1 1 1\nNs 4\n"
               "newmtl plain\nKd 0.5 0.5 0.5\n");
    const fs::path obj = write_file("shine.obj", two_quads_obj("shine.mtl", "dull", "shiny"));
    const fs::path plain =
        write_file("plain_grey.obj", two_quads_obj("shine.mtl", "plain", "plain"));
    for (const engine::Shading shading : {engine::Shading::kPhong, engine::Shading::kGouraud}) {
        SceneParams params = quads_scene(obj);
        params.shading = shading;
        params.light.position = {0.0, 0.0, 2.0};
        const engine::ImageRgba32f image = render_with_loader(params);
        const engine::ReferenceImage expected = engine::render_reference(params, load_ok(params));
        // Ns 4 keeps the float error of the lobe small; 1e-4 as the sphere's highlight.
        expect_images_near(image, expected.color, expected.mask, 1e-4, "Ks and Ns per material");
        SceneParams grey = quads_scene(plain);
        grey.shading = shading;
        grey.light.position = params.light.position;
        const engine::ImageRgba32f reference = render_with_loader(grey);
        EXPECT_LT(left_of(image).r, left_of(reference).r - 0.01f) << "Ks 0: no highlight";
        EXPECT_GT(right_of(image).r, right_of(reference).r + 0.01f) << "Ks 1, Ns 4: brighter";
        // An explicit --specular puts the scene's strength back on both.
        SceneParams scene_specular = params;
        scene_specular.mtl.scene_specular = true;
        scene_specular.mtl.scene_shininess = true;
        expect_images_near(render_with_loader(scene_specular), reference, {}, 1e-6,
                           "--specular and --shininess over the file's Ks and Ns");
    }
}

TEST_F(GpuTest, EachMaterialReachesTheFlatLightingVariantBitForBit) {
    // Per-draw colour, Ks and Ns go through the flat varyings of the Phong variant for small
    // meshes (pipelines.h): the same image as the variant that reads the push constants per pixel.
    write_file("flat.mtl",
               "newmtl dull\nKd 0.8 0.3 0.1\nKs 0 0 0\n"
               "newmtl shiny\nKd 0.1 0.4 0.8\nKs 1 1 1\nNs 4\n");
    SceneParams params =
        quads_scene(write_file("flat.obj", two_quads_obj("flat.mtl", "dull", "shiny")));
    params.light.position = {0.0, 0.0, 2.0};
    const engine::ImageRgba32f flat = render_with_loader(params, SIZE_MAX);
    const engine::ImageRgba32f blocks = render_with_loader(params, 0);
    ASSERT_EQ(flat.pixels.size(), blocks.pixels.size());
    ASSERT_FALSE(flat.pixels.empty());
    EXPECT_EQ(std::memcmp(flat.pixels.data(), blocks.pixels.data(),
                          flat.pixels.size() * sizeof(glm::vec4)),
              0);
    EXPECT_GT(left_of(flat).r, left_of(flat).b) << "the dull quad is orange";
    EXPECT_GT(right_of(flat).b, right_of(flat).r) << "the shiny quad is blue";
}

// --- the command line and the record ---

TEST(ObjMaterials, AMissingMtlIsOneWarningAndTheModelDrawsInTheObjectColour) {
    const fs::path dir = vkshade_test::test_dir();
    const fs::path obj = dir / "lost.obj";
    std::ofstream(obj) << two_quads_obj("lost.mtl", "red", "blue");
    const fs::path out = dir / "out";
    const auto r = vkshade_test::run_child(VKSHADE_BINARY,
                                           {"--frames", "1", "--size", "32x24", "--quiet", "--mesh",
                                            obj.string(), "--out", out.string()},
                                           dir / "log");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(std::ranges::count(r.err, '\n'), 1) << "one line: " << r.err;
    EXPECT_NE(r.err.find("warning: " + (dir / "lost.mtl").string()), std::string::npos) << r.err;
    const nlohmann::json materials = read_json(out / "capture.json")["engine"]["obj_materials"];
    ASSERT_EQ(materials["parts"].size(), 1u) << materials.dump();
    EXPECT_EQ(materials["parts"][0]["name"], "");
    EXPECT_EQ(materials["parts"][0]["triangles"], 4);
    EXPECT_EQ(materials["parts"][0]["color"], nlohmann::json::array({1.0, 0.5, 0.31}));
}

TEST(ObjMaterials, AUsemtlWithoutAnyMtllibIsOneWarningNamingTheFileAndLine) {
    const fs::path dir = vkshade_test::test_dir();
    const fs::path obj = dir / "orphan.obj";
    std::ofstream(obj) << two_quads_obj("", "red", "blue");  // usemtl red on line 9
    const fs::path out = dir / "out";
    const auto r = vkshade_test::run_child(VKSHADE_BINARY,
                                           {"--frames", "1", "--size", "32x24", "--quiet", "--mesh",
                                            obj.string(), "--out", out.string()},
                                           dir / "log");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "vkshade: warning: " + obj.string() +
                         ":9: usemtl without any mtllib: the file names no MTL library, so its "
                         "faces are drawn in the object colour\n");
    // With a library named, the same usemtl lines say nothing.
    std::ofstream(dir / "m.mtl") << kTwoColours;
    std::ofstream(obj) << two_quads_obj("m.mtl", "red", "blue");
    const auto named =
        vkshade_test::run_child(VKSHADE_BINARY,
                                {"--frames", "1", "--size", "32x24", "--quiet", "--mesh",
                                 obj.string(), "--out", (dir / "out2").string()},
                                dir / "log2");
    ASSERT_EQ(named.exit_code, 0) << named.err;
    EXPECT_EQ(named.err, "");
}

TEST(ObjMaterials, ABadKdFailsWithFileAndLine) {
    const fs::path dir = vkshade_test::test_dir();
    std::ofstream(dir / "bad.mtl") << "newmtl red\nKd 0.9 nan 0.1\n";
    const fs::path obj = dir / "bad.obj";
    std::ofstream(obj) << two_quads_obj("bad.mtl", "red", "red");
    const auto r = vkshade_test::run_child(VKSHADE_BINARY,
                                           {"--frames", "1", "--size", "32x24", "--quiet", "--mesh",
                                            obj.string(), "--out", (dir / "out").string()},
                                           dir / "log");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find((dir / "bad.mtl").string() + ":2: Kd: must be a finite number"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir / "out" / "capture.json")) << "nothing written";
}

TEST(ObjMaterials, CaptureJsonRecordsTheMaterialsDrawn) {
    const fs::path dir = vkshade_test::test_dir();
    std::ofstream(dir / "two.mtl") << kTwoColours << "newmtl tex\nmap_Kd t.png\n";
    const fs::path obj = dir / "two.obj";
    std::ofstream(obj) << two_quads_obj("two.mtl", "red", "blue");
    const auto r =
        vkshade_test::run_child(VKSHADE_BINARY,
                                {"--frames", "1", "--size", "32x24", "--quiet", "--mesh",
                                 obj.string(), "--shininess", "8", "--out", (dir / "out").string()},
                                dir / "log");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("note: 1 texture statement(s)"), std::string::npos) << r.err;
    const nlohmann::json m = read_json(dir / "out" / "capture.json")["engine"]["obj_materials"];
    EXPECT_EQ(m["materials"], "file");
    EXPECT_EQ(m["libraries"], nlohmann::json::array({(dir / "two.mtl").string()}));
    ASSERT_EQ(m["parts"].size(), 2u) << m.dump();
    EXPECT_EQ(m["parts"][0]["name"], "red");
    EXPECT_EQ(m["parts"][0]["triangles"], 2);
    EXPECT_EQ(m["parts"][0]["color"], nlohmann::json::array({0.9, 0.1, 0.1}));
    EXPECT_EQ(m["parts"][0]["shininess"], 8.0) << "--shininess wins over the file";
    EXPECT_EQ(m["parts"][1]["name"], "blue");
    // The scene file records the flags' choice, so --scene capture.json draws the same.
    EXPECT_EQ(read_json(dir / "out" / "capture.json")["scene"]["mtl"]["scene_shininess"], true);

    const auto none = vkshade_test::run_child(
        VKSHADE_BINARY,
        {"--frames", "1", "--size", "32x24", "--quiet", "--mesh", obj.string(), "--materials",
         "none", "--out", (dir / "none").string()},
        dir / "log2");
    ASSERT_EQ(none.exit_code, 0) << none.err;
    const nlohmann::json n = read_json(dir / "none" / "capture.json")["engine"]["obj_materials"];
    EXPECT_EQ(n["materials"], "none");
    ASSERT_EQ(n["parts"].size(), 1u) << n.dump();
    EXPECT_EQ(n["parts"][0]["triangles"], 4);
}

}  // namespace
}  // namespace vkshade_test

// tests/scenes/test_obj_intent.cpp — OBJ models drawn as their authors meant (issue 17): smoothing
// groups, the 60° crease default, the record of the normals used, two-sided lighting and Z-up
// models. Every model is an OBJ file the test writes.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/scene_io/obj_loader.h"
#include "engine/scene/mesh.h"
#include "tests/support/capture_folder.h"
#include "tests/support/child_process.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/obj_render.h"
#include "tests/support/test_dir.h"

namespace vkshade_test {
namespace {

namespace fs = std::filesystem;
using engine::Mesh;
using engine::MeshParams;
using engine::NormalsMode;

// A unit cube as 8 shared corners and 6 counter-clockwise quads, without normals: `smoothing`
// goes before the faces ("" for none).
std::string cube_obj(const std::string& smoothing = "") {
    return "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
           "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n" +
           smoothing + "f 1 4 3 2\nf 5 6 7 8\nf 1 5 8 4\nf 2 3 7 6\nf 1 2 6 5\nf 4 8 7 3\n";
}

MeshParams obj_params(NormalsMode normals = NormalsMode::kFile) {
    MeshParams p;
    p.kind = engine::MeshKind::kObj;
    p.obj_path = "test.obj";
    p.normals = normals;
    return p;
}

Mesh parse_ok(const std::string& text, const MeshParams& params,
              app::ObjNormalsUsed* used = nullptr) {
    auto mesh = app::parse_obj_mesh(text, "test.obj", params, nullptr, used);
    EXPECT_TRUE(mesh.has_value()) << mesh.error().message;
    return mesh ? std::move(*mesh) : Mesh{};
}

/// Whether two meshes have the same triangles with the same corner positions and normals.
void expect_same_corners(const Mesh& a, const Mesh& b, const std::string& what) {
    ASSERT_EQ(a.indices.size(), b.indices.size()) << what;
    for (size_t i = 0; i < a.indices.size(); ++i) {
        EXPECT_EQ(a.vertices[a.indices[i]].position, b.vertices[b.indices[i]].position) << what;
        EXPECT_EQ(a.vertices[a.indices[i]].normal, b.vertices[b.indices[i]].normal) << what;
    }
}

TEST(ObjIntent, WithoutNormalsOrSmoothingGroupsTheCubeKeepsItsEdgesHardAt60Degrees) {
    app::ObjNormalsUsed used;
    const Mesh by_default = parse_ok(cube_obj(), obj_params(), &used);
    EXPECT_EQ(by_default.vertices.size(), 24u) << "each corner split once per face";
    EXPECT_EQ(app::describe(used), "smooth with angle 60");
    expect_same_corners(by_default, parse_ok(cube_obj(), obj_params(NormalsMode::kFlat)),
                        "the default and --normals flat");
    MeshParams plain = obj_params();
    plain.crease_angle_deg = 180.0;  // the seed's pure average: one welded vertex per corner
    EXPECT_EQ(parse_ok(cube_obj(), plain).vertices.size(), 8u);
}

TEST(ObjIntent, OneSmoothingGroupSharesNormalsWhateverTheAngle) {
    MeshParams plain = obj_params(NormalsMode::kSmooth);
    plain.crease_angle_deg = 180.0;
    app::ObjNormalsUsed used;
    const Mesh grouped = parse_ok(cube_obj("s 1\n"), obj_params(), &used);
    EXPECT_EQ(app::describe(used), "smoothing groups");
    EXPECT_EQ(grouped.vertices.size(), 8u) << "the 90° edges are smoothed: one group";
    expect_same_corners(grouped, parse_ok(cube_obj(), plain), "s 1 and the plain average");
}

TEST(ObjIntent, SmoothingOffOrZeroIsFlatAndGroupsMeetAtHardEdges) {
    const Mesh flat = parse_ok(cube_obj(), obj_params(NormalsMode::kFlat));
    expect_same_corners(parse_ok(cube_obj("s off\n"), obj_params()), flat, "s off");
    expect_same_corners(parse_ok(cube_obj("s 0\n"), obj_params()), flat, "s 0");
    // Faces alternate between two groups; opposite faces share a group but no vertex, so
    // every face keeps its own normals, as if flat.
    const std::string alternating =
        "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
        "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n"
        "s 1\nf 1 4 3 2\nf 5 6 7 8\ns 2\nf 1 5 8 4\nf 2 3 7 6\ns 3\nf 1 2 6 5\nf 4 8 7 3\n";
    expect_same_corners(parse_ok(alternating, obj_params()), flat, "three groups of two faces");
    // Two groups over the cube: the top (+Y) face alone, the rest smooth. The top's corners are
    // +Y; the side faces' corners at the top edge average only the side faces.
    const std::string top_apart =
        "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
        "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n"
        "s 1\nf 1 4 3 2\nf 5 6 7 8\nf 1 5 8 4\nf 2 3 7 6\nf 1 2 6 5\ns 2\nf 4 8 7 3\n";
    const Mesh mesh = parse_ok(top_apart, obj_params());
    for (size_t tri = 0; tri < mesh.triangle_count(); ++tri) {
        for (size_t k = 0; k < 3; ++k) {
            const engine::Vertex& v = mesh.vertices[mesh.indices[3 * tri + k]];
            const bool top = tri >= 10;  // the last quad's two triangles
            if (top) {
                EXPECT_EQ(v.normal, glm::vec3(0, 1, 0));
            } else {
                EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
                EXPECT_LT(v.normal.y, 0.99f) << "not the top's normal";
            }
        }
    }
}

TEST(ObjIntent, WhatTheNormalsWereMadeFromIsReportedWithThePartialCoverage) {
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n";
    app::ObjNormalsUsed used;
    parse_ok(tri + "f 1//1 2//1 3//1\n", obj_params(), &used);
    EXPECT_EQ(app::describe(used), "file");
    parse_ok(tri + "f 1//1 2 3\n", obj_params(), &used);
    EXPECT_EQ(used.corners, 3);
    EXPECT_EQ(used.corners_with_normals, 1);
    EXPECT_EQ(app::describe(used),
              "smooth with angle 60 (the file's normals covered 1 of 3 corners)");
    parse_ok(tri + "s 1\nf 1//1 2 3\n", obj_params(), &used);
    EXPECT_EQ(app::describe(used), "smoothing groups (the file's normals covered 1 of 3 corners)");
    parse_ok(tri + "f 1//1 2//1 3//1\n", obj_params(NormalsMode::kFlat), &used);
    EXPECT_EQ(app::describe(used), "flat (the file's normals covered 3 of 3 corners)");
    MeshParams wide = obj_params(NormalsMode::kSmooth);
    wide.crease_angle_deg = 180.0;
    parse_ok(tri + "f 1 2 3\n", wide, &used);
    EXPECT_EQ(app::describe(used), "smooth with angle 180");
}

TEST(ObjIntent, AMalformedSmoothingGroupIsRefusedNamingTheLine) {
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (const char* bad : {"s\n", "s on\n", "s 1 2\n", "s -1\n", "s 1.5\n", "s 99999999999\n"}) {
        const auto mesh = app::parse_obj_mesh(tri + bad + "f 1 2 3\n", "m.obj", obj_params());
        ASSERT_FALSE(mesh.has_value()) << bad;
        EXPECT_EQ(mesh.error().message,
                  "m.obj:4: a smoothing group is 's off' or 's N' with N a whole number from 0 to "
                  "2147483647");
    }
}

TEST(ObjIntent, UpZTurnsTheModelSoItsZAxisIsUp) {
    MeshParams up_z = obj_params();
    up_z.fit = false;
    up_z.up = engine::UpAxis::kZ;
    const Mesh mesh = parse_ok("v 0 0 0\nv 1 0 0\nv 0 0 2\nf 1 2 3\n", up_z);
    ASSERT_EQ(mesh.vertices.size(), 3u);
    EXPECT_EQ(mesh.vertices[2].position, glm::vec3(0, 2, 0)) << "+Z becomes +Y";
    // The face's normal was -Y in the file (x × z): it turns with the model, to +Z.
    EXPECT_EQ(mesh.vertices[0].normal, glm::vec3(0, 0, 1));
}

/// A cone of `sides` triangles meeting at the tip (vertex 1, at +Y), without a base: `smoothing`
/// goes before the faces.
std::string cone_obj(int sides, const std::string& smoothing = "") {
    std::string text = "v 0 1 0\n";
    for (int i = 0; i < sides; ++i) {
        const double a = 2.0 * 3.14159265358979323846 * i / sides;
        text += "v " + std::to_string(0.5 * std::cos(a)) + " 0 " +
                std::to_string(0.5 * std::sin(a)) + "\n";
    }
    text += smoothing;
    for (int i = 0; i < sides; ++i) {
        text += "f 1 " + std::to_string((i + 1) % sides + 2) + " " + std::to_string(i + 2) + "\n";
    }
    return text;
}

TEST(ObjIntent, ATipSharedByManyFacesGetsTheCreaseNormalsOfTheDirectTest) {
    // 100 faces at the tip: above the direct test's 64, so the tip's corners come from classes of
    // faces; each must be the normalised sum of the face normals within 60° of its own.
    const Mesh mesh = parse_ok(cone_obj(100), obj_params());
    const std::vector<glm::dvec3> faces = engine::face_normals(mesh);
    for (size_t tri = 0; tri < mesh.triangle_count(); ++tri) {
        glm::dvec3 sum(0.0);
        for (const glm::dvec3& other : faces) {
            if (glm::dot(other, faces[tri]) >= std::cos(60.0 * 3.14159265358979323846 / 180.0)) {
                sum += other;
            }
        }
        const glm::vec3 tip = mesh.vertices[mesh.indices[3 * tri]].normal;
        EXPECT_NEAR(glm::distance(glm::dvec3(tip), glm::normalize(sum)), 0.0, 1e-6) << tri;
    }
}

TEST(ObjIntent, AVertexSharedByAHundredThousandFacesCostsNoQuadraticTime) {
    // The crease test compares the faces around a vertex pairwise: at 1e5 faces that was 1e10
    // comparisons. Classes of equal normals, and the plain average beyond 4096 distinct normals,
    // keep it to a sort (timed loosely: ASan and a loaded machine).
    const auto start = std::chrono::steady_clock::now();
    const Mesh cone = parse_ok(cone_obj(100000), obj_params());
    const Mesh grouped = parse_ok(cone_obj(100000, "s 1\n"), obj_params());
    const Mesh flat = parse_ok(cone_obj(100000, "s off\n"), obj_params());
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
              120.0);
    for (const Mesh* mesh : {&cone, &grouped}) {
        const glm::vec3 tip = mesh->vertices[mesh->indices[0]].normal;
        EXPECT_NEAR(tip.y, 1.0f, 1e-5f) << "the plain average of the cone's faces is +Y";
    }
    EXPECT_LT(flat.vertices[flat.indices[0]].normal.y, 0.9f) << "s off: the face's own normal";
}

// --- rendered ---

fs::path write_obj(const std::string& name, const std::string& text) {
    const fs::path dir = test_dir("obj_intent");
    std::ofstream(dir / name) << text;
    return dir / name;
}

engine::SceneParams obj_scene(const fs::path& path) {
    engine::SceneParams params;
    params.mesh = obj_params();
    params.mesh.obj_path = path.string();
    params.width = 96;
    params.height = 72;
    params.light.draw_lamp = false;
    params.transform.rotate_deg = 30.0;  // three faces in view, so edges show
    params.transform.rotate_axis = {1.0, 1.0, 0.0};
    return params;
}

TEST_F(GpuTest, ASharedCornerCubeWithoutNormalsRendersLikeFlatNormals) {
    for (const engine::Shading shading : {engine::Shading::kPhong, engine::Shading::kGouraud}) {
        engine::SceneParams params = obj_scene(write_obj("cube.obj", cube_obj()));
        params.shading = shading;
        engine::SceneParams flat = params;
        flat.mesh.normals = NormalsMode::kFlat;
        expect_images_near(render_with_loader(params), render_with_loader(flat), {}, 0.0,
                           "the default (crease 60) and --normals flat");
        engine::SceneParams blob = params;
        blob.mesh.crease_angle_deg = 180.0;
        expect_images_differ(render_with_loader(params), render_with_loader(blob), 0.05,
                             "crease 60 and the pure average");
    }
}

TEST_F(GpuTest, TheCubeInOneSmoothingGroupRendersSmooth) {
    for (const engine::Shading shading : {engine::Shading::kPhong, engine::Shading::kGouraud}) {
        engine::SceneParams grouped = obj_scene(write_obj("cube_s1.obj", cube_obj("s 1\n")));
        grouped.shading = shading;
        engine::SceneParams smooth = obj_scene(write_obj("cube.obj", cube_obj()));
        smooth.shading = shading;
        smooth.mesh.normals = NormalsMode::kSmooth;
        smooth.mesh.crease_angle_deg = 180.0;
        const engine::ImageRgba32f image = render_with_loader(grouped);
        expect_images_near(image, render_with_loader(smooth), {}, 0.0,
                           "s 1 and --normals smooth --crease-angle 180");
        engine::SceneParams flat = smooth;
        flat.mesh.normals = NormalsMode::kFlat;
        expect_images_differ(image, render_with_loader(flat), 0.05, "one smoothing group and flat");
    }
}

TEST_F(GpuTest, ABackFacingTriangleIsInvisibleByDefaultAndLitWhenTwoSided) {
    // Clockwise seen from the camera on +Z: its front faces away. The same triangle wound
    // counter-clockwise is what two-sided lighting must show: the flipped normal faces the
    // camera and the light.
    const std::string points = "v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0 0.5 0\n";
    const fs::path back = write_obj("back.obj", points + "f 1 3 2\n");
    const fs::path front = write_obj("front.obj", points + "f 1 2 3\n");
    for (const engine::Shading shading : {engine::Shading::kPhong, engine::Shading::kGouraud}) {
        engine::SceneParams params = obj_scene(back);
        params.transform = {};
        params.shading = shading;
        EXPECT_EQ(object_pixels(render_with_loader(params), params), 0u) << "one-sided: culled";
        params.two_sided = true;
        const engine::ImageRgba32f lit = render_with_loader(params);
        EXPECT_GT(object_pixels(lit, params), lit.pixels.size() / 25) << "two-sided: drawn";
        const glm::vec4 centre = average(lit, params.width / 2, params.height / 2);
        EXPECT_GT(centre.r, 0.5f) << "lit by the light in front, not only ambient";
        engine::SceneParams facing = obj_scene(front);
        facing.transform = {};
        facing.shading = shading;
        expect_images_near(lit, render_with_loader(facing), {}, 1e-5,
                           "the back face lit as the counter-clockwise triangle");
    }
}

TEST_F(GpuTest, AZUpModelWithUpZRendersLikeTheYUpModel) {
    // An asymmetric wedge: a Y-up point (X, Y, Z) is (X, -Z, Y) in the Z-up file.
    const std::string faces = "f 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n";
    const fs::path y_up =
        write_obj("wedge_y.obj", "v 0 0 0\nv 1 0 0\nv 0 0.6 0\nv 0.2 0.1 -0.8\n" + faces);
    const fs::path z_up =
        write_obj("wedge_z.obj", "v 0 0 0\nv 1 0 0\nv 0 0 0.6\nv 0.2 0.8 0.1\n" + faces);
    engine::SceneParams y = obj_scene(y_up);
    engine::SceneParams z = obj_scene(z_up);
    z.mesh.up = engine::UpAxis::kZ;
    const engine::ImageRgba32f expected = render_with_loader(y);
    // The wedge covers about 4% of the image; 2% proves it is in view.
    EXPECT_GT(object_pixels(expected, y), expected.pixels.size() / 50) << "in view";
    expect_images_near(render_with_loader(z), expected, {}, 1e-5, "--up z and the Y-up file");
    engine::SceneParams unturned = z;
    unturned.mesh.up = engine::UpAxis::kY;
    expect_images_differ(render_with_loader(unturned), expected, 0.05, "the Z-up file not turned");
}

// --- the record ---

TEST(ObjIntent, CaptureJsonAndVerboseSayWhichNormalsWereUsed) {
    const fs::path dir = vkshade_test::test_dir();
    const fs::path obj = dir / "half.obj";
    std::ofstream(obj) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2 3\n";
    const fs::path out = dir / "out";
    const auto r =
        vkshade_test::run_child(VKSHADE_BINARY,
                                {"--frames", "1", "--size", "32x24", "--quiet", "--verbose",
                                 "--mesh", obj.string(), "--out", out.string()},
                                dir / "log");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("vkshade: " + obj.string() +
                         ": normals: smooth with angle 60 (the file's normals covered 1 of 3 "
                         "corners)"),
              std::string::npos)
        << r.err;
    const nlohmann::json record = read_json(out / "capture.json");
    const nlohmann::json& normals = record["engine"]["obj_normals"];
    EXPECT_EQ(normals["used"], "smooth with angle 60");
    EXPECT_EQ(normals["corners"], 3);
    EXPECT_EQ(normals["corners_with_file_normals"], 1);

    const auto cube = vkshade_test::run_child(
        VKSHADE_BINARY,
        {"--frames", "1", "--size", "32x24", "--quiet", "--out", (dir / "cube").string()},
        dir / "log2");
    ASSERT_EQ(cube.exit_code, 0) << cube.err;
    EXPECT_FALSE(read_json(dir / "cube" / "capture.json")["engine"].contains("obj_normals"))
        << "only OBJ models";
}

}  // namespace
}  // namespace vkshade_test

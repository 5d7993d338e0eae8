// tests/scenes/test_obj_loader.cpp — OBJ files written by the tests: polygons, normals, indices,
// fitting, the errors for malformed lines, and a million-triangle model that loads and renders.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <string>

#include "app/scene_io/obj_loader.h"
#include "engine/scene/crease_normals.h"
#include "tests/support/child_process.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/obj_render.h"
#include "tests/support/test_dir.h"

namespace vkshade_test {
namespace {

namespace fs = std::filesystem;
using engine::Mesh;
using engine::MeshParams;

MeshParams obj_params(engine::NormalsMode normals = engine::NormalsMode::kFile, bool fit = false) {
    MeshParams p;
    p.kind = engine::MeshKind::kObj;
    p.obj_path = "test.obj";
    p.normals = normals;
    p.fit = fit;
    return p;
}

Mesh parse_ok(const std::string& text, const MeshParams& params = obj_params()) {
    auto mesh = app::parse_obj_mesh(text, "test.obj", params);
    EXPECT_TRUE(mesh.has_value()) << mesh.error().message;
    return mesh ? std::move(*mesh) : Mesh{};
}

double total_area(const Mesh& mesh) {
    double area = 0.0;
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        const glm::dvec3 a(mesh.vertices[mesh.indices[3 * t]].position);
        const glm::dvec3 b(mesh.vertices[mesh.indices[3 * t + 1]].position);
        const glm::dvec3 c(mesh.vertices[mesh.indices[3 * t + 2]].position);
        area += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
    return area;
}

// A unit cube as 8 shared corners and 6 counter-clockwise quads, without normals.
const char* const kCubeObj = R"(# cube
v -0.5 -0.5 -0.5
v  0.5 -0.5 -0.5
v  0.5  0.5 -0.5
v -0.5  0.5 -0.5
v -0.5 -0.5  0.5
v  0.5 -0.5  0.5
v  0.5  0.5  0.5
v -0.5  0.5  0.5
f 1 4 3 2
f 5 6 7 8
f 1 5 8 4
f 2 3 7 6
f 1 2 6 5
f 4 8 7 3
)";

TEST(ObjLoader, AQuadBecomesTwoCounterClockwiseTriangles) {
    const Mesh mesh = parse_ok("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    ASSERT_EQ(mesh.triangle_count(), 2u);
    EXPECT_EQ(mesh.vertices.size(), 4u);
    EXPECT_DOUBLE_EQ(total_area(mesh), 1.0);
    for (const engine::Vertex& v : mesh.vertices) {
        EXPECT_EQ(v.normal, glm::vec3(0, 0, 1)) << "CCW seen from +Z: the smooth normal is +Z";
    }
}

TEST(ObjLoader, AnNGonBecomesNMinusTwoTrianglesCoveringItsArea) {
    std::string text;
    constexpr int kSides = 7;
    for (int i = 0; i < kSides; ++i) {
        const double a = 2.0 * std::numbers::pi * i / kSides;
        text += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
    }
    text += "f 1 2 3 4 5 6 7\n";
    const Mesh mesh = parse_ok(text);
    EXPECT_EQ(mesh.triangle_count(), size_t{kSides - 2});
    // The regular heptagon's area, with the 6-decimal vertices: equal to 1e-5.
    const double expected = 0.5 * kSides * std::sin(2.0 * std::numbers::pi / kSides);
    EXPECT_NEAR(total_area(mesh), expected, 1e-5);
}

TEST(ObjLoader, NegativeIndicesCountBackFromTheLatestVertex) {
    const Mesh relative = parse_ok("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 0 0 1\nf -4 -2 -1\n");
    const Mesh absolute = parse_ok("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nv 0 0 1\nf 1 3 4\n");
    ASSERT_EQ(relative.triangle_count(), 2u);
    for (size_t i = 0; i < relative.indices.size(); ++i) {
        EXPECT_EQ(relative.vertices[relative.indices[i]].position,
                  absolute.vertices[absolute.indices[i]].position);
    }
}

TEST(ObjLoader, TheFilesNormalsAreUsedWhenEveryCornerHasOne) {
    // A tilted normal, not the face's geometric +Z, and not unit length: it is normalised.
    const Mesh mesh = parse_ok("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 2 2\nf 1//1 2//1 3//1\n");
    ASSERT_EQ(mesh.vertices.size(), 3u);
    for (const engine::Vertex& v : mesh.vertices) {
        EXPECT_NEAR(v.normal.y, std::sqrt(0.5f), 1e-6f);
        EXPECT_NEAR(v.normal.z, std::sqrt(0.5f), 1e-6f);
    }
    const Mesh smooth = parse_ok("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 2 2\nf 1//1 2//1 3//1\n",
                                 obj_params(engine::NormalsMode::kSmooth));
    EXPECT_EQ(smooth.vertices[0].normal, glm::vec3(0, 0, 1)) << "--normals smooth ignores them";
}

TEST(ObjLoader, CornersWithoutNormalsMakeTheWholeModelSmooth) {
    const Mesh mesh = parse_ok("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 1 0 0\nf 1/1/1 2/1 3\n");
    for (const engine::Vertex& v : mesh.vertices) {
        EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
    }
}

TEST(ObjLoader, MissingNormalsGiveWeldedSmoothNormalsAndFlatOrCreaseKeepEdgesHard) {
    MeshParams plain = obj_params();
    plain.crease_angle_deg = 180.0;  // the pure average (the default, 60, keeps cube edges hard)
    const Mesh smooth = parse_ok(kCubeObj, plain);
    EXPECT_EQ(smooth.vertices.size(), 8u);
    for (const engine::Vertex& v : smooth.vertices) {
        // Unweighted triangle normals around a corner: each face counts once or twice, as the
        // corner is on its quad's split diagonal or not, so n is between (1,1,1)/√3 (cos 1) and
        // (2,2,1)/3 (cos 0.962) in that octant: outward along the corner's diagonal.
        EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
        EXPECT_GT(glm::dot(v.normal, glm::normalize(v.position)), 0.96f);
    }
    MeshParams crease = obj_params(engine::NormalsMode::kSmooth);
    crease.crease_angle_deg = 60.0;  // the cube's faces meet at 90°: every edge stays hard
    for (const Mesh& hard :
         {parse_ok(kCubeObj, crease), parse_ok(kCubeObj, obj_params(engine::NormalsMode::kFlat))}) {
        EXPECT_EQ(hard.vertices.size(), 24u) << "each corner split once per face";
        for (const engine::Vertex& v : hard.vertices) {
            const float largest =
                std::max({std::abs(v.normal.x), std::abs(v.normal.y), std::abs(v.normal.z)});
            EXPECT_EQ(largest, 1.0f) << "an axis normal";
        }
    }
}

/// A regular hexagonal prism (side 1, height 1) with outward faces: its sides meet at exactly
/// 60 degrees, the default crease angle, and the caps meet them at 90.
std::string hex_prism_obj() {
    std::string text;
    for (const double y : {-0.5, 0.5}) {  // vertices 1..6 the bottom ring, 7..12 the top
        for (int k = 0; k < 6; ++k) {
            const double a = k * std::numbers::pi / 3.0;
            char line[96];
            std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", std::cos(a), y, std::sin(a));
            text += line;
        }
    }
    for (int k = 0; k < 6; ++k) {
        const int next = (k + 1) % 6;
        text += "f " + std::to_string(k + 1) + " " + std::to_string(k + 7) + " " +
                std::to_string(next + 7) + " " + std::to_string(next + 1) + "\n";
    }
    return text + "f 1 2 3 4 5 6\nf 12 11 10 9 8 7\n";
}

/// The smallest dot product of a side triangle's corner normal with its face normal.
float least_side_corner_alignment(const Mesh& mesh) {
    float least = 1.0f;
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        const glm::vec3 a = mesh.vertices[mesh.indices[3 * t]].position;
        const glm::vec3 b = mesh.vertices[mesh.indices[3 * t + 1]].position;
        const glm::vec3 c = mesh.vertices[mesh.indices[3 * t + 2]].position;
        const glm::vec3 face = glm::normalize(glm::cross(b - a, c - a));
        if (std::abs(face.y) > 0.5f) {
            continue;  // a cap
        }
        for (size_t corner = 0; corner < 3; ++corner) {
            least =
                std::min(least, glm::dot(mesh.vertices[mesh.indices[3 * t + corner]].normal, face));
        }
    }
    return least;
}

TEST(CreaseNormals, AnglesAtTheCreaseAngleAreCreasesOnEveryEdgeOfAHexagonalPrism) {
    // Rounding puts each 60-degree edge a hair above or below 60: a tie rule that followed it
    // smoothed some sides and not others (streaks). Within 1e-3 degrees of the angle is a crease.
    MeshParams at = obj_params(engine::NormalsMode::kSmooth);
    ASSERT_EQ(at.crease_angle_deg, 60.0) << "the default";
    const Mesh hard = parse_ok(hex_prism_obj(), at);
    EXPECT_EQ(hard.vertices.size(), 36u) << "4 corners per side, 6 per cap: every edge is hard";
    EXPECT_GT(least_side_corner_alignment(hard), 0.9999f) << "each side flat";
    at.crease_angle_deg = 60.0 + 0.9e-3;  // still within the tie band
    EXPECT_EQ(parse_ok(hex_prism_obj(), at).vertices.size(), 36u);

    MeshParams above = obj_params(engine::NormalsMode::kSmooth);
    above.crease_angle_deg = 60.01;
    const Mesh smooth = parse_ok(hex_prism_obj(), above);
    EXPECT_EQ(smooth.vertices.size(), 24u) << "the sides share their rings; the caps stay hard";
    // A side corner's normal is between its two faces' (unweighted triangle normals, each quad
    // counting once or twice at a corner, as for the cube above): 30 to 41 degrees from each.
    const float least = least_side_corner_alignment(smooth);
    EXPECT_LT(least, std::cos(std::numbers::pi / 6.0) + 1e-5) << "the sides are smoothed";
    EXPECT_GT(least, 0.75f);
}

TEST(CreaseNormals, A180DegreeCreaseIsExactlyTheSmoothNormals) {
    Mesh a = engine::make_sphere(6, 9);
    Mesh b = a;
    engine::compute_crease_normals(a, 180.0);
    engine::compute_smooth_normals(b);
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    for (size_t i = 0; i < a.vertices.size(); ++i) {
        EXPECT_EQ(a.vertices[i].normal, b.vertices[i].normal);
    }
}

TEST(CreaseNormals, DegenerateFacesGetAFiniteNormalFromTheirNeighbours) {
    // Triangle 2 is zero-area (collinear); its corners take the first real face's normal.
    Mesh mesh;
    mesh.vertices = {{{0, 0, 0}, {}}, {{1, 0, 0}, {}}, {{0, 1, 0}, {}}, {{2, 0, 0}, {}}};
    mesh.indices = {0, 1, 2, 0, 1, 3};
    engine::compute_crease_normals(mesh, 30.0);
    for (const engine::Vertex& v : mesh.vertices) {
        EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
    }
}

TEST(ObjLoader, AUtf8ByteOrderMarkAtTheStartIsSkipped) {
    // Before, the mark made the first `v` line an unknown statement, and the face that used
    // vertex 3 was then refused as an index out of range.
    const std::string plain = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    const Mesh with_mark = parse_ok("\xEF\xBB\xBF" + plain);
    const Mesh without = parse_ok(plain);
    ASSERT_EQ(with_mark.triangle_count(), 1u);
    ASSERT_EQ(with_mark.vertices.size(), without.vertices.size());
    for (size_t i = 0; i < without.vertices.size(); ++i) {
        EXPECT_EQ(with_mark.vertices[i].position, without.vertices[i].position);
    }
}

TEST(ObjLoader, FittingCentresTheModelAndScalesItsLargestSideToOne) {
    const char* text = "v 10 20 30\nv 14 20 30\nv 10 22 31\nf 1 2 3\n";
    const Mesh fitted = parse_ok(text, obj_params(engine::NormalsMode::kFile, true));
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const engine::Vertex& v : fitted.vertices) {
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    EXPECT_EQ(lo, glm::vec3(-0.5f, -0.25f, -0.125f));
    EXPECT_EQ(hi, glm::vec3(0.5f, 0.25f, 0.125f));
    const Mesh kept = parse_ok(text);
    EXPECT_EQ(kept.vertices[0].position, glm::vec3(10, 20, 30)) << "--no-fit keeps coordinates";
}

struct BadObj {
    std::string text;
    int line;
    std::string mentions;
};

class MalformedObj : public ::testing::TestWithParam<BadObj> {};

TEST_P(MalformedObj, IsRefusedNamingTheFileAndLine) {
    const auto mesh = app::parse_obj_mesh(GetParam().text, "model.obj", obj_params());
    ASSERT_FALSE(mesh.has_value());
    const std::string& message = mesh.error().message;
    EXPECT_EQ(mesh.error().kind, engine::Error::Kind::kInvalidInput);
    EXPECT_EQ(message.rfind("model.obj:" + std::to_string(GetParam().line) + ": ", 0), 0u)
        << message;
    EXPECT_NE(message.find(GetParam().mentions), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

const std::string kTri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

INSTANTIATE_TEST_SUITE_P(
    Lines, MalformedObj,
    ::testing::Values(
        BadObj{"v 0 0 0\nv 1 abc 0\n", 2, "vertex"}, BadObj{"v 0 0\n", 1, "vertex"},
        BadObj{"# nan\nv nan 0 0\n", 2, "finite"}, BadObj{"v 1e39 0 0\n", 1, "finite"},
        BadObj{"v inf 0 0\n", 1, "finite"}, BadObj{"vn 0 1\n", 1, "normal"},
        BadObj{kTri + "f 1 2\n", 4, "at least 3 corners"},
        BadObj{kTri + "f 1 2 4\n", 4, "vertex index 4"}, BadObj{kTri + "f 1 2 0\n", 4, "non-zero"},
        BadObj{kTri + "f -4 -2 -1\n", 4, "vertex index -4"},
        BadObj{kTri + "f 1/1 2/1 3/1\n", 4, "texture coordinate index 1"},
        BadObj{kTri + "f 1//2 2//2 3//2\nvn 0 0 1\n", 4, "normal index 2"},
        BadObj{kTri + "f 1//x 2 3\n", 4, "bad face corner '1//x'"},
        BadObj{kTri + "\n\nf 1/2/3/4 2 3\n", 6, "bad face corner"},
        // A NUL cut the line for tinyobjloader: the line vanished and a later one
        // took the blame. Control bytes are refused where they are, comments too.
        BadObj{kTri + std::string("\0f 1 2 3\n", 8), 4, "a control byte (0x00) at column 1"},
        BadObj{kTri + std::string("f 1 2\0 3\n", 9), 4, "(0x00) at column 6"},
        BadObj{"# exported \x1b[1m\n" + kTri, 1, "(0x1B) at column 12"},
        BadObj{kTri + "f 1 2 3\x7f\n", 4, "(0x7F)"}, BadObj{kTri + "f 1 2\v3\n", 4, "(0x0B)"}));

TEST(ObjLoader, StatementsThatAreNotDrawnAreCountedByKeyword) {
    // usemtl and mtllib are drawn (the materials, tests/scenes/test_obj_materials.cpp).
    const std::string text =
        "mtllib m.mtl\no thing\n" + kTri + "g a\nf 1 2 3\ng b\nfoo 1 2\nusemtl red\ng a\n";
    app::ObjIgnored ignored;
    const auto mesh = app::parse_obj_mesh(text, "m.obj", obj_params(), &ignored);
    ASSERT_TRUE(mesh.has_value()) << mesh.error().message;
    EXPECT_EQ(ignored.statements, 5);
    ASSERT_FALSE(ignored.by_keyword.empty());
    EXPECT_EQ(ignored.by_keyword[0], (std::pair<std::string, int64_t>{"g", 3}));
    EXPECT_EQ(app::describe_ignored("m.obj", ignored),
              "m.obj: ignored 5 statement(s) that vkshade does not draw: g 3, foo 1, o 1");
}

TEST(ObjLoader, AModelKeptAtItsOwnSizeBeyondTheFloatSafeRangeIsRefused) {
    // Finite as float (3e30), but scaled and projected it could overflow on the GPU: refused with
    // the bound (issue 13.1); fitted to the unit box, the same file renders.
    const fs::path dir = vkshade_test::test_dir();
    const fs::path obj = dir / "huge.obj";
    std::ofstream(obj) << "v 0 0 0\nv 3e30 0 0\nv 0 3e30 0\nf 1 2 3\n";
    const fs::path out = dir / "out";
    fs::remove_all(out);
    const auto r = vkshade_test::run_child(VKSHADE_BINARY,
                                           {"--frames", "1", "--size", "32x24", "--no-fit",
                                            "--mesh", obj.string(), "--out", out.string()},
                                           dir / "log");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("vkshade: error: --mesh: the model has a coordinate of magnitude 3e30; "
                         "the largest accepted is 1e9"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(out)) << "refused before anything is written";
    const auto fitted =
        vkshade_test::run_child(VKSHADE_BINARY,
                                {"--frames", "1", "--size", "32x24", "--quiet", "--mesh",
                                 obj.string(), "--out", (dir / "fitted").string()},
                                dir / "log2");
    EXPECT_EQ(fitted.exit_code, 0) << fitted.err;
}

TEST(ObjLoader, VerboseCountsTheStatementsACaptureDidNotDraw) {
    const fs::path dir = vkshade_test::test_dir();
    const fs::path obj = dir / "tagged.obj";
    std::ofstream(obj) << "o tri\ng a\n" << kTri << "f 1 2 3\nwobble 3\n";
    const auto r =
        vkshade_test::run_child(VKSHADE_BINARY,
                                {"--frames", "1", "--size", "32x24", "--quiet", "--verbose",
                                 "--mesh", obj.string(), "--out", (dir / "out").string()},
                                dir / "log");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find(obj.string() + ": ignored 3 statement(s) that vkshade does not draw"),
              std::string::npos)
        << r.err;
    const auto quiet =
        vkshade_test::run_child(VKSHADE_BINARY,
                                {"--frames", "1", "--size", "32x24", "--quiet", "--mesh",
                                 obj.string(), "--out", (dir / "out2").string()},
                                dir / "log2");
    EXPECT_EQ(quiet.err.find("ignored"), std::string::npos) << "only with --verbose";
}

TEST(ObjLoader, AFileWithoutFacesIsRefused) {
    const auto mesh = app::parse_obj_mesh(kTri, "points.obj", obj_params());
    ASSERT_FALSE(mesh.has_value());
    EXPECT_NE(mesh.error().message.find("points.obj: the OBJ file has no faces"), std::string::npos)
        << mesh.error().message;
}

TEST(ObjLoader, AMissingFileIsRefusedNamingIt) {
    MeshParams p = obj_params();
    p.obj_path = "/nonexistent/vkshade/model.obj";
    const auto mesh = app::load_obj_mesh(p);
    ASSERT_FALSE(mesh.has_value());
    EXPECT_EQ(mesh.error().kind, engine::Error::Kind::kInvalidInput);
    EXPECT_NE(mesh.error().message.find("/nonexistent/vkshade/model.obj"), std::string::npos);
    EXPECT_FALSE(app::make_mesh_loader(p).has_value()) << "refused before any rendering";
}

fs::path output_dir() {
    return test_dir("obj_loader");
}

/// A torus of `rings` × `segments` quads (2·rings·segments triangles) as OBJ text on disk.
fs::path write_torus_obj(const fs::path& path, int rings, int segments) {
    std::FILE* f = std::fopen(path.c_str(), "w");
    for (int i = 0; i < rings; ++i) {
        const double u = 2.0 * std::numbers::pi * i / rings;
        for (int j = 0; j < segments; ++j) {
            const double v = 2.0 * std::numbers::pi * j / segments;
            const double r = 1.0 + 0.4 * std::cos(v);
            std::fprintf(f, "v %.6f %.6f %.6f\n", r * std::cos(u), 0.4 * std::sin(v),
                         r * std::sin(u));
        }
    }
    auto at = [&](int i, int j) { return (i % rings) * segments + (j % segments) + 1; };
    for (int i = 0; i < rings; ++i) {
        for (int j = 0; j < segments; ++j) {
            std::fprintf(f, "f %d %d %d %d\n", at(i, j), at(i, j + 1), at(i + 1, j + 1),
                         at(i + 1, j));
        }
    }
    std::fclose(f);
    return path;
}

TEST_F(GpuTest, AnObjModelRendersLikeTheBuiltInMesh) {
    // The cube OBJ with --normals flat is the seed's cube up to its triangulation, which the
    // face-on view below does not show: the front face is uniformly lit except for its highlight.
    const fs::path path = output_dir() / "cube.obj";
    std::ofstream(path) << kCubeObj;
    engine::SceneParams params;
    params.mesh = obj_params(engine::NormalsMode::kFlat, true);
    params.mesh.obj_path = path.string();
    params.width = 80;
    params.height = 60;
    params.light.draw_lamp = false;
    const engine::ImageRgba32f obj = render_with_loader(params);
    engine::SceneParams builtin = params;
    builtin.mesh = {};
    const engine::ImageRgba32f cube = render_float(builtin);
    EXPECT_EQ(engine::count_non_finite(obj), 0u);
    ASSERT_EQ(obj.pixels.size(), cube.pixels.size());
    // Same geometry and normals; only the quads' split diagonals may differ (flat normals make
    // them invisible), so images agree to float rounding.
    expect_images_near(obj, cube, {}, 1e-4, "the OBJ cube and the built-in cube");
}

TEST_F(GpuTest, AMillionTriangleObjLoadsAndRenders) {
    const fs::path path = write_torus_obj(output_dir() / "million.obj", 1000, 500);
    engine::SceneParams params;
    params.mesh = obj_params(engine::NormalsMode::kFile, true);
    params.mesh.obj_path = path.string();
    params.width = 96;
    params.height = 72;
    params.transform.rotate_deg = 70.0;  // the torus lies in XZ: tilt it towards the camera
    params.transform.rotate_axis = {1.0, 0.0, 0.0};
    const auto start = std::chrono::steady_clock::now();
    auto mesh = app::load_obj_mesh(params.mesh);
    const double load_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    ASSERT_TRUE(mesh.has_value()) << mesh.error().message;
    EXPECT_EQ(mesh->triangle_count(), 1'000'000u);
    EXPECT_EQ(mesh->vertices.size(), 500'000u) << "welded: one vertex per grid point";
    RecordProperty("load_ms", std::to_string(load_ms));  // measured, not asserted
    std::printf("million-triangle OBJ load: %.0f ms\n", load_ms);
    const engine::ImageRgba32f image = render_with_loader(params);
    EXPECT_EQ(engine::count_non_finite(image), 0u);
    // The tilted ring covers about 7% of the image; 2% proves it was drawn, not clipped away.
    EXPECT_GT(object_pixels(image, params), image.pixels.size() / 50) << "the torus is in view";
    fs::remove(path);  // 30 MB
}

}  // namespace
}  // namespace vkshade_test

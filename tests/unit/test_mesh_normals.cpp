// tests/unit/test_mesh_normals.cpp — the procedural meshes, welding and smooth vertex normals.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <tuple>
#include <vector>

#include "engine/scene/mesh.h"

namespace engine {
namespace {

/// Float normals are normalised in double and rounded once: a few float ulps from unit length.
constexpr double kUnitTolerance = 1e-6;

double angle_between(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

glm::dvec3 position(const Mesh& mesh, size_t tri, size_t corner) {
    return glm::dvec3(mesh.vertices[mesh.indices[3 * tri + corner]].position);
}

glm::dvec3 normal_at(const Mesh& mesh, uint32_t index) {
    return glm::dvec3(mesh.vertices[index].normal);
}

glm::dvec3 face_cross(const Mesh& mesh, size_t tri) {
    return glm::cross(position(mesh, tri, 1) - position(mesh, tri, 0),
                      position(mesh, tri, 2) - position(mesh, tri, 0));
}

void expect_well_formed(const Mesh& mesh) {
    ASSERT_EQ(mesh.indices.size() % 3, 0u);
    EXPECT_EQ(mesh.patch_ids.size(), mesh.triangle_count());
    for (uint32_t index : mesh.indices) {
        ASSERT_LT(index, mesh.vertices.size());
    }
    for (const Vertex& v : mesh.vertices) {
        const glm::dvec3 n(v.normal);
        ASSERT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
        ASSERT_NEAR(glm::length(n), 1.0, kUnitTolerance);
    }
}

/// The largest angle (radians) between a vertex normal and the analytic normal at its position.
template <typename Analytic>
double max_normal_error(const Mesh& mesh, Analytic analytic) {
    double worst = 0.0;
    for (const Vertex& v : mesh.vertices) {
        const glm::dvec3 p(v.position);
        worst = std::max(worst, angle_between(glm::dvec3(v.normal), analytic(p)));
    }
    return worst;
}

glm::dvec3 sphere_normal(const glm::dvec3& p) {
    return glm::normalize(p);
}

glm::dvec3 torus_normal(const glm::dvec3& p, double major) {
    const double u = std::atan2(p.z, p.x);
    return glm::normalize(p - major * glm::dvec3(std::cos(u), 0.0, std::sin(u)));
}

// ---------------------------------------------------------------------------------------------
// Cube

TEST(Cube, Has36UnsharedVerticesAnd12Triangles) {
    const Mesh cube = make_cube();
    EXPECT_EQ(cube.vertices.size(), 36u);
    EXPECT_EQ(cube.triangle_count(), 12u);
    expect_well_formed(cube);
    std::set<uint32_t> used(cube.indices.begin(), cube.indices.end());
    EXPECT_EQ(used.size(), 36u) << "every face corner must be its own vertex (flat normals)";
}

TEST(Cube, NormalsAreTheFaceAxisAndPositionsLieOnThatFace) {
    const Mesh cube = make_cube();
    std::set<std::tuple<float, float, float>> seen;
    for (size_t tri = 0; tri < cube.triangle_count(); ++tri) {
        const glm::vec3 n = cube.vertices[cube.indices[3 * tri]].normal;
        EXPECT_FLOAT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f) << "axis-aligned";
        EXPECT_FLOAT_EQ(glm::length(n), 1.0f);
        seen.insert({n.x, n.y, n.z});
        for (size_t k = 0; k < 3; ++k) {
            const Vertex& v = cube.vertices[cube.indices[3 * tri + k]];
            EXPECT_EQ(v.normal, n) << "flat: a triangle's corners share its face normal";
            EXPECT_FLOAT_EQ(glm::dot(v.position, n), 0.5f) << "corner lies on the face plane";
            EXPECT_FLOAT_EQ(
                std::max({std::abs(v.position.x), std::abs(v.position.y), std::abs(v.position.z)}),
                0.5f);
        }
    }
    EXPECT_EQ(seen.size(), 6u) << "six distinct face normals";
}

TEST(Cube, WindingIsCounterClockwiseSeenFromOutside) {
    const Mesh cube = make_cube();
    for (size_t tri = 0; tri < cube.triangle_count(); ++tri) {
        const glm::dvec3 c = face_cross(cube, tri);
        const glm::dvec3 n = normal_at(cube, cube.indices[3 * tri]);
        EXPECT_NEAR(glm::length(c), 1.0, 1e-12) << "two triangles of a unit square";
        EXPECT_LT(angle_between(c, n), 1e-9) << "triangle " << tri << " is wound inward";
    }
}

TEST(Cube, EachFaceIsSplitAlongTheMinusMinusToPlusPlusDiagonal) {
    const Mesh cube = make_cube();
    for (uint32_t face = 0; face < 6; ++face) {
        const glm::vec3 n = cube.vertices[cube.indices[6 * face]].normal;
        int axis = 0;
        while (n[axis] == 0.0f) {
            ++axis;
        }
        const int a = axis == 0 ? 1 : 0;
        const int b = axis == 2 ? 1 : 2;
        // The diagonal is the pair of positions both triangles of the face share.
        std::vector<glm::vec3> first;
        for (size_t k = 0; k < 3; ++k) {
            first.push_back(cube.vertices[cube.indices[6 * face + k]].position);
        }
        std::vector<glm::vec3> shared;
        for (size_t k = 3; k < 6; ++k) {
            const glm::vec3 p = cube.vertices[cube.indices[6 * face + k]].position;
            if (std::find(first.begin(), first.end(), p) != first.end()) {
                shared.push_back(p);
            }
        }
        ASSERT_EQ(shared.size(), 2u) << "face " << face << " triangles must share one edge";
        for (const glm::vec3& p : shared) {
            EXPECT_EQ(p[a], p[b]) << "face " << face << ": shared edge is not the (-,-)-(+,+) one";
        }
        EXPECT_NE(shared[0][a], shared[1][a]);
    }
}

TEST(Cube, PatchIdsAreTheFaceIndex) {
    const Mesh cube = make_cube();
    ASSERT_EQ(cube.patch_ids.size(), 12u);
    for (size_t tri = 0; tri < 12; ++tri) {
        EXPECT_EQ(cube.patch_ids[tri], tri / 2);
        EXPECT_EQ(cube.vertices[cube.indices[3 * tri]].normal,
                  cube.vertices[cube.indices[6 * (tri / 2)]].normal)
            << "a patch is one face";
    }
}

TEST(Cube, SideScalesThePositions) {
    const Mesh cube = make_cube(0.2f);
    for (const Vertex& v : cube.vertices) {
        EXPECT_FLOAT_EQ(glm::dot(v.position, v.normal), 0.1f);
    }
}

// ---------------------------------------------------------------------------------------------
// Sphere

TEST(Sphere, VertexCountAfterWeldingIsRingsMinusOneTimesSegmentsPlusTwoPoles) {
    for (const auto& [rings, segments] : {std::pair{2, 3}, {3, 4}, {8, 16}, {32, 64}, {5, 7}}) {
        Mesh sphere = make_sphere(rings, segments);
        const auto expected = static_cast<size_t>((rings - 1) * segments + 2);
        EXPECT_EQ(sphere.vertices.size(), expected) << rings << "x" << segments;
        EXPECT_EQ(sphere.triangle_count(), static_cast<size_t>(2 * (rings - 1) * segments));
        weld_vertices(sphere);
        EXPECT_EQ(sphere.vertices.size(), expected) << "nothing left to weld: seams and poles";
    }
}

TEST(Sphere, WindingIsCounterClockwiseSeenFromOutside) {
    const Mesh sphere = make_sphere(6, 9);
    for (size_t tri = 0; tri < sphere.triangle_count(); ++tri) {
        const glm::dvec3 centroid =
            position(sphere, tri, 0) + position(sphere, tri, 1) + position(sphere, tri, 2);
        EXPECT_GT(glm::dot(face_cross(sphere, tri), centroid), 0.0) << "triangle " << tri;
    }
}

TEST(Sphere, NormalsApproachAnalyticNormalsAsTessellationGrows) {
    for (NormalWeighting w :
         {NormalWeighting::kUnweighted, NormalWeighting::kArea, NormalWeighting::kAngle}) {
        double previous = std::numbers::pi;
        for (int rings : {4, 8, 16, 32, 64}) {
            const Mesh sphere = make_sphere(rings, 2 * rings, 0.5f, w);
            const double error = max_normal_error(sphere, sphere_normal);
            EXPECT_LT(error, previous) << "rings " << rings;
            previous = error;
        }
        // At 64 x 128 the worst vertex is within a fraction of a degree of the true normal.
        EXPECT_LT(previous, 0.5 * std::numbers::pi / 180.0);
    }
}

TEST(Sphere, PolesHaveExactAxisNormals) {
    // The fan around a pole is symmetric, so only rounding in the sines and cosines is left.
    for (int segments : {3, 4, 7}) {
        const Mesh sphere = make_sphere(2, segments);
        EXPECT_LT(angle_between(normal_at(sphere, 0), {0, 1, 0}), 1e-6);
        const auto south = static_cast<uint32_t>(sphere.vertices.size() - 1);
        EXPECT_LT(angle_between(normal_at(sphere, south), {0, -1, 0}), 1e-6);
    }
}

TEST(Sphere, TinyAndHugeSpheresHaveTheSameNormalsAsAUnitSphere) {
    const Mesh unit = make_sphere(12, 24, 1.0f);
    for (float radius : {1e-6f, 1e6f}) {
        const Mesh scaled = make_sphere(12, 24, radius);
        ASSERT_EQ(scaled.vertices.size(), unit.vertices.size());
        for (size_t i = 0; i < unit.vertices.size(); ++i) {
            EXPECT_LT(angle_between(normal_at(scaled, static_cast<uint32_t>(i)),
                                    normal_at(unit, static_cast<uint32_t>(i))),
                      1e-5)
                << "radius " << radius << " vertex " << i;
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Torus and plane

TEST(Torus, NormalsMatchAnalyticNormalsAndWindingIsOutward) {
    constexpr double kMajor = 0.35;
    constexpr double kMinor = 0.15;
    double previous = std::numbers::pi;
    for (int n : {6, 12, 24, 48}) {
        const Mesh torus = make_torus(2 * n, n, 0.35f, 0.15f);
        EXPECT_EQ(torus.vertices.size(), static_cast<size_t>(2 * n * n)) << "seams welded";
        expect_well_formed(torus);
        const double error =
            max_normal_error(torus, [&](const glm::dvec3& p) { return torus_normal(p, kMajor); });
        EXPECT_LT(error, previous) << "n " << n;
        previous = error;
        for (size_t tri = 0; tri < torus.triangle_count(); ++tri) {
            const glm::dvec3 p = position(torus, tri, 0);
            EXPECT_GT(glm::dot(face_cross(torus, tri), torus_normal(p, kMajor)), 0.0);
        }
        for (const Vertex& v : torus.vertices) {
            const glm::dvec3 p(v.position);
            EXPECT_NEAR(glm::length(p - kMajor * glm::normalize(glm::dvec3(p.x, 0.0, p.z))), kMinor,
                        1e-6);
        }
    }
    EXPECT_LT(previous, 1.0 * std::numbers::pi / 180.0);
}

TEST(Plane, NormalsPointUpAndWindingIsCounterClockwiseFromAbove) {
    for (int n : {1, 2, 5}) {
        const Mesh plane = make_plane(n);
        expect_well_formed(plane);
        EXPECT_EQ(plane.vertices.size(), static_cast<size_t>((n + 1) * (n + 1)));
        EXPECT_EQ(plane.triangle_count(), static_cast<size_t>(2 * n * n));
        double area = 0.0;
        for (size_t tri = 0; tri < plane.triangle_count(); ++tri) {
            const glm::dvec3 c = face_cross(plane, tri);
            EXPECT_GT(c.y, 0.0);
            area += 0.5 * glm::length(c);
        }
        EXPECT_NEAR(area, 1.0, 1e-6) << "side 1";
        for (const Vertex& v : plane.vertices) {
            EXPECT_EQ(v.normal, glm::vec3(0.0f, 1.0f, 0.0f));
            EXPECT_EQ(v.position.y, 0.0f);
            EXPECT_LE(std::abs(v.position.x), 0.5f);
            EXPECT_LE(std::abs(v.position.z), 0.5f);
        }
    }
}

TEST(MakeMesh, DispatchesOnKindAndRefusesObjAndBadTessellation) {
    MeshParams params;
    EXPECT_EQ(make_mesh(params).value().vertices.size(), 36u);
    params.kind = MeshKind::kSphere;
    EXPECT_EQ(make_mesh(params).value().vertices.size(), 31u * 64u + 2u);
    params.kind = MeshKind::kTorus;
    EXPECT_EQ(make_mesh(params).value().vertices.size(), 48u * 24u);
    params.kind = MeshKind::kPlane;
    EXPECT_EQ(make_mesh(params).value().vertices.size(), 4u);

    params.kind = MeshKind::kObj;
    params.obj_path = "model.obj";
    const Result<Mesh> obj = make_mesh(params);
    ASSERT_FALSE(obj.has_value());
    EXPECT_EQ(obj.error().kind, Error::Kind::kInvalidInput);
    EXPECT_FALSE(obj.error().message.empty());

    params.kind = MeshKind::kSphere;
    params.sphere_rings = 1;
    ASSERT_FALSE(make_mesh(params).has_value());
    EXPECT_EQ(make_mesh(params).error().kind, Error::Kind::kInvalidInput);
    params.kind = MeshKind::kTorus;
    params.torus_segments = 2;
    ASSERT_FALSE(make_mesh(params).has_value());
}

// ---------------------------------------------------------------------------------------------
// Welding

TEST(WeldVertices, MergesExactDuplicatesAndKeepsTheTriangles) {
    Mesh cube = make_cube();
    const Mesh original = cube;
    weld_vertices(cube);
    EXPECT_EQ(cube.vertices.size(), 8u) << "a cube has eight distinct corners";
    ASSERT_EQ(cube.indices.size(), original.indices.size());
    for (size_t i = 0; i < cube.indices.size(); ++i) {
        EXPECT_EQ(cube.vertices[cube.indices[i]].position,
                  original.vertices[original.indices[i]].position);
    }
    EXPECT_EQ(cube.patch_ids, original.patch_ids);
}

TEST(WeldVertices, TreatsNegativeZeroAsZero) {
    Mesh mesh;
    mesh.vertices = {{{0.0f, 1.0f, 0.0f}, {}}, {{-0.0f, 1.0f, 0.0f}, {}}, {{1.0f, 0.0f, 0.0f}, {}}};
    mesh.indices = {0, 2, 1};
    weld_vertices(mesh);
    EXPECT_EQ(mesh.vertices.size(), 2u);
}

TEST(WeldVertices, EpsilonMergesNearPositionsAcrossCellBoundariesOnly) {
    // A power-of-two epsilon puts a quantisation cell boundary exactly at x = 1.
    constexpr float kEps = 1.0f / 1024.0f;
    Mesh mesh;
    mesh.vertices = {
        {{0.0f, 0.0f, 0.0f}, {}},         // 0
        {{0.0009f, -0.0005f, 0.0f}, {}},  // 1: within eps of 0 -> merged
        {{0.0015f, 0.0f, 0.0f}, {}},      // 2: beyond eps of 0 -> kept
        {{0.99999f, 0.0f, 0.0f}, {}},     // 3: just below the cell boundary at x = 1...
        {{1.00001f, 0.0f, 0.0f}, {}},     // 4: ...merges with 3 across it
    };
    mesh.indices = {0, 1, 2, 2, 3, 4};
    Mesh exact = mesh;
    weld_vertices(exact);
    EXPECT_EQ(exact.vertices.size(), 5u) << "exact welding keeps distinct positions";
    weld_vertices(mesh, kEps);
    EXPECT_EQ(mesh.indices[0], mesh.indices[1]);
    EXPECT_NE(mesh.indices[0], mesh.indices[2]);
    EXPECT_EQ(mesh.indices[4], mesh.indices[5]) << "neighbours across a cell boundary merge";
    for (size_t i = 0; i < mesh.indices.size(); ++i) {
        const glm::vec3 p = exact.vertices[exact.indices[i]].position;
        const glm::vec3 q = mesh.vertices[mesh.indices[i]].position;
        EXPECT_LE(std::abs(p.x - q.x), kEps);
        EXPECT_LE(std::abs(p.y - q.y), kEps);
    }
}

TEST(WeldVertices, SplitSphereWeldsBackToTheIndexedSphere) {
    // Unindex the sphere (one vertex per corner, like an OBJ without shared indices), then weld.
    const Mesh sphere = make_sphere(10, 20);
    Mesh soup;
    for (uint32_t index : sphere.indices) {
        soup.indices.push_back(static_cast<uint32_t>(soup.vertices.size()));
        soup.vertices.push_back({sphere.vertices[index].position, {0.0f, 0.0f, 0.0f}});
    }
    soup.patch_ids = sphere.patch_ids;
    weld_vertices(soup);
    EXPECT_EQ(soup.vertices.size(), sphere.vertices.size());
    compute_smooth_normals(soup);
    EXPECT_LT(max_normal_error(soup, sphere_normal),
              max_normal_error(sphere, sphere_normal) + 1e-6);
}

// ---------------------------------------------------------------------------------------------
// Smooth normals: degenerate and cancelling cases

TEST(SmoothNormals, ZeroAreaFacesContributeNothing) {
    for (float radius : {0.5f, 1e-6f}) {
        const Mesh sphere = make_sphere(8, 16, radius);
        for (NormalWeighting w :
             {NormalWeighting::kUnweighted, NormalWeighting::kArea, NormalWeighting::kAngle}) {
            Mesh mesh = sphere;
            compute_smooth_normals(mesh, w);
            const Mesh before = mesh;
            // A repeated corner, a single-point triangle, and a collinear triple (the new vertex
            // is the float midpoint of two sphere vertices, so it rounds slightly off the line).
            const uint32_t a = mesh.indices[30];
            const uint32_t b = mesh.indices[31];
            const glm::vec3 mid = 0.5f * (mesh.vertices[a].position + mesh.vertices[b].position);
            const auto m = static_cast<uint32_t>(mesh.vertices.size());
            mesh.vertices.push_back({mid, {}});
            mesh.indices.insert(mesh.indices.end(), {a, b, a, a, a, a, a, m, b});
            compute_smooth_normals(mesh, w);
            for (size_t i = 0; i < before.vertices.size(); ++i) {
                EXPECT_EQ(mesh.vertices[i].normal, before.vertices[i].normal)
                    << "radius " << radius << " vertex " << i;
            }
            EXPECT_EQ(mesh.vertices[m].normal, glm::vec3(0.0f, 0.0f, 1.0f))
                << "only degenerate faces touch the midpoint";
        }
    }
}

TEST(SmoothNormals, TwoSidedSheetGetsTheFirstFaceNormalNotNaN) {
    Mesh sheet;
    // Two coincident triangles in the XZ plane with opposite winding; the first faces +Y.
    sheet.vertices = {{{0, 0, 0}, {}}, {{0, 0, 1}, {}}, {{1, 0, 0}, {}},
                      {{0, 0, 0}, {}}, {{1, 0, 0}, {}}, {{0, 0, 1}, {}}};
    sheet.indices = {0, 1, 2, 3, 4, 5};
    sheet.patch_ids = {0, 0};
    weld_vertices(sheet);
    ASSERT_EQ(sheet.vertices.size(), 3u);
    for (NormalWeighting w :
         {NormalWeighting::kUnweighted, NormalWeighting::kArea, NormalWeighting::kAngle}) {
        compute_smooth_normals(sheet, w);
        expect_well_formed(sheet);
        for (const Vertex& v : sheet.vertices) {
            EXPECT_EQ(v.normal, glm::vec3(0.0f, 1.0f, 0.0f));
        }
    }
}

TEST(SmoothNormals, AllDegenerateFacesAndUnusedVerticesGivePlusZ) {
    Mesh mesh;
    mesh.vertices = {{{0, 0, 0}, {1, 0, 0}},
                     {{1, 1, 1}, {1, 0, 0}},
                     {{2, 2, 2}, {1, 0, 0}},
                     {{5, 5, 5}, {1, 0, 0}}};  // unused
    mesh.indices = {0, 1, 2, 1, 1, 2};
    compute_smooth_normals(mesh);
    for (const Vertex& v : mesh.vertices) {
        EXPECT_EQ(v.normal, glm::vec3(0.0f, 0.0f, 1.0f));
    }
}

TEST(SmoothNormals, WeightingsDifferOnAnIrregularFan) {
    // Three faces around the origin with normals +Z, +Y, +X; areas (as |cross|) 2, 3, 1; corner
    // angles at the origin 90°, 90°, 45°.
    Mesh fan;
    fan.vertices = {{{0, 0, 0}, {}}, {{2, 0, 0}, {}}, {{0, 1, 0}, {}},
                    {{0, 0, 1}, {}}, {{3, 0, 0}, {}}, {{0, 1, 1}, {}}};
    fan.indices = {0, 1, 2, 0, 3, 4, 0, 2, 5};
    auto centre_normal = [&](NormalWeighting w) {
        Mesh mesh = fan;
        compute_smooth_normals(mesh, w);
        return normal_at(mesh, 0);
    };
    const glm::dvec3 unweighted = centre_normal(NormalWeighting::kUnweighted);
    const glm::dvec3 area = centre_normal(NormalWeighting::kArea);
    const glm::dvec3 angle = centre_normal(NormalWeighting::kAngle);
    EXPECT_LT(angle_between(unweighted, {1, 1, 1}), 1e-6);
    EXPECT_LT(angle_between(area, {1, 3, 2}), 1e-6);
    EXPECT_LT(angle_between(angle, {1, 2, 2}), 1e-6);
    EXPECT_GT(angle_between(unweighted, area), 0.1);
    EXPECT_GT(angle_between(unweighted, angle), 0.1);
    EXPECT_GT(angle_between(area, angle), 0.1);
}

TEST(SmoothNormals, AngleWeightingIsExactAtAnUnevenlySplitCubeCorner) {
    // A box corner at the origin: the +Z face is split into two triangles that both touch the
    // corner (45° each), the +Y and +X faces contribute one 90° triangle each.
    Mesh corner;
    corner.vertices = {
        {{0, 0, 0}, {}}, {{1, 0, 0}, {}}, {{1, 1, 0}, {}}, {{0, 1, 0}, {}}, {{0, 0, 1}, {}}};
    corner.indices = {0, 1, 2, 0, 2, 3, 0, 4, 1, 0, 3, 4};
    const glm::dvec3 exact = glm::normalize(glm::dvec3(1, 1, 1));
    Mesh angle = corner;
    compute_smooth_normals(angle, NormalWeighting::kAngle);
    EXPECT_LT(angle_between(normal_at(angle, 0), exact), 1e-7);
    for (NormalWeighting w : {NormalWeighting::kUnweighted, NormalWeighting::kArea}) {
        Mesh biased = corner;
        compute_smooth_normals(biased, w);
        EXPECT_GT(angle_between(normal_at(biased, 0), exact), 0.15) << "split face counts twice";
    }
}

TEST(SmoothNormals, EveryGeneratorGivesFiniteUnitNormalsAtEveryTessellation) {
    for (NormalWeighting w :
         {NormalWeighting::kUnweighted, NormalWeighting::kArea, NormalWeighting::kAngle}) {
        for (int rings : {2, 3, 4, 7, 33}) {
            for (int segments : {3, 4, 5, 16, 65}) {
                for (float scale : {1e-6f, 0.5f, 1e6f}) {
                    SCOPED_TRACE(testing::Message() << rings << "x" << segments << " @" << scale);
                    expect_well_formed(make_sphere(rings, segments, scale, w));
                    if (rings >= 3) {
                        expect_well_formed(make_torus(rings, segments, scale, 0.4f * scale, w));
                    }
                }
            }
        }
    }
    for (int n : {1, 2, 9}) {
        expect_well_formed(make_plane(n));
    }
    expect_well_formed(make_cube());
    // A self-intersecting torus (tube wider than the hole) still gives unit normals.
    expect_well_formed(make_torus(3, 3, 0.1f, 0.5f));
}

}  // namespace
}  // namespace engine

// tests/unit/test_mesh_normals.cpp — welding and smooth vertex normals (the procedural meshes:
// tests/unit/test_mesh_generators.cpp).
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/scene/mesh.h"
#include "tests/support/mesh_checks.h"

namespace engine {
namespace {

using mesh_checks::angle_between;
using mesh_checks::expect_well_formed;
using mesh_checks::max_normal_error;
using mesh_checks::normal_at;
using mesh_checks::sphere_normal;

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

// tests/unit/test_mesh_generators.cpp — the procedural meshes: cube, sphere, torus, plane and
// make_mesh's dispatch (welding and smooth normals: tests/unit/test_mesh_normals.cpp).
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "engine/scene/mesh.h"
#include "engine/scene/mesh_size.h"
#include "tests/support/mesh_checks.h"

namespace engine {
namespace {

using mesh_checks::angle_between;
using mesh_checks::expect_well_formed;
using mesh_checks::face_cross;
using mesh_checks::max_normal_error;
using mesh_checks::normal_at;
using mesh_checks::position;
using mesh_checks::sphere_normal;
using mesh_checks::torus_normal;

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

// The size the budget check reads before a mesh is made is the size make_mesh() makes: exact
// triangles everywhere, exact vertices for the sphere and torus, an upper bound for the teapot
// (its patches share welded edges).
TEST(MeshSize, TheEstimateIsWhatMakeMeshMakes) {
    for (const auto& [kind, a, b] :
         std::vector<std::tuple<MeshKind, int, int>>{{MeshKind::kSphere, 2, 3},
                                                     {MeshKind::kSphere, 7, 12},
                                                     {MeshKind::kTorus, 3, 3},
                                                     {MeshKind::kTorus, 9, 5},
                                                     {MeshKind::kTeapot, 1, 0},
                                                     {MeshKind::kTeapot, 6, 0}}) {
        MeshParams p;
        p.kind = kind;
        p.sphere_rings = p.torus_rings = p.teapot_segments = a;
        p.sphere_segments = p.torus_segments = b;
        const auto size = generated_mesh_size(p);
        ASSERT_TRUE(size.has_value());
        const auto mesh = make_mesh(p);
        ASSERT_TRUE(mesh.has_value());
        EXPECT_EQ(size->triangles, mesh->triangle_count()) << a << " " << b;
        if (kind == MeshKind::kTeapot) {
            EXPECT_GE(size->vertices, mesh->vertices.size()) << a;
        } else {
            EXPECT_EQ(size->vertices, mesh->vertices.size()) << a << " " << b;
        }
        EXPECT_EQ(size->device_bytes(), size->vertices * 24 + size->triangles * 12);
    }
    MeshParams teapot;
    teapot.kind = MeshKind::kTeapot;
    teapot.teapot_segments = 1024;
    EXPECT_EQ(generated_mesh_size(teapot)->triangles, 67108864u) << "known without making it";
    EXPECT_FALSE(generated_mesh_size(MeshParams{}).has_value()) << "the cube needs no estimate";
}

// The budget: the device's largest heap first, then the host memory available while the mesh is
// made; each refusal names the size parameter and both sizes.
TEST(MeshSize, AMeshBeyondTheDeviceHeapOrTheHostMemoryIsRefusedNamingItsParameter) {
    MeshParams teapot;
    teapot.kind = MeshKind::kTeapot;
    teapot.teapot_segments = 1024;  // 2^26 triangles, 1537.5 MiB on the device
    constexpr uint64_t kGiB = uint64_t{1} << 30;
    EXPECT_TRUE(check_mesh_budget(teapot, {2 * kGiB, 16 * kGiB}).has_value());
    const auto device = check_mesh_budget(teapot, {kGiB, 16 * kGiB});
    ASSERT_FALSE(device.has_value());
    EXPECT_EQ(device.error().param, Param::kTeapotSegments);
    EXPECT_EQ(device.error().detail,
              "1024 segments a patch side make a teapot of 67108864 triangles, about 1537.5 MiB "
              "of vertices and indices: more than the device's largest heap (1024.0 MiB)");
    const auto host = check_mesh_budget(teapot, {2 * kGiB, 8 * kGiB});
    ASSERT_FALSE(host.has_value());
    EXPECT_EQ(host.error().detail,
              "1024 segments a patch side make a teapot of 67108864 triangles, up to 12800.0 MiB "
              "of host memory while it is made: more than the 8192.0 MiB available");
    MeshParams torus;
    torus.kind = MeshKind::kTorus;
    torus.torus_rings = torus.torus_segments = 4096;
    const auto small_host = check_mesh_budget(torus, {2 * kGiB, kGiB});
    ASSERT_FALSE(small_host.has_value());
    EXPECT_EQ(small_host.error().param, Param::kTorusRings);
    EXPECT_TRUE(check_mesh_budget(MeshParams{}, {0, 0}).has_value()) << "the cube: no budget";
    EXPECT_GT(host_available_bytes(), 0u);
}

}  // namespace
}  // namespace engine

// tests/unit/test_mesh_order.cpp — the GPU order of a mesh: the same triangles, fewer vertex
// shader runs, the smallest index type.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <tuple>
#include <vector>

#include "engine/scene/mesh.h"
#include "engine/scene/mesh_order.h"

namespace {

using Corner = std::tuple<float, float, float, float, float, float>;
using Triangle = std::array<Corner, 3>;

Corner corner(const engine::Vertex& v) {
    return {v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y, v.normal.z};
}

/// Every triangle as its three corners (position and normal), rotated so the smallest comes
/// first (the winding is kept), sorted: equal lists are the same triangles facing the same way.
template <typename Index>
std::vector<Triangle> triangles(const std::vector<engine::Vertex>& vertices,
                                const std::vector<Index>& indices) {
    std::vector<Triangle> out;
    for (size_t i = 0; i + 2 < indices.size(); i += 3) {
        Triangle t{corner(vertices[indices[i]]), corner(vertices[indices[i + 1]]),
                   corner(vertices[indices[i + 2]])};
        std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
        out.push_back(t);
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<uint32_t> widened(const engine::GpuMeshData& d) {
    return d.indices16.empty() ? d.indices32
                               : std::vector<uint32_t>(d.indices16.begin(), d.indices16.end());
}

TEST(MeshOrder, KeepsEveryTriangleAndItsWinding) {
    for (const engine::Mesh& mesh :
         {engine::make_sphere(40, 80), engine::make_torus(48, 24, 0.35f, 0.15f),
          engine::make_cube()}) {
        const engine::GpuMeshData gpu = engine::order_for_gpu(mesh);
        EXPECT_EQ(triangles(gpu.vertices, widened(gpu)), triangles(mesh.vertices, mesh.indices));
        EXPECT_LE(gpu.vertices.size(), mesh.vertices.size());
    }
}

// The sphere lists its triangles ring by ring: each vertex comes back a whole ring later, out of
// any small vertex cache, so it is shaded about twice (ACMR, vertex shader runs per triangle,
// about 1.0; 0.5 is once per vertex). Reordered, it is shaded about 1.5 times.
TEST(MeshOrder, ShadesAHeavySpheresVerticesAQuarterLessOften) {
    const engine::Mesh sphere = engine::make_sphere(255, 510);
    const engine::GpuMeshData gpu = engine::order_for_gpu(sphere);
    const double before =
        engine::average_cache_miss_ratio(sphere.indices, sphere.vertices.size(), 32);
    const double after = engine::average_cache_miss_ratio(widened(gpu), gpu.vertices.size(), 32);
    std::printf("sphere 255x510: ACMR (32-entry FIFO) %.3f ring by ring, %.3f reordered\n", before,
                after);
    EXPECT_GT(before, 0.95);
    EXPECT_LT(after, 0.8);
}

TEST(MeshOrder, UsesSixteenBitIndicesWhenTheVerticesFit) {
    const engine::GpuMeshData small = engine::order_for_gpu(engine::make_sphere(100, 200));
    EXPECT_FALSE(small.indices16.empty());
    EXPECT_TRUE(small.indices32.empty());
    const engine::GpuMeshData large = engine::order_for_gpu(engine::make_sphere(200, 400));
    EXPECT_TRUE(large.indices16.empty()) << "79,602 vertices need 32-bit indices";
    EXPECT_EQ(large.index_count(), size_t{200 * 400 * 2 - 2 * 400} * 3);
}

}  // namespace

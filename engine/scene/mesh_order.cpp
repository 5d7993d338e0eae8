// engine/scene/mesh_order.cpp — the GPU order of a mesh (engine/scene/mesh_order.h).
#include "engine/scene/mesh_order.h"

#include <meshoptimizer.h>

#include <limits>

namespace engine {
namespace {

/// mesh.parts, or one part over the whole mesh.
std::vector<MeshPart> parts_or_whole(const Mesh& mesh) {
    if (!mesh.parts.empty()) {
        return mesh.parts;
    }
    MeshPart whole;
    whole.triangle_count = static_cast<uint32_t>(mesh.triangle_count());
    return {whole};
}

}  // namespace

GpuMeshData order_for_gpu(const Mesh& mesh) {
    GpuMeshData out;
    std::vector<uint32_t> indices = mesh.indices;
    std::vector<Vertex> vertices = mesh.vertices;
    if (mesh.triangle_count() >= kKeepOrderBelow) {
        // Per part: a part is one draw, so its triangles stay in its range (a mesh without parts
        // is one range, ordered as before parts existed).
        for (const MeshPart& part : parts_or_whole(mesh)) {
            const size_t first = 3 * size_t{part.first_triangle};
            const size_t count = 3 * size_t{part.triangle_count};
            meshopt_optimizeVertexCache(indices.data() + first, mesh.indices.data() + first, count,
                                        mesh.vertices.size());
        }
        // Renumbers the vertices in first-use order and drops unused ones: fetches become
        // sequential and the index range compact.
        const size_t used =
            meshopt_optimizeVertexFetch(vertices.data(), indices.data(), indices.size(),
                                        mesh.vertices.data(), mesh.vertices.size(), sizeof(Vertex));
        vertices.resize(used);
    }
    if (vertices.size() <= std::numeric_limits<uint16_t>::max()) {
        out.indices16.assign(indices.begin(), indices.end());
    } else {
        out.indices32 = std::move(indices);
    }
    out.vertices = std::move(vertices);
    return out;
}

double average_cache_miss_ratio(const std::vector<uint32_t>& indices, size_t vertex_count,
                                unsigned cache_size) {
    const meshopt_VertexCacheStatistics stats =
        meshopt_analyzeVertexCache(indices.data(), indices.size(), vertex_count, cache_size, 0, 0);
    return double(stats.acmr);
}

}  // namespace engine

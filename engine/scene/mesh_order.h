// engine/scene/mesh_order.h — a mesh's triangles and vertices in the order the GPU draws them
// fastest, and the smallest index type that holds them.
//
// Generated and loaded meshes list triangles in the order they were made (the sphere ring by
// ring: a vertex is used again a whole ring of 2·rings vertices later, after it has left any
// post-transform vertex cache, so most vertices are shaded twice). GpuMeshData reorders the
// triangles for the vertex cache (meshoptimizer's meshopt_optimizeVertexCache), renumbers the
// vertices in first-use order (meshopt_optimizeVertexFetch) and uses 16-bit indices when the
// vertices fit. The triangles are the same, so are the images: only the order changes, and the
// CPU Mesh (with its patch ids, which the reference and the image comparison use) is untouched.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/scene/mesh.h"

namespace engine {

/// What a mesh's GPU buffers hold.
struct GpuMeshData {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices32;  ///< used when the vertices do not fit 16-bit indices
    std::vector<uint16_t> indices16;  ///< used when they do
    size_t index_count() const { return indices16.empty() ? indices32.size() : indices16.size(); }
};

/// `mesh` reordered for the GPU (see above). Meshes of at most `kKeepOrderBelow` triangles keep
/// their order (nothing to gain).
GpuMeshData order_for_gpu(const Mesh& mesh);
inline constexpr size_t kKeepOrderBelow = 256;

/// Average vertex shader invocations per triangle of `indices` with a FIFO cache of
/// `cache_size` vertices (meshopt_analyzeVertexCache's ACMR), for the bench's account.
double average_cache_miss_ratio(const std::vector<uint32_t>& indices, size_t vertex_count,
                                unsigned cache_size);

}  // namespace engine

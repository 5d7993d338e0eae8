// engine/scene/mesh_size.h — how big a generated mesh will be, known from its parameters before
// it is made, so a tessellation too large for the device is refused without minutes of work.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "engine/core/error.h"
#include "engine/scene/scene_params.h"

namespace engine {

/// The triangles and vertices make_mesh() will produce (vertices before the teapot's weld, so
/// an upper bound there).
struct MeshSize {
    uint64_t triangles = 0;
    uint64_t vertices = 0;
    /// The vertex and index buffers it needs on the device (32-bit indices: an upper bound).
    uint64_t device_bytes() const;
    /// An upper bound on the host memory at the peak of making it (the vectors, the weld's
    /// table, the normals in double and the GPU order are alive together).
    uint64_t host_peak_bytes() const;
};

/// The size of the sphere, torus or teapot `params` describe; nullopt for the other kinds (the
/// cube and plane are tiny, an OBJ's size is its file's).
std::optional<MeshSize> generated_mesh_size(const MeshParams& params);

/// The parameter that sets a generated mesh's size (kSphereRings, kTorusRings,
/// kTeapotSegments), named by the error that refuses it.
Param mesh_size_param(MeshKind kind);

/// The memory a generated mesh may take: the device's largest heap, and the host memory
/// available (MemAvailable; unknown is no limit).
struct MeshBudget {
    uint64_t device_heap_bytes = 0;
    uint64_t host_available_bytes = 0;
};

/// The host's MemAvailable from /proc/meminfo, or UINT64_MAX where it cannot be read.
uint64_t host_available_bytes();

/// A generated mesh beyond `budget`, on the device or on the host, is bad input naming its size
/// parameter (mesh_size_param) and both sizes; any other mesh passes.
Result<void> check_mesh_budget(const MeshParams& params, const MeshBudget& budget);

/// "1024 rings x 1024 segments make a sphere of 2095104 triangles": the mesh, for messages.
std::string describe_mesh_size(const MeshParams& params, const MeshSize& size);

}  // namespace engine

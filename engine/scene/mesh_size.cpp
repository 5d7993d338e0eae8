// engine/scene/mesh_size.cpp — the generators' triangle and vertex counts, as closed forms.
#include "engine/scene/mesh_size.h"

#include <fstream>
#include <limits>

#include "engine/scene/mesh.h"

namespace engine {

uint64_t MeshSize::device_bytes() const {
    return vertices * sizeof(Vertex) + triangles * 3 * sizeof(uint32_t);
}

uint64_t MeshSize::host_peak_bytes() const {
    // Per triangle: its 3 indices and id, half a vertex with its double-precision normal sums,
    // the weld's hash entry, the reordered copy for the GPU and the vectors' growth slack; on a
    // CPU driver (lavapipe) the device buffers are host memory too.
    constexpr uint64_t kPeakBytesPerTriangle = 200;
    return triangles * kPeakBytesPerTriangle;
}

uint64_t host_available_bytes() {
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    uint64_t kib = 0;
    std::string unit;
    while (meminfo >> key >> kib >> unit) {
        if (key == "MemAvailable:") {
            return kib * 1024;
        }
    }
    return std::numeric_limits<uint64_t>::max();
}

Result<void> check_mesh_budget(const MeshParams& params, const MeshBudget& budget) {
    const std::optional<MeshSize> size = generated_mesh_size(params);
    if (!size) {
        return {};
    }
    const Param param = mesh_size_param(params.kind);
    if (size->device_bytes() > budget.device_heap_bytes) {
        return fail_input(param, describe_mesh_size(params, *size) + ", about " +
                                     mebibytes(size->device_bytes()) +
                                     " of vertices and indices: more than the device's largest "
                                     "heap (" +
                                     mebibytes(budget.device_heap_bytes) + ")");
    }
    if (size->host_peak_bytes() > budget.host_available_bytes) {
        return fail_input(param, describe_mesh_size(params, *size) + ", up to " +
                                     mebibytes(size->host_peak_bytes()) +
                                     " of host memory while it is made: more than the " +
                                     mebibytes(budget.host_available_bytes) + " available");
    }
    return {};
}

std::optional<MeshSize> generated_mesh_size(const MeshParams& params) {
    const auto u = [](int value) { return static_cast<uint64_t>(value < 0 ? 0 : value); };
    switch (params.kind) {
        case MeshKind::kSphere: {
            // Two poles and rings − 1 circles; a fan at each pole, quads between the circles.
            const uint64_t rings = u(params.sphere_rings), segments = u(params.sphere_segments);
            const uint64_t circles = rings > 0 ? rings - 1 : 0;
            return MeshSize{2 * segments * circles, segments * circles + 2};
        }
        case MeshKind::kTorus: {
            const uint64_t rings = u(params.torus_rings), segments = u(params.torus_segments);
            return MeshSize{2 * rings * segments, rings * segments};
        }
        case MeshKind::kTeapot: {
            constexpr uint64_t kPatches = 32;  // Newell's teapot
            const uint64_t n = u(params.teapot_segments);
            return MeshSize{kPatches * 2 * n * n, kPatches * (n + 1) * (n + 1)};
        }
        default:
            return std::nullopt;
    }
}

Param mesh_size_param(MeshKind kind) {
    switch (kind) {
        case MeshKind::kSphere:
            return Param::kSphereRings;
        case MeshKind::kTorus:
            return Param::kTorusRings;
        case MeshKind::kTeapot:
            return Param::kTeapotSegments;
        default:
            return Param::kNone;
    }
}

std::string describe_mesh_size(const MeshParams& params, const MeshSize& size) {
    const std::string triangles = std::to_string(size.triangles) + " triangles";
    const auto grid = [&](int rings, int segments, const char* what) {
        return std::to_string(rings) + " rings x " + std::to_string(segments) + " segments make " +
               what + " of " + triangles;
    };
    switch (params.kind) {
        case MeshKind::kSphere:
            return grid(params.sphere_rings, params.sphere_segments, "a sphere");
        case MeshKind::kTorus:
            return grid(params.torus_rings, params.torus_segments, "a torus");
        case MeshKind::kTeapot:
            return std::to_string(params.teapot_segments) +
                   " segments a patch side make a teapot of " + triangles;
        default:
            return "a mesh of " + triangles;
    }
}

}  // namespace engine

// tests/fuzz/fuzz_obj_loader.cpp — libFuzzer harness for OBJ text (app::parse_obj_mesh).
//
// The first byte picks the normals mode, fitting, the crease angle and the up axis, the rest is
// the file. Any text must give a
// mesh whose indices are in range and whose positions and normals are finite, or a one-line error
// naming the file: no crash, no sanitizer report, no exception escaping, no hang.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "app/scene_io/obj_loader.h"

namespace {

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool mesh_is_sound(const engine::Mesh& mesh) {
    if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) {
        return false;
    }
    for (const uint32_t i : mesh.indices) {
        if (i >= mesh.vertices.size()) {
            return false;
        }
    }
    for (const engine::Vertex& v : mesh.vertices) {
        if (!finite(v.position) || !finite(v.normal)) {
            return false;
        }
    }
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0) {
        return 0;
    }
    engine::MeshParams params;
    params.kind = engine::MeshKind::kObj;
    params.obj_path = "fuzz.obj";
    constexpr engine::NormalsMode kModes[] = {
        engine::NormalsMode::kFile, engine::NormalsMode::kSmooth, engine::NormalsMode::kFlat};
    params.normals = kModes[data[0] % 3];
    params.fit = (data[0] & 4) == 0;
    params.crease_angle_deg = (data[0] & 8) != 0 ? 30.0 : ((data[0] & 32) != 0 ? 60.0 : 180.0);
    params.up = (data[0] & 16) != 0 ? engine::UpAxis::kZ : engine::UpAxis::kY;
    const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
    const auto mesh = app::parse_obj_mesh(text, "fuzz.obj", params);
    if (mesh && !mesh_is_sound(*mesh)) {
        __builtin_trap();
    }
    if (!mesh && (mesh.error().message.find('\n') != std::string::npos ||
                  !mesh.error().message.starts_with("fuzz.obj"))) {
        std::fprintf(stderr, "bad error message: [%s]\n", mesh.error().message.c_str());
        __builtin_trap();  // errors are one line and name the file
    }
    return 0;
}

// tests/fuzz/fuzz_obj_loader.cpp — libFuzzer harness for OBJ text (app::parse_obj_mesh).
//
// The first byte picks the normals mode, fitting, the crease angle and the up axis, the rest is
// the file. With bit 64 set, the text after the first NUL byte is the MTL library every `mtllib`
// names, handed over in memory (no file is opened), so the MTL parser and the grouping by
// material are reached too. Any text must give a mesh whose indices are in range, whose positions
// and normals are finite and whose parts cover its triangles in order, or a one-line error naming
// the file: no crash, no sanitizer report, no exception escaping, no hang.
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
    size_t next = 0;  // parts are contiguous, in order, and cover every triangle
    for (const engine::MeshPart& part : mesh.parts) {
        if (part.first_triangle != next || part.triangle_count == 0) {
            return false;
        }
        next += part.triangle_count;
    }
    return mesh.parts.empty() || next == mesh.triangle_count();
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
    std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
    std::string_view mtl_text;
    const bool with_mtl = (data[0] & 64) != 0 && text.find('\0') != std::string_view::npos;
    if (with_mtl) {
        mtl_text = text.substr(text.find('\0') + 1);
        text = text.substr(0, text.find('\0'));
    }
    const app::MtlSource mtl = [&](const std::string&) -> engine::Result<app::MtlText> {
        return app::MtlText{"fuzz.mtl", std::string(mtl_text)};
    };
    const auto mesh = app::parse_obj_mesh(text, "fuzz.obj", params, nullptr, nullptr, nullptr,
                                          with_mtl ? mtl : app::MtlSource{});
    if (mesh && !mesh_is_sound(*mesh)) {
        __builtin_trap();
    }
    if (!mesh && (mesh.error().message.find('\n') != std::string::npos ||
                  !(mesh.error().message.starts_with("fuzz.obj") ||
                    mesh.error().message.starts_with("fuzz.mtl")))) {
        std::fprintf(stderr, "bad error message: [%s]\n", mesh.error().message.c_str());
        __builtin_trap();  // errors are one line and name the file
    }
    return 0;
}

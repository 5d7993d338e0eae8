// app/scene_io/obj_loader.cpp — tinyobjloader parsing (after app/scene_io/obj_lines.cpp checked
// every line), normals and fitting of OBJ models.
#include "app/scene_io/obj_loader.h"

#include <tiny_obj_loader.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "app/scene_io/input_file.h"
#include "app/scene_io/obj_lines.h"
#include "engine/scene/crease_normals.h"

namespace app {
namespace {

using engine::Error;
using engine::Mesh;
using engine::MeshParams;
using engine::Result;

// Limits against hostile files, each checked before the memory or time it guards is spent.
// The file is read whole: 1 GiB is several times the largest scanned models people render.
constexpr size_t kMaxObjBytes = size_t{1} << 30;
glm::vec3 attrib_vec3(const std::vector<tinyobj::real_t>& values, int index) {
    const auto i = 3 * static_cast<size_t>(index);
    return {values[i], values[i + 1], values[i + 2]};
}

bool corners_in_range(const tinyobj::attrib_t& attrib,
                      const std::vector<tinyobj::index_t>& corners) {
    const auto vertices = static_cast<int64_t>(attrib.vertices.size() / 3);
    const auto normals = static_cast<int64_t>(attrib.normals.size() / 3);
    return std::ranges::all_of(corners, [&](const tinyobj::index_t& c) {
        return c.vertex_index >= 0 && c.vertex_index < vertices && c.normal_index < normals;
    });
}

/// Whether every corner names a normal and none of those normals is zero.
bool has_usable_normals(const tinyobj::attrib_t& attrib,
                        const std::vector<tinyobj::index_t>& corners) {
    return std::ranges::all_of(corners, [&](const tinyobj::index_t& c) {
        return c.normal_index >= 0 &&
               attrib_vec3(attrib.normals, c.normal_index) != glm::vec3(0.0f);
    });
}

/// One vertex per distinct (position, file normal) pair the corners use.
Mesh mesh_with_file_normals(const tinyobj::attrib_t& attrib,
                            const std::vector<tinyobj::index_t>& corners) {
    Mesh mesh;
    std::unordered_map<uint64_t, uint32_t> seen;
    seen.reserve(corners.size());
    for (const tinyobj::index_t& c : corners) {
        const uint64_t key = (uint64_t(uint32_t(c.vertex_index)) << 32) | uint32_t(c.normal_index);
        const auto [it, inserted] = seen.try_emplace(key, uint32_t(mesh.vertices.size()));
        if (inserted) {
            const glm::vec3 n = attrib_vec3(attrib.normals, c.normal_index);
            mesh.vertices.push_back({attrib_vec3(attrib.vertices, c.vertex_index),
                                     glm::vec3(glm::normalize(glm::dvec3(n)))});
        }
        mesh.indices.push_back(it->second);
    }
    // File normals may be discontinuous anywhere: every triangle is its own patch.
    mesh.patch_ids.resize(mesh.triangle_count());
    for (uint32_t tri = 0; tri < mesh.patch_ids.size(); ++tri) {
        mesh.patch_ids[tri] = tri;
    }
    return mesh;
}

/// Positions only (the vertices the faces use), welded, with computed normals.
Mesh mesh_with_computed_normals(const tinyobj::attrib_t& attrib,
                                const std::vector<tinyobj::index_t>& corners, double crease_deg) {
    Mesh mesh;
    std::vector<int64_t> remap(attrib.vertices.size() / 3, -1);
    for (const tinyobj::index_t& c : corners) {
        int64_t& slot = remap[static_cast<size_t>(c.vertex_index)];
        if (slot < 0) {
            slot = static_cast<int64_t>(mesh.vertices.size());
            mesh.vertices.push_back({attrib_vec3(attrib.vertices, c.vertex_index), {}});
        }
        mesh.indices.push_back(static_cast<uint32_t>(slot));
    }
    mesh.patch_ids.assign(mesh.triangle_count(), 0);
    engine::weld_vertices(mesh);
    engine::compute_crease_normals(mesh, crease_deg);  // 180: plain smooth normals
    return mesh;
}

/// Centres the bounding box at the origin and scales its largest side to 1. Uniform scaling
/// leaves unit normals unchanged.
void fit_to_unit_box(Mesh& mesh) {
    glm::dvec3 lo(std::numeric_limits<double>::max());
    glm::dvec3 hi(std::numeric_limits<double>::lowest());
    for (const engine::Vertex& v : mesh.vertices) {
        lo = glm::min(lo, glm::dvec3(v.position));
        hi = glm::max(hi, glm::dvec3(v.position));
    }
    const glm::dvec3 centre = 0.5 * lo + 0.5 * hi;  // halves first: lo + hi may overflow
    const glm::dvec3 extent = hi - lo;
    const double largest = std::max({extent.x, extent.y, extent.z});
    const double scale = largest > 0.0 && std::isfinite(largest) ? 1.0 / largest : 1.0;
    for (engine::Vertex& v : mesh.vertices) {
        v.position = glm::vec3((glm::dvec3(v.position) - centre) * scale);
    }
}

/// The whole file in one read: through a stringstream a 30 MB model took half a second longer.
/// Devices and folders are refused and the size is checked before reading
/// (app/scene_io/input_file.h).
Result<std::string> read_text(const std::string& path) {
    return read_input_file(path, kMaxObjBytes, "OBJ file");
}

}  // namespace

Result<Mesh> parse_obj_mesh(std::string_view text, const std::string& name,
                            const MeshParams& params, ObjIgnored* ignored) {
    if (auto checked = check_obj_text(text, name, ignored); !checked) {
        return std::unexpected(checked.error());
    }
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    // Materials are not used: an empty material text keeps tinyobjloader from opening .mtl files.
    if (!reader.ParseFromString(std::string(text), "", config)) {
        // tinyobjloader's messages end in a newline and may hold several: the user gets the first
        // line (a fuzzer finding: "l" statements reach tinyobjloader unchecked).
        const std::string& why = reader.Error();
        return engine::invalid_input(name + ": " + why.substr(0, why.find_first_of("\r\n")));
    }
    std::vector<tinyobj::index_t> corners;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        corners.insert(corners.end(), shape.mesh.indices.begin(), shape.mesh.indices.end());
    }
    if (corners.empty() || corners.size() % 3 != 0) {
        return engine::invalid_input(name + ": the OBJ file has no faces ('f' lines)");
    }
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    // The line checks above should make this impossible; if tinyobjloader ever reads a line
    // differently, an index out of range is still an error, not a read past the arrays.
    if (!corners_in_range(attrib, corners)) {
        return engine::invalid_input(name + ": a face index is out of range");
    }
    Mesh mesh;
    if (params.normals == engine::NormalsMode::kFile && has_usable_normals(attrib, corners)) {
        mesh = mesh_with_file_normals(attrib, corners);
    } else {
        const bool flat = params.normals == engine::NormalsMode::kFlat;
        mesh = mesh_with_computed_normals(attrib, corners, flat ? 0.0 : params.crease_angle_deg);
    }
    if (params.fit) {
        fit_to_unit_box(mesh);
    }
    return mesh;
}

Result<Mesh> load_obj_mesh(const MeshParams& params) {
    return load_obj_model(params, nullptr);
}

Result<Mesh> load_obj_model(const MeshParams& params, ObjIgnored* ignored) {
    auto text = read_text(params.obj_path);
    if (!text) {
        return std::unexpected(text.error());
    }
    return parse_obj_mesh(*text, params.obj_path, params, ignored);
}

Result<engine::MeshLoader> make_mesh_loader(const MeshParams& mesh, std::FILE* verbose) {
    auto preloaded = std::make_shared<std::optional<Mesh>>();
    if (mesh.kind == engine::MeshKind::kObj) {
        ObjIgnored ignored;
        auto loaded = load_obj_model(mesh, &ignored);
        if (!loaded) {
            return std::unexpected(loaded.error());
        }
        if (verbose != nullptr && ignored.statements > 0) {
            std::fprintf(verbose, "vkshade: %s\n",
                         describe_ignored(mesh.obj_path, ignored).c_str());
        }
        preloaded->emplace(std::move(*loaded));
    }
    const MeshParams first = mesh;
    return engine::MeshLoader([preloaded, first](const MeshParams& params) -> Result<Mesh> {
        if (preloaded->has_value() && params == first) {
            Mesh mesh_now = std::move(**preloaded);
            preloaded->reset();
            return mesh_now;
        }
        return load_obj_mesh(params);
    });
}

}  // namespace app

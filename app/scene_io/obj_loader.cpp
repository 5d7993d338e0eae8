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
#include <istream>
#include <limits>
#include <memory>
#include <optional>
#include <streambuf>
#include <unordered_map>
#include <utility>
#include <vector>

#include "app/common/sha256.h"
#include "app/scene_io/input_file.h"
#include "app/scene_io/mtl_reader.h"
#include "app/scene_io/obj_lines.h"
#include "engine/scene/crease_normals.h"
#include "engine/scene/mesh_parts.h"

namespace app {
namespace {

using engine::Error;
using engine::Mesh;
using engine::MeshParams;
using engine::Result;

/// A read-only stream buffer over text in memory, so tinyobjloader reads it without a copy.
class TextBuffer : public std::streambuf {
  public:
    explicit TextBuffer(std::string_view text) {
        // streambuf's get area is char*, but nothing here writes through it (no putback area).
        char* begin = const_cast<char*>(text.data());
        setg(begin, begin, begin + text.size());
    }
};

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

/// How many corners name a normal that is not zero.
int64_t corners_with_normals(const tinyobj::attrib_t& attrib,
                             const std::vector<tinyobj::index_t>& corners) {
    return std::ranges::count_if(corners, [&](const tinyobj::index_t& c) {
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
    mesh.indices.reserve(corners.size());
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

/// Positions only (the vertices the faces use), welded, without normals yet.
Mesh welded_positions(const tinyobj::attrib_t& attrib,
                      const std::vector<tinyobj::index_t>& corners) {
    Mesh mesh;
    std::vector<int64_t> remap(attrib.vertices.size() / 3, -1);
    mesh.vertices.reserve(remap.size());
    mesh.indices.reserve(corners.size());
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
    return mesh;
}

/// Turns a Z-up model so that its +Z is +Y: a rotation by -90° about X, (x, y, z) -> (x, z, -y),
/// exact in float, so normals computed before or after it agree.
void turn_z_up(Mesh& mesh) {
    for (engine::Vertex& v : mesh.vertices) {
        v.position = {v.position.x, v.position.z, -v.position.y};
        v.normal = {v.normal.x, v.normal.z, -v.normal.y};
    }
}

/// The normals `params` asks for, given what the file holds.
ObjNormalsUsed choose_normals(const MeshParams& params, int64_t corners, int64_t with_normals,
                              int64_t smoothing_statements) {
    ObjNormalsUsed used;
    used.corners = corners;
    used.corners_with_normals = with_normals;
    used.crease_angle_deg = params.crease_angle_deg;
    if (params.normals == engine::NormalsMode::kFlat) {
        used.source = ObjNormalsUsed::Source::kFlat;
    } else if (params.normals == engine::NormalsMode::kSmooth) {
        used.source = ObjNormalsUsed::Source::kSmooth;
    } else if (with_normals == corners) {
        used.source = ObjNormalsUsed::Source::kFile;
    } else if (smoothing_statements > 0) {
        used.source = ObjNormalsUsed::Source::kSmoothingGroups;
    } else {
        used.source = ObjNormalsUsed::Source::kSmooth;
    }
    return used;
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

std::string describe(const ObjNormalsUsed& used) {
    std::string text;
    switch (used.source) {
        case ObjNormalsUsed::Source::kFile:
            return "file";
        case ObjNormalsUsed::Source::kSmoothingGroups:
            text = "smoothing groups";
            break;
        case ObjNormalsUsed::Source::kSmooth:
            text = "smooth with angle " + engine::format_number(used.crease_angle_deg);
            break;
        case ObjNormalsUsed::Source::kFlat:
            text = "flat";
            break;
    }
    if (used.corners_with_normals > 0) {
        text += " (the file's normals covered " + std::to_string(used.corners_with_normals) +
                " of " + std::to_string(used.corners) + " corners)";
    }
    return text;
}

namespace {

/// tinyobjloader's reading of `text` into `attrib` and `shapes`, triangulated; `mtllib`
/// statements go to `reader` (nullptr: no MTL library is read).
Result<void> read_obj(std::string_view text, const std::string& name, tinyobj::attrib_t& attrib,
                      std::vector<tinyobj::shape_t>& shapes, MtlReader* reader) {
    std::vector<tinyobj::material_t> materials;
    std::string warning;
    std::string why;
    // Read in place: ObjReader::ParseFromString copies the text into a stringbuf, and the caller's
    // copy for it was a second one (2 x 30 MB for a 1M-triangle model). MTL libraries are read
    // only through `reader` (without one, tinyobjloader opens no file: the fuzzer stays in memory).
    TextBuffer buffer(text);
    std::istream stream(&buffer);
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warning, &why, &stream, reader,
                          /*triangulate=*/true, /*default_vcols_fallback=*/false)) {
        // tinyobjloader's messages end in a newline and may hold several: the user gets the first
        // line (a fuzzer finding: "l" statements reach tinyobjloader unchecked).
        return engine::invalid_input(name + ": " + why.substr(0, why.find_first_of("\r\n")));
    }
    if (reader != nullptr && reader->error()) {
        return std::unexpected(*reader->error());
    }
    return {};
}

/// Puts every shape's faces into the first: most files are one shape, whose arrays are then used
/// as they are, not copied.
void merge_shapes(std::vector<tinyobj::shape_t>& shapes) {
    if (shapes.size() <= 1) {
        return;
    }
    size_t total = 0;
    for (const tinyobj::shape_t& shape : shapes) {
        total += shape.mesh.indices.size();
    }
    shapes[0].mesh.indices.reserve(total);
    shapes[0].mesh.smoothing_group_ids.reserve(total / 3);
    for (size_t s = 1; s < shapes.size(); ++s) {
        const tinyobj::mesh_t& more = shapes[s].mesh;
        shapes[0].mesh.indices.insert(shapes[0].mesh.indices.end(), more.indices.begin(),
                                      more.indices.end());
        shapes[0].mesh.smoothing_group_ids.insert(shapes[0].mesh.smoothing_group_ids.end(),
                                                  more.smoothing_group_ids.begin(),
                                                  more.smoothing_group_ids.end());
        shapes[0].mesh.material_ids.insert(shapes[0].mesh.material_ids.end(),
                                           more.material_ids.begin(), more.material_ids.end());
        shapes[s] = {};
    }
}

/// The vertex normals `source` asks for, unless they came with the file (`groups`: one
/// smoothing group per triangle).
Result<void> compute_normals(Mesh& mesh, ObjNormalsUsed::Source source,
                             const std::vector<uint32_t>& groups, const MeshParams& params,
                             const std::string& name) {
    if (source == ObjNormalsUsed::Source::kFile) {
        return {};
    }
    if (source == ObjNormalsUsed::Source::kSmoothingGroups) {
        if (groups.size() != mesh.triangle_count()) {
            return engine::invalid_input(name + ": the smoothing groups do not match the faces");
        }
        engine::compute_group_normals(mesh, groups);
    } else {
        const bool flat = source == ObjNormalsUsed::Source::kFlat;
        // 180: the plain average of compute_smooth_normals.
        engine::compute_crease_normals(mesh, flat ? 0.0 : params.crease_angle_deg);
    }
    return {};
}

/// One mesh part per material of `reader` (last, so the normals and the fit are those of the
/// file's order); `material_ids` holds one per triangle.
Result<void> apply_materials(Mesh& mesh, const std::vector<int>& material_ids,
                             const MtlReader& reader, const std::string& name) {
    if (reader.materials().empty()) {
        return {};
    }
    if (material_ids.size() != mesh.triangle_count()) {
        return engine::invalid_input(name + ": the materials do not match the faces");
    }
    engine::group_triangles_by_material(mesh, material_ids, reader.materials());
    return {};
}

/// The mesh of the merged shape in tinyobjloader's arrays, with its normals (`used` says which);
/// `material_ids` gets one per triangle. The arrays are released once the mesh is made.
Result<Mesh> mesh_with_normals(tinyobj::attrib_t& attrib, std::vector<tinyobj::shape_t>& shapes,
                               const MeshParams& params, int64_t smoothing_statements,
                               const std::string& name, ObjNormalsUsed& used,
                               std::vector<int>& material_ids) {
    static const std::vector<tinyobj::index_t> kNoCorners;
    const std::vector<tinyobj::index_t>& corners =
        shapes.empty() ? kNoCorners : shapes[0].mesh.indices;
    // One smoothing group per triangle: tinyobjloader gives each triangle of a polygon the
    // polygon's group.
    std::vector<uint32_t> groups;
    if (!shapes.empty()) {
        groups = std::move(shapes[0].mesh.smoothing_group_ids);
        material_ids = std::move(shapes[0].mesh.material_ids);  // one per triangle, as the groups
    }
    if (corners.empty() || corners.size() % 3 != 0) {
        return engine::invalid_input(name + ": the OBJ file has no faces ('f' lines)");
    }
    // The line checks above should make this impossible; if tinyobjloader ever reads a line
    // differently, an index out of range is still an error, not a read past the arrays.
    if (!corners_in_range(attrib, corners)) {
        return engine::invalid_input(name + ": a face index is out of range");
    }
    used = choose_normals(params, static_cast<int64_t>(corners.size()),
                          corners_with_normals(attrib, corners), smoothing_statements);
    Mesh mesh = used.source == ObjNormalsUsed::Source::kFile
                    ? mesh_with_file_normals(attrib, corners)
                    : welded_positions(attrib, corners);
    // tinyobjloader's arrays (36 MB of corners for 1M triangles) are not needed for the normals.
    shapes = {};
    attrib = {};
    if (auto normals = compute_normals(mesh, used.source, groups, params, name); !normals) {
        return std::unexpected(normals.error());
    }
    return mesh;
}

/// parse_obj_mesh; `owned`, when given, holds `text` and is released once tinyobjloader has read
/// it, so a 30 MB file is not kept through the normals.
Result<Mesh> parse_obj_text(std::string_view text, std::string* owned, const std::string& name,
                            const MeshParams& params, ObjIgnored* ignored,
                            ObjNormalsUsed* normals_used, ObjMaterialsUsed* materials_used,
                            const MtlSource& mtl) {
    // A UTF-8 byte order mark (editors on Windows write one) is not part of the first statement.
    if (text.starts_with("\xEF\xBB\xBF")) {
        text.remove_prefix(3);
    }
    int64_t smoothing_statements = 0;
    size_t orphan_usemtl = 0;
    if (auto checked = check_obj_text(text, name, ignored, &smoothing_statements, &orphan_usemtl);
        !checked) {
        return std::unexpected(checked.error());
    }
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    ObjMaterialsUsed materials_read;
    if (orphan_usemtl != 0) {
        materials_read.warnings.push_back(
            name + ":" + std::to_string(orphan_usemtl) +
            ": usemtl without any mtllib: the file names no MTL library, so its faces are drawn "
            "in the object colour");
    }
    MtlReader reader(mtl, materials_read);
    if (auto read = read_obj(text, name, attrib, shapes, mtl ? &reader : nullptr); !read) {
        return std::unexpected(read.error());
    }
    if (owned != nullptr) {
        std::string().swap(*owned);  // `text` is not read again
    }
    merge_shapes(shapes);
    ObjNormalsUsed used;
    std::vector<int> material_ids;
    Result<Mesh> mesh =
        mesh_with_normals(attrib, shapes, params, smoothing_statements, name, used, material_ids);
    if (!mesh) {
        return mesh;
    }
    if (params.up == engine::UpAxis::kZ) {
        turn_z_up(*mesh);
    }
    if (normals_used != nullptr) {
        *normals_used = used;
    }
    if (params.fit) {
        fit_to_unit_box(*mesh);
    }
    if (auto parts = apply_materials(*mesh, material_ids, reader, name); !parts) {
        return std::unexpected(parts.error());
    }
    if (materials_used != nullptr) {
        *materials_used = std::move(materials_read);
    }
    return mesh;
}

}  // namespace

Result<Mesh> parse_obj_mesh(std::string_view text, const std::string& name,
                            const MeshParams& params, ObjIgnored* ignored,
                            ObjNormalsUsed* normals_used, ObjMaterialsUsed* materials_used,
                            const MtlSource& mtl) {
    return parse_obj_text(text, nullptr, name, params, ignored, normals_used, materials_used, mtl);
}

Result<Mesh> load_obj_mesh(const MeshParams& params) {
    return load_obj_model(params, nullptr);
}

Result<Mesh> load_obj_model(const MeshParams& params, ObjIgnored* ignored,
                            ObjNormalsUsed* normals_used, ObjMaterialsUsed* materials_used) {
    auto text = read_text(params.obj_path);
    if (!text) {
        // The path is an input: the front end names where it came from ("s.json: mesh.obj_path:",
        // "--mesh:"), keeping the message whole as the detail.
        Error error = text.error();
        error.param = engine::Param::kObjPath;
        error.detail = error.message;
        return std::unexpected(std::move(error));
    }
    // Hashed from the bytes just read (the parse frees them): a large model is read once.
    ObjFileRead obj{"obj", params.obj_path, text->size(), sha256_hex(*text)};
    ObjMaterialsUsed own;
    ObjMaterialsUsed* used = materials_used != nullptr ? materials_used : &own;
    auto mesh = parse_obj_text(*text, &*text, params.obj_path, params, ignored, normals_used, used,
                               mtl_files_beside(params.obj_path));
    used->files_read.insert(used->files_read.begin(), std::move(obj));  // the OBJ, then its MTLs
    if (mesh && materials_used == nullptr) {
        for (const std::string& line : material_messages(own)) {
            std::fprintf(stderr, "%s\n", line.c_str());
        }
    }
    return mesh;
}

Result<ObjFileRead> read_obj_identity(const std::string& path) {
    auto text = read_text(path);
    if (!text) {
        Error error = text.error();  // named by the front end, as load_obj_model's
        error.param = engine::Param::kObjPath;
        error.detail = error.message;
        return std::unexpected(std::move(error));
    }
    ObjFileRead read;
    read.role = "obj";
    read.path = path;
    read.bytes = text->size();
    read.sha256 = sha256_hex(*text);
    return read;
}

Result<engine::MeshLoader> make_mesh_loader(const MeshParams& mesh, std::FILE* verbose,
                                            ObjNormalsUsed* normals_used,
                                            ObjMaterialsUsed* materials_used) {
    auto preloaded = std::make_shared<std::optional<Mesh>>();
    if (mesh.kind == engine::MeshKind::kObj) {
        ObjIgnored ignored;
        ObjNormalsUsed used;
        ObjMaterialsUsed materials;
        auto loaded = load_obj_model(mesh, &ignored, &used, &materials);
        if (!loaded) {
            return std::unexpected(loaded.error());
        }
        for (const std::string& line : material_messages(materials)) {
            std::fprintf(stderr, "%s\n", line.c_str());
        }
        if (verbose != nullptr) {
            for (const std::string& library : materials.libraries) {
                std::fprintf(verbose, "vkshade: %s: materials from %s\n", mesh.obj_path.c_str(),
                             library.c_str());
            }
        }
        if (materials_used != nullptr) {
            materials.parts = loaded->parts;
            materials.triangles = loaded->triangle_count();
            *materials_used = std::move(materials);
        }
        if (verbose != nullptr && ignored.statements > 0) {
            std::fprintf(verbose, "vkshade: %s\n",
                         describe_ignored(mesh.obj_path, ignored).c_str());
        }
        if (verbose != nullptr) {
            std::fprintf(verbose, "vkshade: %s: normals: %s\n", mesh.obj_path.c_str(),
                         describe(used).c_str());
        }
        if (normals_used != nullptr) {
            *normals_used = used;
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

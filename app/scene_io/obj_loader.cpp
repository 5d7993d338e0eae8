// app/scene_io/obj_loader.cpp — line checking, tinyobjloader parsing, normals and fitting of OBJ
// models.
#include "app/scene_io/obj_loader.h"

#include <tiny_obj_loader.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "app/scene_io/input_file.h"
#include "engine/scene/crease_normals.h"

namespace app {
namespace {

using engine::Error;
using engine::Mesh;
using engine::MeshParams;
using engine::Result;

std::unexpected<Error> invalid(const std::string& message) {
    return engine::fail(Error::Kind::kInvalidInput, message);
}

// Limits against hostile files, each checked before the memory or time it guards is spent.
// The file is read whole: 1 GiB is several times the largest scanned models people render.
constexpr size_t kMaxObjBytes = size_t{1} << 30;
// A line is split into words before it is checked: 1 MiB bounds that to a few MiB.
constexpr size_t kMaxLineBytes = size_t{1} << 20;
// tinyobjloader ear-clips polygons in time quadratic in their corners (measured: 1000 corners
// 0.015 s, 4000 corners 0.35 s, 16000 corners 4.5 s).
constexpr size_t kMaxFaceCorners = 1024;
// The engine's indices are uint32 and each triangle costs ~100 bytes on the way to the GPU.
constexpr int64_t kMaxTriangles = int64_t{1} << 26;

std::vector<std::string_view> split_words(std::string_view line) {
    std::vector<std::string_view> words;
    size_t at = 0;
    while (at < line.size()) {
        const size_t start = line.find_first_not_of(" \t\r", at);
        if (start == std::string_view::npos) {
            break;
        }
        const size_t end = std::min(line.find_first_of(" \t\r", start), line.size());
        words.push_back(line.substr(start, end - start));
        at = end;
    }
    return words;
}

/// Calls fn(line_number, words) for each line that is not blank or a comment.
template <typename Fn>
Result<void> for_each_line(std::string_view text, const std::string& name, Fn fn) {
    size_t line_number = 0;
    size_t start = 0;
    while (start < text.size()) {
        // Lines end where tinyobjloader ends them: at "\n", "\r\n" or a lone "\r". (A fuzzer
        // finding: with "\n" only, a face after a lone "\r" reached tinyobjloader unchecked.)
        const size_t end = std::min(text.find_first_of("\r\n", start), text.size());
        const size_t next = text.substr(end).starts_with("\r\n") ? end + 2 : end + 1;
        ++line_number;
        if (end - start > kMaxLineBytes) {
            return invalid(name + ":" + std::to_string(line_number) + ": the line is longer than " +
                           std::to_string(kMaxLineBytes) + " bytes");
        }
        const std::vector<std::string_view> words = split_words(text.substr(start, end - start));
        start = next;
        if (words.empty() || words[0].starts_with('#')) {
            continue;
        }
        if (auto ok = fn(line_number, words); !ok) {
            return ok;
        }
    }
    return {};
}

/// A coordinate tinyobjloader will store as a finite float; "1e39", "nan" and "1.5x" are not.
bool is_float_number(std::string_view text) {
    if (text.size() > 1 && text[0] == '+') {
        text.remove_prefix(1);
    }
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc{} && end == text.data() + text.size() && std::isfinite(value) &&
           std::abs(value) <= double(std::numeric_limits<float>::max());
}

struct Counts {
    int64_t v = 0;
    int64_t vt = 0;
    int64_t vn = 0;
};

/// Checks the statements that carry geometry; other statements (o, g, s, usemtl, ...) pass.
class LineChecker {
  public:
    LineChecker(const std::string& name, Counts totals) : name_(name), totals_(totals) {}

    Result<void> check(size_t line, const std::vector<std::string_view>& words) {
        line_ = line;
        const std::string_view key = words[0];
        if (key == "v") {
            ++so_far_.v;
            return numbers(words, 3, 7, "a vertex needs 3 finite coordinates ('v X Y Z')");
        }
        if (key == "vn") {
            ++so_far_.vn;
            return numbers(words, 3, 3, "a normal needs 3 finite numbers ('vn X Y Z')");
        }
        if (key == "vt") {
            ++so_far_.vt;
            return numbers(words, 1, 3, "a texture coordinate needs 1 to 3 finite numbers");
        }
        if (key == "f") {
            if (words.size() < 4) {
                return error("a face needs at least 3 corners, got " +
                             std::to_string(words.size() - 1));
            }
            if (words.size() - 1 > kMaxFaceCorners) {
                return error("a face may have at most " + std::to_string(kMaxFaceCorners) +
                             " corners, got " + std::to_string(words.size() - 1));
            }
            triangles_ += static_cast<int64_t>(words.size()) - 3;
            if (triangles_ > kMaxTriangles) {
                return error("the model has more than " + std::to_string(kMaxTriangles) +
                             " triangles");
            }
            for (size_t i = 1; i < words.size(); ++i) {
                if (auto ok = corner(words[i]); !ok) {
                    return ok;
                }
            }
        }
        return {};
    }

  private:
    std::unexpected<Error> error(const std::string& what) const {
        return invalid(name_ + ":" + std::to_string(line_) + ": " + what);
    }

    Result<void> numbers(const std::vector<std::string_view>& words, size_t min, size_t max,
                         const char* rule) const {
        const size_t n = words.size() - 1;
        bool ok = n >= min && n <= max;
        for (size_t i = 1; ok && i < words.size(); ++i) {
            ok = is_float_number(words[i]);
        }
        return ok ? Result<void>{} : error(rule);
    }

    /// One face corner "v", "v/t", "v//n" or "v/t/n"; indices are 1-based, negative ones count
    /// back from the latest element defined above the face.
    Result<void> corner(std::string_view ref) {
        const size_t slash1 = ref.find('/');
        const size_t slash2 = slash1 == std::string_view::npos ? slash1 : ref.find('/', slash1 + 1);
        const std::string_view v = ref.substr(0, slash1);
        const std::string_view t = slash1 == std::string_view::npos
                                       ? std::string_view{}
                                       : ref.substr(slash1 + 1, slash2 - slash1 - 1);
        const std::string_view n =
            slash2 == std::string_view::npos ? std::string_view{} : ref.substr(slash2 + 1);
        if (slash2 != std::string_view::npos &&
            ref.find('/', slash2 + 1) != std::string_view::npos) {
            return error("bad face corner '" + std::string(ref) +
                         "' (expected v, v/t, v//n or v/t/n)");
        }
        if (auto ok = index(v, ref, so_far_.v, totals_.v, "vertex"); !ok) {
            return ok;
        }
        if (!t.empty()) {
            if (auto ok = index(t, ref, so_far_.vt, totals_.vt, "texture coordinate"); !ok) {
                return ok;
            }
        }
        if (slash2 != std::string_view::npos || !n.empty()) {
            return index(n, ref, so_far_.vn, totals_.vn, "normal");
        }
        return {};
    }

    Result<void> index(std::string_view text, std::string_view ref, int64_t so_far, int64_t total,
                       const char* what) const {
        int64_t i = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), i);
        if (text.empty() || ec != std::errc{} || end != text.data() + text.size() || i == 0) {
            return error("bad face corner '" + std::string(ref) + "': " + what +
                         " index must be a non-zero integer");
        }
        if (i > total || (i < 0 && -i > so_far)) {
            return error(std::string(what) + " index " + std::to_string(i) + " in '" +
                         std::string(ref) + "' is out of range (" +
                         std::to_string(i > 0 ? total : so_far) + " defined" +
                         (i > 0 ? " in the file)" : " above this line)"));
        }
        return {};
    }

    const std::string& name_;
    Counts totals_;
    Counts so_far_;
    int64_t triangles_ = 0;
    size_t line_ = 0;
};

Result<void> check_obj_text(std::string_view text, const std::string& name) {
    Counts totals;
    // An error here (a line too long) is found again, and reported, by the checking pass.
    (void)for_each_line(text, name, [&](size_t, const std::vector<std::string_view>& words) {
        totals.v += words[0] == "v";
        totals.vt += words[0] == "vt";
        totals.vn += words[0] == "vn";
        return Result<void>{};
    });
    LineChecker checker(name, totals);
    return for_each_line(text, name, [&](size_t line, const std::vector<std::string_view>& words) {
        return checker.check(line, words);
    });
}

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
                            const MeshParams& params) {
    if (auto checked = check_obj_text(text, name); !checked) {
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
        return invalid(name + ": " + why.substr(0, why.find_first_of("\r\n")));
    }
    std::vector<tinyobj::index_t> corners;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        corners.insert(corners.end(), shape.mesh.indices.begin(), shape.mesh.indices.end());
    }
    if (corners.empty() || corners.size() % 3 != 0) {
        return invalid(name + ": the OBJ file has no faces ('f' lines)");
    }
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    // The line checks above should make this impossible; if tinyobjloader ever reads a line
    // differently, an index out of range is still an error, not a read past the arrays.
    if (!corners_in_range(attrib, corners)) {
        return invalid(name + ": a face index is out of range");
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
    auto text = read_text(params.obj_path);
    if (!text) {
        return std::unexpected(text.error());
    }
    return parse_obj_mesh(*text, params.obj_path, params);
}

Result<engine::MeshLoader> make_mesh_loader(const MeshParams& mesh) {
    auto preloaded = std::make_shared<std::optional<Mesh>>();
    if (mesh.kind == engine::MeshKind::kObj) {
        auto loaded = load_obj_mesh(mesh);
        if (!loaded) {
            return std::unexpected(loaded.error());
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

// engine/scene/crease_normals.cpp — per-corner normals limited by a crease angle, and vertex
// splitting.
//
// Faces around each vertex are found through a compressed adjacency list (offsets + face ids),
// so a million-triangle mesh costs a few linear passes. Per vertex the direct test is quadratic in
// its valence, which is small for real meshes; a vertex shared by more than kDirectValence faces
// (a hostile fan of a million triangles would take hours) sorts its faces into classes instead.
#include "engine/scene/crease_normals.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <optional>
#include <vector>

namespace engine {
namespace {

/// As in compute_smooth_normals: a sum shorter than this fraction of its contributions cancelled.
constexpr double kCancelRatio = 1e-6;
/// Slack on the angle test, so a face always counts as within 0° of a coplanar neighbour and of
/// itself despite the rounding of the unit normals' dot product.
constexpr double kCosSlack = 1e-12;
/// Angles within this of the crease angle are creases, so ties go one way: a hexagonal prism's
/// sides meet at exactly 60 degrees (the default), and the rounding of their normals put some of
/// those edges a hair below 60 and smoothed them, others not (streaks).
constexpr double kCreaseTieDeg = 1e-3;
constexpr glm::vec3 kFallbackNormal{0.0f, 0.0f, 1.0f};
/// Above this many faces around a vertex, its corners are computed through classes of faces.
constexpr uint32_t kDirectValence = 64;
/// Above this many distinct face normals around a vertex, the crease test (quadratic in them) is
/// given up for the plain average of all of them.
constexpr size_t kMaxDistinctNormals = 4096;

/// For each vertex, the triangles that use it (in triangle order): faces[offsets[v]..offsets[v+1]).
struct Adjacency {
    std::vector<uint32_t> offsets;
    std::vector<uint32_t> faces;
};

Adjacency build_adjacency(const Mesh& mesh) {
    Adjacency adj;
    adj.offsets.assign(mesh.vertices.size() + 1, 0);
    for (const uint32_t index : mesh.indices) {
        ++adj.offsets[index + 1];
    }
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        adj.offsets[v + 1] += adj.offsets[v];
    }
    adj.faces.resize(mesh.indices.size());
    std::vector<uint32_t> cursor(adj.offsets.begin(), adj.offsets.end() - 1);
    for (size_t i = 0; i < mesh.indices.size(); ++i) {
        adj.faces[cursor[mesh.indices[i]]++] = static_cast<uint32_t>(i / 3);
    }
    return adj;
}

/// Which faces around a vertex share a corner normal: those within the crease angle of the
/// corner's own face and, when `groups` is not empty, in the same non-zero smoothing group.
struct Sharing {
    double cos_limit = -2.0;
    const std::vector<uint32_t>* groups = nullptr;  ///< one per triangle; 0 shares with none

    bool shares(const std::vector<glm::dvec3>& normals, uint32_t own, uint32_t other) const {
        if (groups != nullptr && ((*groups)[own] == 0 || (*groups)[own] != (*groups)[other])) {
            return other == own;
        }
        return glm::dot(normals[other], normals[own]) >= cos_limit;
    }
};

/// The normal of vertex v's corner in `face`, given every face's unit normal (zero: degenerate).
glm::vec3 corner_normal(const Adjacency& adj, const std::vector<glm::dvec3>& normals, uint32_t v,
                        uint32_t face, const Sharing& sharing) {
    const glm::dvec3 own = normals[face];
    if (own == glm::dvec3(0.0)) {
        for (uint32_t k = adj.offsets[v]; k < adj.offsets[v + 1]; ++k) {
            if (normals[adj.faces[k]] != glm::dvec3(0.0)) {
                return glm::vec3(normals[adj.faces[k]]);
            }
        }
        return kFallbackNormal;
    }
    glm::dvec3 sum(0.0);
    double magnitude = 0.0;
    for (uint32_t k = adj.offsets[v]; k < adj.offsets[v + 1]; ++k) {
        const glm::dvec3 n = normals[adj.faces[k]];
        if (n != glm::dvec3(0.0) && sharing.shares(normals, face, adj.faces[k])) {
            sum += n;
            magnitude += 1.0;
        }
    }
    const double len = glm::length(sum);
    return len > kCancelRatio * magnitude ? glm::vec3(sum / len) : glm::vec3(own);
}

/// Faces around one vertex whose corners get the same normal: the same smoothing group (with
/// groups) and the same face normal.
struct FaceClass {
    uint32_t group = 0;
    glm::dvec3 normal{0.0};
    double count = 0.0;
    glm::vec3 result{0.0f};
    uint32_t copy = 0;  ///< index among the vertex's copies
};

std::array<double, 4> class_key(uint32_t group, const glm::dvec3& n) {
    return {double(group), n.x, n.y, n.z};
}

/// The normalised sum of count · normal over classes[first, last) that pass `counts`, or `own`
/// where the sum cancels.
template <typename Counts>
glm::vec3 class_sum(const std::vector<FaceClass>& classes, size_t first, size_t last,
                    const glm::dvec3& own, Counts counts) {
    glm::dvec3 sum(0.0);
    double magnitude = 0.0;
    for (size_t i = first; i < last; ++i) {
        if (classes[i].normal != glm::dvec3(0.0) && counts(classes[i])) {
            sum += classes[i].count * classes[i].normal;
            magnitude += classes[i].count;
        }
    }
    const double len = glm::length(sum);
    return len > kCancelRatio * magnitude ? glm::vec3(sum / len) : glm::vec3(own);
}

/// Each class's corner normal: linear for groups (the classes of a group are contiguous) and for
/// the plain average, quadratic in at most kMaxDistinctNormals classes for the crease test.
void resolve_classes(std::vector<FaceClass>& classes, const Sharing& sharing,
                     const glm::vec3& degenerate_fallback) {
    const auto all = [](const FaceClass&) { return true; };
    const bool grouped = sharing.groups != nullptr;
    const bool plain_average = !grouped && classes.size() > kMaxDistinctNormals;
    size_t group_begin = 0;
    std::optional<glm::vec3> shared;  // the group's sum, or the plain average
    for (size_t i = 0; i < classes.size(); ++i) {
        FaceClass& c = classes[i];
        if (grouped && (i == 0 || classes[i - 1].group != c.group)) {
            group_begin = i;
            shared.reset();
        }
        if (c.normal == glm::dvec3(0.0)) {
            c.result = degenerate_fallback;
        } else if (grouped && c.group == 0) {
            c.result = glm::vec3(c.normal);  // `s off`: flat
        } else if (grouped || plain_average) {
            if (!shared) {
                size_t end = plain_average ? classes.size() : i;
                while (grouped && end < classes.size() && classes[end].group == c.group) {
                    ++end;
                }
                shared = class_sum(classes, plain_average ? 0 : group_begin, end, c.normal, all);
            }
            c.result = *shared;
        } else {
            c.result = class_sum(classes, 0, classes.size(), c.normal, [&](const FaceClass& o) {
                return glm::dot(o.normal, c.normal) >= sharing.cos_limit;
            });
        }
    }
}

/// For a vertex shared by many faces: its faces sorted into classes (O(k log k)), each class's
/// corner normal computed once and given one copy of the vertex per distinct normal, appended to
/// `split`. `slot_class[k]` is the class of the vertex's k-th face.
void many_face_normals(const Adjacency& adj, const std::vector<glm::dvec3>& normals, uint32_t v,
                       const Sharing& sharing, const Vertex& vertex, std::vector<Vertex>& split,
                       std::vector<FaceClass>& classes, std::vector<uint32_t>& slot_class) {
    const uint32_t begin = adj.offsets[v];
    const uint32_t end = adj.offsets[v + 1];
    auto group_of = [&](uint32_t face) {
        return sharing.groups != nullptr ? (*sharing.groups)[face] : 0u;
    };
    std::vector<uint32_t> order(adj.faces.begin() + begin, adj.faces.begin() + end);
    std::ranges::sort(order, [&](uint32_t a, uint32_t b) {
        return class_key(group_of(a), normals[a]) < class_key(group_of(b), normals[b]);
    });
    classes.clear();
    for (const uint32_t face : order) {
        if (classes.empty() || class_key(classes.back().group, classes.back().normal) !=
                                   class_key(group_of(face), normals[face])) {
            classes.push_back({group_of(face), normals[face], 0.0, {}, 0});
        }
        classes.back().count += 1.0;
    }
    glm::vec3 degenerate_fallback = kFallbackNormal;  // for zero-area faces: the first real face's
    for (uint32_t k = begin; k < end; ++k) {
        if (normals[adj.faces[k]] != glm::dvec3(0.0)) {
            degenerate_fallback = glm::vec3(normals[adj.faces[k]]);
            break;
        }
    }
    resolve_classes(classes, sharing, degenerate_fallback);
    // One copy per distinct result.
    std::vector<uint32_t> by_result(classes.size());
    for (uint32_t i = 0; i < by_result.size(); ++i) {
        by_result[i] = i;
    }
    auto result_key = [&](uint32_t i) {
        const glm::vec3& r = classes[i].result;
        return std::array<float, 3>{r.x, r.y, r.z};
    };
    std::ranges::sort(by_result,
                      [&](uint32_t a, uint32_t b) { return result_key(a) < result_key(b); });
    for (size_t i = 0; i < by_result.size(); ++i) {
        if (i == 0 || result_key(by_result[i]) != result_key(by_result[i - 1])) {
            split.push_back({vertex.position, classes[by_result[i]].result});
        }
        classes[by_result[i]].copy = static_cast<uint32_t>(split.size() - 1);
    }
    slot_class.resize(end - begin);
    for (uint32_t k = begin; k < end; ++k) {
        const uint32_t face = adj.faces[k];
        const auto key = class_key(group_of(face), normals[face]);
        const auto it = std::ranges::lower_bound(
            classes, key, std::less<>{},
            [](const FaceClass& c) { return class_key(c.group, c.normal); });
        slot_class[k - begin] = static_cast<uint32_t>(it - classes.begin());
    }
}

/// Gives every corner its normal under `sharing` and splits each vertex into one vertex per
/// distinct corner normal.
void split_corner_normals(Mesh& mesh, const Sharing& sharing) {
    const std::vector<glm::dvec3> normals = face_normals(mesh);
    const Adjacency adj = build_adjacency(mesh);
    std::vector<Vertex> split;
    split.reserve(mesh.vertices.size());
    std::vector<uint32_t> indices(mesh.indices.size());
    std::vector<FaceClass> classes;
    std::vector<uint32_t> slot_class;
    for (uint32_t v = 0; v < mesh.vertices.size(); ++v) {
        const size_t first = split.size();  // this vertex's copies are split[first..]
        const bool many = adj.offsets[v + 1] - adj.offsets[v] > kDirectValence;
        if (many) {
            many_face_normals(adj, normals, v, sharing, mesh.vertices[v], split, classes,
                              slot_class);
        }
        for (uint32_t k = adj.offsets[v]; k < adj.offsets[v + 1]; ++k) {
            const uint32_t face = adj.faces[k];
            size_t copy = first;
            if (many) {
                copy = classes[slot_class[k - adj.offsets[v]]].copy;
            } else {
                const glm::vec3 n = corner_normal(adj, normals, v, face, sharing);
                while (copy < split.size() && split[copy].normal != n) {
                    ++copy;
                }
                if (copy == split.size()) {
                    split.push_back({mesh.vertices[v].position, n});
                }
            }
            for (size_t corner = 3 * size_t{face}; corner < 3 * size_t{face} + 3; ++corner) {
                if (mesh.indices[corner] == v) {
                    indices[corner] = static_cast<uint32_t>(copy);
                }
            }
        }
    }
    mesh.vertices = std::move(split);
    mesh.indices = std::move(indices);
    mesh.patch_ids.resize(mesh.triangle_count());
    for (uint32_t tri = 0; tri < mesh.patch_ids.size(); ++tri) {
        mesh.patch_ids[tri] = tri;
    }
}

}  // namespace

void compute_crease_normals(Mesh& mesh, double crease_angle_deg) {
    if (crease_angle_deg >= 180.0) {
        compute_smooth_normals(mesh);
        return;
    }
    Sharing sharing;
    const double limit_deg = std::max(crease_angle_deg - kCreaseTieDeg, 0.0);
    sharing.cos_limit = std::cos(limit_deg * std::numbers::pi / 180.0) - kCosSlack;
    split_corner_normals(mesh, sharing);
}

void compute_group_normals(Mesh& mesh, const std::vector<uint32_t>& groups) {
    assert(groups.size() == mesh.triangle_count() && "one smoothing group per triangle");
    Sharing sharing;
    sharing.groups = &groups;
    split_corner_normals(mesh, sharing);
}

}  // namespace engine

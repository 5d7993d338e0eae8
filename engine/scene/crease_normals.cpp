// engine/scene/crease_normals.cpp — per-corner normals limited by a crease angle, and vertex
// splitting.
//
// Faces around each vertex are found through a compressed adjacency list (offsets + face ids),
// so a million-triangle mesh costs a few linear passes; per vertex the work is quadratic in its
// valence, which is small for real meshes.
#include "engine/scene/crease_normals.h"

#include <glm/geometric.hpp>

#include <cassert>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace engine {
namespace {

/// As in compute_smooth_normals: a sum shorter than this fraction of its contributions cancelled.
constexpr double kCancelRatio = 1e-6;
/// Slack on the angle test, so a face always counts as within 0° of a coplanar neighbour and of
/// itself despite the rounding of the unit normals' dot product.
constexpr double kCosSlack = 1e-12;
constexpr glm::vec3 kFallbackNormal{0.0f, 0.0f, 1.0f};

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

/// Gives every corner its normal under `sharing` and splits each vertex into one vertex per
/// distinct corner normal.
void split_corner_normals(Mesh& mesh, const Sharing& sharing) {
    const std::vector<glm::dvec3> normals = face_normals(mesh);
    const Adjacency adj = build_adjacency(mesh);
    std::vector<Vertex> split;
    split.reserve(mesh.vertices.size());
    std::vector<uint32_t> indices(mesh.indices.size());
    for (uint32_t v = 0; v < mesh.vertices.size(); ++v) {
        const size_t first = split.size();  // this vertex's copies are split[first..]
        for (uint32_t k = adj.offsets[v]; k < adj.offsets[v + 1]; ++k) {
            const uint32_t face = adj.faces[k];
            const glm::vec3 n = corner_normal(adj, normals, v, face, sharing);
            size_t copy = first;
            while (copy < split.size() && split[copy].normal != n) {
                ++copy;
            }
            if (copy == split.size()) {
                split.push_back({mesh.vertices[v].position, n});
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
    sharing.cos_limit = std::cos(crease_angle_deg * std::numbers::pi / 180.0) - kCosSlack;
    split_corner_normals(mesh, sharing);
}

void compute_group_normals(Mesh& mesh, const std::vector<uint32_t>& groups) {
    assert(groups.size() == mesh.triangle_count() && "one smoothing group per triangle");
    Sharing sharing;
    sharing.groups = &groups;
    split_corner_normals(mesh, sharing);
}

}  // namespace engine

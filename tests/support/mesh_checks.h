// tests/support/mesh_checks.h — what the mesh tests check on any mesh: well-formed indices and
// unit normals, angles against an analytic normal, a triangle's corners and face cross product.
#pragma once

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "engine/scene/mesh.h"

namespace engine::mesh_checks {

/// Float normals are normalised in double and rounded once: a few float ulps from unit length.
inline constexpr double kUnitTolerance = 1e-6;

inline double angle_between(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

inline glm::dvec3 position(const Mesh& mesh, size_t tri, size_t corner) {
    return glm::dvec3(mesh.vertices[mesh.indices[3 * tri + corner]].position);
}

inline glm::dvec3 normal_at(const Mesh& mesh, uint32_t index) {
    return glm::dvec3(mesh.vertices[index].normal);
}

inline glm::dvec3 face_cross(const Mesh& mesh, size_t tri) {
    return glm::cross(position(mesh, tri, 1) - position(mesh, tri, 0),
                      position(mesh, tri, 2) - position(mesh, tri, 0));
}

inline void expect_well_formed(const Mesh& mesh) {
    ASSERT_EQ(mesh.indices.size() % 3, 0u);
    EXPECT_EQ(mesh.patch_ids.size(), mesh.triangle_count());
    for (uint32_t index : mesh.indices) {
        ASSERT_LT(index, mesh.vertices.size());
    }
    for (const Vertex& v : mesh.vertices) {
        const glm::dvec3 n(v.normal);
        ASSERT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
        ASSERT_NEAR(glm::length(n), 1.0, kUnitTolerance);
    }
}

/// The largest angle (radians) between a vertex normal and the analytic normal at its position.
template <typename Analytic>
double max_normal_error(const Mesh& mesh, Analytic analytic) {
    double worst = 0.0;
    for (const Vertex& v : mesh.vertices) {
        const glm::dvec3 p(v.position);
        worst = std::max(worst, angle_between(glm::dvec3(v.normal), analytic(p)));
    }
    return worst;
}

inline glm::dvec3 sphere_normal(const glm::dvec3& p) {
    return glm::normalize(p);
}

inline glm::dvec3 torus_normal(const glm::dvec3& p, double major) {
    const double u = std::atan2(p.z, p.x);
    return glm::normalize(p - major * glm::dvec3(std::cos(u), 0.0, std::sin(u)));
}

}  // namespace engine::mesh_checks

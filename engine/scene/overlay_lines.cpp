// engine/scene/overlay_lines.cpp — the overlays' line lists (engine/scene/overlay_lines.h).
#include "engine/scene/overlay_lines.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <utility>

namespace engine {

namespace {

using Edge = std::pair<std::array<float, 3>, std::array<float, 3>>;

std::array<float, 3> key_of(const glm::vec3& p) {
    return {p.x, p.y, p.z};
}

glm::vec3 point_of(const std::array<float, 3>& k) {
    return {k[0], k[1], k[2]};
}

}  // namespace

std::vector<Vertex> wireframe_lines(const Mesh& mesh) {
    std::vector<Edge> edges;
    edges.reserve(mesh.indices.size());
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        for (size_t k = 0; k < 3; ++k) {
            auto a = key_of(mesh.vertices[mesh.indices[i + k]].position);
            auto b = key_of(mesh.vertices[mesh.indices[i + (k + 1) % 3]].position);
            if (b < a) {
                std::swap(a, b);
            }
            edges.emplace_back(a, b);
        }
    }
    std::ranges::sort(edges);
    const auto repeated = std::ranges::unique(edges);
    edges.erase(repeated.begin(), repeated.end());
    std::vector<Vertex> lines;
    lines.reserve(2 * edges.size());
    for (const Edge& e : edges) {
        lines.push_back(Vertex{point_of(e.first), glm::vec3(0.0f)});
        lines.push_back(Vertex{point_of(e.second), glm::vec3(0.0f)});
    }
    return lines;
}

std::vector<Vertex> normal_lines(const Mesh& mesh, NormalsOverlay mode) {
    std::vector<Vertex> lines;
    if (mode == NormalsOverlay::kVertex) {
        lines.reserve(2 * mesh.vertices.size());
        for (const Vertex& v : mesh.vertices) {
            lines.push_back(v);
            lines.push_back(v);
        }
    } else if (mode == NormalsOverlay::kFace) {
        lines.reserve(2 * mesh.triangle_count());
        for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
            // In double: a long thin triangle's cross product loses digits in float.
            const glm::dvec3 a(mesh.vertices[mesh.indices[i]].position);
            const glm::dvec3 b(mesh.vertices[mesh.indices[i + 1]].position);
            const glm::dvec3 c(mesh.vertices[mesh.indices[i + 2]].position);
            const glm::dvec3 n = glm::cross(b - a, c - a);
            const double len = glm::length(n);
            const glm::vec3 normal = len > 0.0 ? glm::vec3(n / len) : glm::vec3(0.0f);
            const Vertex centre{glm::vec3((a + b + c) / 3.0), normal};
            lines.push_back(centre);
            lines.push_back(centre);
        }
    }
    return lines;
}

double normal_line_length(const glm::dvec3& lo, const glm::dvec3& hi, const glm::dmat4& model) {
    glm::dvec3 box_lo(0.0), box_hi(0.0);
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 p((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y,
                           (corner & 4) ? hi.z : lo.z);
        const glm::dvec3 world(model * glm::dvec4(p, 1.0));
        box_lo = corner == 0 ? world : glm::min(box_lo, world);
        box_hi = corner == 0 ? world : glm::max(box_hi, world);
    }
    return kNormalLineFraction * glm::length(box_hi - box_lo);
}

}  // namespace engine

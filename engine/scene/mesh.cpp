// engine/scene/mesh.cpp — the procedural meshes (cube, sphere, torus, plane), welding and smooth
// normals.
//
// Normals are accumulated in double so that meshes scaled far from unit size (1e-6 or 1e6) keep
// their precision; degeneracy is judged relative to the triangle's own size, never absolutely.
#include "engine/scene/mesh.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <unordered_map>
#include <utility>

#include "engine/scene/teapot.h"

namespace engine {
namespace {

/// A triangle whose height over its longest edge is below this ratio is treated as zero-area: its
/// normal is float rounding noise (collinear points rounded to float land around 1e-7).
constexpr double kDegenerateRatio = 1e-6;

/// A vertex sum shorter than this fraction of the summed contribution lengths has cancelled (a
/// two-sided sheet): its direction is noise, so the fallback normal is used instead.
constexpr double kCancelRatio = 1e-6;

constexpr glm::vec3 kFallbackNormal{0.0f, 0.0f, 1.0f};

constexpr double kTwoPi = 2.0 * std::numbers::pi;

uint32_t to_index(size_t i) {
    assert(i <= std::numeric_limits<uint32_t>::max() && "mesh has too many vertices for uint32");
    return static_cast<uint32_t>(i);
}

/// Appends one of the cube's faces: `axis` is the normal's axis, `sign` its direction.
void add_cube_face(Mesh& mesh, int axis, float sign, float half, uint32_t face) {
    const int a = axis == 0 ? 1 : 0;  // in-plane axes in natural order, skipping the normal axis
    const int b = axis == 2 ? 1 : 2;
    glm::vec3 normal{0.0f};
    normal[axis] = sign;
    auto corner = [&](float u, float v) {
        glm::vec3 p{0.0f};
        p[axis] = sign * half;
        p[a] = u * half;
        p[b] = v * half;
        return p;
    };
    // The seed's split: (−,−),(+,−),(+,+) and (+,+),(−,+),(−,−), sharing the (−,−)–(+,+) diagonal.
    std::array<glm::vec3, 6> corners{corner(-1, -1), corner(1, -1), corner(1, 1),
                                     corner(1, 1),   corner(-1, 1), corner(-1, -1)};
    // e_a × e_b is +normal for x and z faces but −normal for y faces: flip those to stay CCW.
    glm::vec3 ea{0.0f};
    glm::vec3 eb{0.0f};
    ea[a] = 1.0f;
    eb[b] = 1.0f;
    if (glm::dot(glm::cross(ea, eb), normal) < 0.0f) {
        std::swap(corners[1], corners[2]);
        std::swap(corners[4], corners[5]);
    }
    for (const glm::vec3& p : corners) {
        mesh.indices.push_back(to_index(mesh.vertices.size()));
        mesh.vertices.push_back({p, normal});
    }
    mesh.patch_ids.push_back(face);
    mesh.patch_ids.push_back(face);
}

/// Appends the two CCW triangles of the quad a=(i,j), b=(i,j+1), c=(i+1,j), d=(i+1,j+1), where
/// (b − a) × (c − a) points outward. Triangles with a repeated index (at a pole) are skipped.
void add_quad(Mesh& mesh, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
    if (a != b) {
        mesh.indices.insert(mesh.indices.end(), {a, b, c});
    }
    if (c != d) {
        mesh.indices.insert(mesh.indices.end(), {b, d, c});
    }
}

glm::dvec3 to_double(const glm::vec3& v) {
    return glm::dvec3(v);
}

/// Twice the triangle's area along its normal, or zero when the triangle is degenerate relative
/// to its own size (so the test is the same at every scale). NaN input counts as degenerate.
glm::dvec3 face_cross(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2) {
    const glm::dvec3 c = glm::cross(p1 - p0, p2 - p0);
    const double longest_sq = std::max(
        {glm::dot(p1 - p0, p1 - p0), glm::dot(p2 - p0, p2 - p0), glm::dot(p2 - p1, p2 - p1)});
    const double len = glm::length(c);
    // |c| / longest² is the height over the longest edge, relative to that edge.
    if (!(len > kDegenerateRatio * longest_sq) || !std::isfinite(len)) {
        return glm::dvec3(0.0);
    }
    return c;
}

/// The angle at corner p between the edges to q and r, robust for tiny and obtuse angles.
double corner_angle(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& r) {
    const glm::dvec3 e1 = q - p;
    const glm::dvec3 e2 = r - p;
    return std::atan2(glm::length(glm::cross(e1, e2)), glm::dot(e1, e2));
}

/// Per-vertex running sums of one compute_smooth_normals() call.
struct NormalSums {
    std::vector<glm::dvec3> sum;
    std::vector<double> magnitude;  ///< Σ |contribution|, the scale the cancel test compares to
    std::vector<glm::dvec3> first;  ///< unit normal of the first non-degenerate face, or zero
};

void accumulate_face(NormalSums& sums, const Mesh& mesh, size_t tri, NormalWeighting weighting) {
    const std::array<uint32_t, 3> idx{mesh.indices[3 * tri], mesh.indices[3 * tri + 1],
                                      mesh.indices[3 * tri + 2]};
    std::array<glm::dvec3, 3> p{};
    for (size_t k = 0; k < 3; ++k) {
        assert(idx[k] < mesh.vertices.size() && "mesh index out of range");
        p[k] = to_double(mesh.vertices[idx[k]].position);
    }
    const glm::dvec3 c = face_cross(p[0], p[1], p[2]);
    if (c == glm::dvec3(0.0)) {
        return;  // zero-area faces contribute nothing
    }
    const glm::dvec3 unit = c / glm::length(c);
    for (size_t k = 0; k < 3; ++k) {
        glm::dvec3 contribution = unit;
        if (weighting == NormalWeighting::kArea) {
            contribution = c;
        } else if (weighting == NormalWeighting::kAngle) {
            contribution = unit * corner_angle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
        }
        sums.sum[idx[k]] += contribution;
        sums.magnitude[idx[k]] += glm::length(contribution);
        if (sums.first[idx[k]] == glm::dvec3(0.0)) {
            sums.first[idx[k]] = unit;
        }
    }
}

/// The final normal of one vertex: the normalised sum, or the documented fallbacks.
glm::vec3 resolve_normal(const NormalSums& sums, size_t v) {
    const double len = glm::length(sums.sum[v]);
    if (len > kCancelRatio * sums.magnitude[v] && std::isfinite(len)) {
        return glm::vec3(sums.sum[v] / len);
    }
    if (sums.first[v] != glm::dvec3(0.0)) {
        return glm::vec3(sums.first[v]);
    }
    return kFallbackNormal;
}

/// Quantised position key for welding; −0 and +0 share a key.
struct CellKey {
    std::array<int64_t, 3> cell;
    bool operator==(const CellKey&) const = default;
};

struct CellKeyHash {
    size_t operator()(const CellKey& k) const {
        uint64_t h = 1469598103934665603ull;
        for (int64_t c : k.cell) {
            h = (h ^ static_cast<uint64_t>(c)) * 1099511628211ull;
            h ^= h >> 29;
        }
        return static_cast<size_t>(h);
    }
};

CellKey exact_key(const glm::vec3& p) {
    CellKey key{};
    for (int k = 0; k < 3; ++k) {
        const float value = p[k] == 0.0f ? 0.0f : p[k];  // fold −0 into +0
        key.cell[static_cast<size_t>(k)] = std::bit_cast<uint32_t>(value);
    }
    return key;
}

CellKey cell_key(const glm::vec3& p, double epsilon) {
    // Clamped so huge coordinates or a tiny epsilon cannot overflow; a clamped cell only holds
    // more candidates, the per-axis distance test below still decides.
    constexpr double kLimit = 4.0e18;
    CellKey key{};
    for (int k = 0; k < 3; ++k) {
        const double c = std::floor(static_cast<double>(p[k]) / epsilon);
        key.cell[static_cast<size_t>(k)] =
            std::isnan(c) ? 0 : static_cast<int64_t>(std::clamp(c, -kLimit, kLimit));
    }
    return key;
}

bool within(const glm::vec3& a, const glm::vec3& b, float epsilon) {
    return std::abs(a.x - b.x) <= epsilon && std::abs(a.y - b.y) <= epsilon &&
           std::abs(a.z - b.z) <= epsilon;
}

/// The kept vertex that `p` merges into when welding within epsilon, or -1: searches the 27 cells
/// around p's cell, since a neighbour within epsilon may sit across a cell boundary.
int64_t find_near(const std::unordered_multimap<CellKey, uint32_t, CellKeyHash>& cells,
                  const std::vector<Vertex>& kept, const glm::vec3& p, float epsilon) {
    const CellKey centre = cell_key(p, static_cast<double>(epsilon));
    for (int64_t dx = -1; dx <= 1; ++dx) {
        for (int64_t dy = -1; dy <= 1; ++dy) {
            for (int64_t dz = -1; dz <= 1; ++dz) {
                const CellKey key{{centre.cell[0] + dx, centre.cell[1] + dy, centre.cell[2] + dz}};
                const auto [begin, end] = cells.equal_range(key);
                for (auto it = begin; it != end; ++it) {
                    if (within(kept[it->second].position, p, epsilon)) {
                        return it->second;
                    }
                }
            }
        }
    }
    return -1;
}

void weld_exact(Mesh& mesh) {
    std::unordered_map<CellKey, uint32_t, CellKeyHash> seen;
    seen.reserve(mesh.vertices.size());
    std::vector<Vertex> kept;
    std::vector<uint32_t> remap(mesh.vertices.size());
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const auto [it, inserted] =
            seen.try_emplace(exact_key(mesh.vertices[i].position), to_index(kept.size()));
        if (inserted) {
            kept.push_back(mesh.vertices[i]);
        }
        remap[i] = it->second;
    }
    for (uint32_t& index : mesh.indices) {
        index = remap[index];
    }
    mesh.vertices = std::move(kept);
}

void weld_within(Mesh& mesh, float epsilon) {
    std::unordered_multimap<CellKey, uint32_t, CellKeyHash> cells;
    cells.reserve(mesh.vertices.size());
    std::vector<Vertex> kept;
    std::vector<uint32_t> remap(mesh.vertices.size());
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const glm::vec3& p = mesh.vertices[i].position;
        const int64_t found = find_near(cells, kept, p, epsilon);
        if (found >= 0) {
            remap[i] = static_cast<uint32_t>(found);
            continue;
        }
        remap[i] = to_index(kept.size());
        cells.emplace(cell_key(p, static_cast<double>(epsilon)), remap[i]);
        kept.push_back(mesh.vertices[i]);
    }
    for (uint32_t& index : mesh.indices) {
        index = remap[index];
    }
    mesh.vertices = std::move(kept);
}

/// Joins a grid of vertices into rings × segments quads, the quad (i, j) to (i + 1, j + 1) for each
/// i < rings, j < segments; `at(i, j)` is the vertex of ring i, segment j, for i <= rings and
/// j <= segments (it decides which seams and poles are shared). One patch, smooth normals.
template <typename At>
void close_grid(Mesh& mesh, uint32_t rings, uint32_t segments, At at, NormalWeighting weighting) {
    for (uint32_t i = 0; i < rings; ++i) {
        for (uint32_t j = 0; j < segments; ++j) {
            add_quad(mesh, at(i, j), at(i, j + 1), at(i + 1, j), at(i + 1, j + 1));
        }
    }
    mesh.patch_ids.assign(mesh.triangle_count(), 0);
    compute_smooth_normals(mesh, weighting);
}

}  // namespace

Mesh make_cube(float side) {
    Mesh mesh;
    mesh.vertices.reserve(36);
    mesh.indices.reserve(36);
    const float half = 0.5f * side;
    // The seed's face order: back (−Z), front (+Z), left (−X), right (+X), bottom (−Y), top (+Y).
    constexpr std::array<std::pair<int, float>, 6> kFaces{
        {{2, -1.0f}, {2, 1.0f}, {0, -1.0f}, {0, 1.0f}, {1, -1.0f}, {1, 1.0f}}};
    for (uint32_t face = 0; face < kFaces.size(); ++face) {
        add_cube_face(mesh, kFaces[face].first, kFaces[face].second, half, face);
    }
    return mesh;
}

Mesh make_sphere(int rings, int segments, float radius, NormalWeighting weighting) {
    assert(rings >= 2 && segments >= 3 && "sphere needs rings >= 2 and segments >= 3");
    Mesh mesh;
    const auto seg = static_cast<uint32_t>(segments);
    const auto ring_count = static_cast<uint32_t>(rings);
    // Vertex 0 is the north pole (+Y), then rings−1 latitude circles, then the south pole.
    mesh.vertices.push_back({{0.0f, radius, 0.0f}, {}});
    for (uint32_t i = 1; i < ring_count; ++i) {
        const double theta = std::numbers::pi * i / ring_count;
        for (uint32_t j = 0; j < seg; ++j) {
            const double phi = kTwoPi * j / seg;
            const glm::dvec3 p{std::sin(theta) * std::cos(phi), std::cos(theta),
                               std::sin(theta) * std::sin(phi)};
            mesh.vertices.push_back({glm::vec3(p * static_cast<double>(radius)), {}});
        }
    }
    const uint32_t south = to_index(mesh.vertices.size());
    mesh.vertices.push_back({{0.0f, -radius, 0.0f}, {}});
    // Ring i in 0..rings; ring 0 and ring `rings` are the poles. Index j wraps: the seam is shared.
    auto at = [&](uint32_t i, uint32_t j) -> uint32_t {
        if (i == 0) {
            return 0;
        }
        return i == ring_count ? south : 1 + (i - 1) * seg + j % seg;
    };
    close_grid(mesh, ring_count, seg, at, weighting);
    return mesh;
}

Mesh make_torus(int rings, int segments, float major_radius, float minor_radius,
                NormalWeighting weighting) {
    assert(rings >= 3 && segments >= 3 && "torus needs rings >= 3 and segments >= 3");
    Mesh mesh;
    const auto ring_count = static_cast<uint32_t>(rings);
    const auto seg = static_cast<uint32_t>(segments);
    const auto major = static_cast<double>(major_radius);
    const auto minor = static_cast<double>(minor_radius);
    for (uint32_t i = 0; i < ring_count; ++i) {
        const double u = kTwoPi * i / ring_count;  // around the Y axis
        for (uint32_t j = 0; j < seg; ++j) {
            const double v = kTwoPi * j / seg;  // around the tube
            const double r = major + minor * std::cos(v);
            const glm::dvec3 p{r * std::cos(u), minor * std::sin(v), r * std::sin(u)};
            mesh.vertices.push_back({glm::vec3(p), {}});
        }
    }
    // Both seams are welded by wrapping the indices instead of duplicating the vertices.
    auto at = [&](uint32_t i, uint32_t j) { return (i % ring_count) * seg + j % seg; };
    close_grid(mesh, ring_count, seg, at, weighting);
    return mesh;
}

Mesh make_plane(int subdivisions) {
    assert(subdivisions >= 1 && "plane needs at least one subdivision");
    Mesh mesh;
    const auto n = static_cast<uint32_t>(subdivisions);
    for (uint32_t i = 0; i <= n; ++i) {
        for (uint32_t k = 0; k <= n; ++k) {
            const float x = -0.5f + static_cast<float>(i) / static_cast<float>(n);
            const float z = -0.5f + static_cast<float>(k) / static_cast<float>(n);
            mesh.vertices.push_back({{x, 0.0f, z}, {0.0f, 1.0f, 0.0f}});
        }
    }
    // (+Z step) × (+X step) = +Y, so a=(i,k), b=(i,k+1), c=(i+1,k) is CCW seen from +Y.
    auto at = [&](uint32_t i, uint32_t k) { return i * (n + 1) + k; };
    for (uint32_t i = 0; i < n; ++i) {
        for (uint32_t k = 0; k < n; ++k) {
            add_quad(mesh, at(i, k), at(i, k + 1), at(i + 1, k), at(i + 1, k + 1));
        }
    }
    mesh.patch_ids.assign(mesh.triangle_count(), 0);
    return mesh;
}

bool is_convex(MeshKind kind) {
    return kind == MeshKind::kCube || kind == MeshKind::kSphere || kind == MeshKind::kPlane;
}

Result<Mesh> make_mesh(const MeshParams& params) {
    switch (params.kind) {
        case MeshKind::kCube:
            return make_cube();
        case MeshKind::kSphere:
            if (params.sphere_rings < 2 || params.sphere_segments < 3) {
                return fail(Error::Kind::kInvalidInput,
                            "sphere tessellation must have rings >= 2 and segments >= 3");
            }
            return make_sphere(params.sphere_rings, params.sphere_segments);
        case MeshKind::kTorus:
            if (params.torus_rings < 3 || params.torus_segments < 3) {
                return fail(Error::Kind::kInvalidInput,
                            "torus tessellation must have rings >= 3 and segments >= 3");
            }
            return make_torus(params.torus_rings, params.torus_segments,
                              static_cast<float>(params.torus_major),
                              static_cast<float>(params.torus_minor));
        case MeshKind::kPlane:
            return make_plane();
        case MeshKind::kTeapot:
            if (params.teapot_segments < 1) {
                return fail(Error::Kind::kInvalidInput, "teapot needs segments >= 1");
            }
            return make_teapot(params.teapot_segments);
        case MeshKind::kObj:
            break;
    }
    return fail(Error::Kind::kInvalidInput,
                "OBJ meshes are loaded by the app's OBJ loader, not by make_mesh()");
}

void weld_vertices(Mesh& mesh, float epsilon) {
    assert(epsilon >= 0.0f && "weld epsilon must be >= 0");
    for ([[maybe_unused]] uint32_t index : mesh.indices) {
        assert(index < mesh.vertices.size() && "mesh index out of range");
    }
    if (epsilon > 0.0f) {
        weld_within(mesh, epsilon);
    } else {
        weld_exact(mesh);
    }
}

std::vector<glm::dvec3> face_normals(const Mesh& mesh) {
    std::vector<glm::dvec3> normals(mesh.triangle_count());
    for (size_t tri = 0; tri < normals.size(); ++tri) {
        const glm::dvec3 c =
            face_cross(to_double(mesh.vertices[mesh.indices[3 * tri]].position),
                       to_double(mesh.vertices[mesh.indices[3 * tri + 1]].position),
                       to_double(mesh.vertices[mesh.indices[3 * tri + 2]].position));
        normals[tri] = c == glm::dvec3(0.0) ? c : c / glm::length(c);
    }
    return normals;
}

void compute_smooth_normals(Mesh& mesh, NormalWeighting weighting) {
    assert(mesh.indices.size() % 3 == 0 && "indices must come in triples");
    const size_t n = mesh.vertices.size();
    NormalSums sums{std::vector<glm::dvec3>(n, glm::dvec3(0.0)), std::vector<double>(n, 0.0),
                    std::vector<glm::dvec3>(n, glm::dvec3(0.0))};
    for (size_t tri = 0; tri < mesh.triangle_count(); ++tri) {
        accumulate_face(sums, mesh, tri, weighting);
    }
    for (size_t v = 0; v < n; ++v) {
        mesh.vertices[v].normal = resolve_normal(sums, v);
    }
}

}  // namespace engine

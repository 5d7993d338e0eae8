// engine/scene/mesh.h — CPU meshes: the procedural generators and smooth vertex normals.
//
// A Mesh is an indexed triangle list in model space, counter-clockwise seen from outside. Flat
// meshes (the cube) carry one normal per face corner; smooth meshes weld vertices that share a
// position and average the face normals around each vertex (DESIGN.md: n = Σnᵢ / |Σnᵢ|).
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/scene/scene_params.h"

namespace engine {

/// The vertex layout the pipelines read: binding 0, location 0 position, location 1 normal.
struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
};
static_assert(sizeof(Vertex) == 24, "Vertex must stay tightly packed for the vertex input state");

/// What a model's file says a group of faces is drawn with (an OBJ's `usemtl` material, from its
/// MTL library); a value not given is the scene's.
struct PartMaterial {
    std::string name;
    std::optional<glm::dvec3> color;  ///< Kd
    std::optional<double> specular;   ///< from Ks (app/scene_io/mtl_file.h)
    std::optional<double> shininess;  ///< Ns

    bool operator==(const PartMaterial&) const = default;
};

/// A contiguous range of a mesh's triangles drawn with one material (one draw).
struct MeshPart {
    uint32_t first_triangle = 0;
    uint32_t triangle_count = 0;
    bool has_material = false;  ///< false: faces without a (known) material, the scene's values
    PartMaterial material;
};

struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;  ///< three per triangle
    /// One id per triangle: triangles with different ids may meet at a normal discontinuity
    /// (the cube's faces). The image comparison masks a band where ids differ.
    std::vector<uint32_t> patch_ids;
    /// Empty (one part, the scene's material) for every mesh but an OBJ model with `usemtl`
    /// groups: then its triangles are grouped by material (engine/scene/mesh_parts.h), one part
    /// each, in order, covering every triangle.
    std::vector<MeshPart> parts;

    size_t triangle_count() const { return indices.size() / 3; }
};

/// How face normals are weighted when averaged into a vertex normal.
enum class NormalWeighting {
    kUnweighted,  ///< every non-degenerate face counts 1 (the seed's Σnᵢ/|Σnᵢ|)
    kArea,        ///< by face area (the raw cross product)
    kAngle,       ///< by the face's corner angle at the vertex
};

/// The seed's cube: side 1 centred at the origin, flat face normals, 36 vertices (6 faces × 2
/// triangles, not shared), each face split along the diagonal that joins its (−0.5, −0.5) corner to
/// its (+0.5, +0.5) corner in the face's own coordinates. patch_ids are the face index 0..5.
Mesh make_cube(float side = 1.0f);

/// UV sphere of the given radius: `rings` latitude bands (>= 2), `segments` longitude slices (>=
/// 3). Poles are single welded vertices; the seam is welded; normals are smoothed with `weighting`.
Mesh make_sphere(int rings, int segments, float radius = 0.5f,
                 NormalWeighting weighting = NormalWeighting::kUnweighted);

/// Torus around the Y axis: `rings` slices around the axis (>= 3), `segments` around the tube (>=
/// 3).
Mesh make_torus(int rings, int segments, float major_radius, float minor_radius,
                NormalWeighting weighting = NormalWeighting::kUnweighted);

/// Square in the XZ plane, side 1, centred at the origin, normal +Y, split into n×n quads.
Mesh make_plane(int subdivisions = 1);

/// The mesh SceneParams::mesh asks for (cube, sphere, torus or plane). OBJ files are read by the
/// app's loader; asking for kObj here is an input error.
Result<Mesh> make_mesh(const MeshParams& params);

/// Whether every mesh of `kind` is convex: a convex polyhedron (the cube, the sphere) or one flat
/// convex polygon (the plane), so that each pixel meets at most one of its front faces. False for
/// the torus, the teapot and OBJ models.
bool is_convex(MeshKind kind);

/// Merges vertices whose positions are equal (exactly, or within `epsilon` per axis) and rewrites
/// the indices; normals of merged vertices are dropped (call compute_smooth_normals after).
void weld_vertices(Mesh& mesh, float epsilon = 0.0f);

/// Sets every vertex normal to the normalised weighted sum of the normals of the faces that use it.
/// Zero-area faces contribute nothing. Where the sum cancels (a two-sided sheet) or no face
/// contributes, the vertex gets the normal of the first non-degenerate face that uses it, or +Z
/// when every face around it is degenerate — always a finite unit vector.
void compute_smooth_normals(Mesh& mesh, NormalWeighting weighting = NormalWeighting::kUnweighted);

/// The unit normal of every triangle, or zero for a triangle that compute_smooth_normals treats as
/// zero-area (degenerate relative to its own size, or not finite).
std::vector<glm::dvec3> face_normals(const Mesh& mesh);

}  // namespace engine

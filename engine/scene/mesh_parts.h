// engine/scene/mesh_parts.h — a mesh's material parts: which colour and strengths each range of
// triangles is drawn with, and the grouping of triangles by material that makes them contiguous.
//
// An OBJ model's `usemtl` groups become MeshParts (engine/scene/mesh.h), each one draw. What a
// part is drawn with is decided here, once, for the GPU path and the CPU reference alike:
//   - with SceneParams::mtl.mode kNone, or for a part without a material, the scene's values;
//   - otherwise the material's Kd, Ks and Ns where it gives them, the scene's where it does not;
//   - an explicit --object-color, --specular or --shininess (SceneParams::mtl.scene_*) replaces
//     that value of every material: a flag the user typed wins over the file.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "engine/scene/mesh.h"
#include "engine/scene/scene_params.h"

namespace engine {

/// What a part is drawn with: the object colour and the material (ambient and diffuse are always
/// the scene's; specular and shininess may be the part's).
struct Surface {
    glm::dvec3 color;
    Material material;
};

/// The surface of `material` (nullptr: the scene's own) under `params` (see above).
Surface surface_for(const SceneParams& params, const PartMaterial* material);

/// One range of triangles drawn with one surface.
struct DrawnPart {
    std::string name;  ///< the material's; "" for the scene's own
    uint32_t first_triangle = 0;
    uint32_t triangle_count = 0;
    Surface surface;
};

/// The draws of `mesh` under `params`: one per part, or one over the whole mesh when the mesh has
/// at most one part or params.mtl.mode is kNone (the single draw of a mesh without materials).
std::vector<DrawnPart> drawn_parts(const SceneParams& params, const Mesh& mesh);
/// drawn_parts of a mesh's `parts` and its triangle count (the renderer keeps only these).
std::vector<DrawnPart> drawn_parts(const SceneParams& params, const std::vector<MeshPart>& parts,
                                   size_t triangle_count);

/// Reorders the triangles of `mesh` so that each material's are contiguous, in material order
/// (stable: within a material the file's order stays), and sets mesh.parts. `material_of` gives
/// each triangle's index into `materials`, or -1 (or an index out of range) for the faces without
/// a known material, which come first in one part without a material. Patch ids are renumbered so
/// that triangles of different parts never share one (a colour edge is a discontinuity the image
/// comparison masks). With a single part the triangles are left as they are.
void group_triangles_by_material(Mesh& mesh, std::span<const int32_t> material_of,
                                 const std::vector<PartMaterial>& materials);

}  // namespace engine

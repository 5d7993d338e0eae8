// engine/scene/frame_desc.h — one frame as plain values in double: camera, lights, materials and
// draws, built once per frame from SceneParams, the mesh's drawn parts and t.
//
// The GPU recorder (engine/rendering/renderer.h, through the float conversion in
// engine/rendering/draw_constants.h) and the CPU reference (engine/reference/reference_renderer.h)
// both read only this, so what one draws the other can check.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <vector>

#include "engine/scene/mesh.h"
#include "engine/scene/mesh_parts.h"
#include "engine/scene/scene_params.h"

namespace engine {

/// A point light, in world space.
struct FrameLight {
    glm::dvec3 position{0.0};
    glm::dvec3 color{1.0};
};

/// A material: the object colour and the strengths (ka, kd, ks) and shininess of the model.
using FrameMaterial = Surface;

/// One draw: a range of the mesh's triangles in one material, or the lamp.
struct FrameDraw {
    uint32_t first_triangle = 0;  ///< the object's; the lamp draws its whole cube (make_cube)
    uint32_t triangle_count = 0;
    uint32_t material = 0;          ///< index into FrameDesc::materials (unused for the lamp)
    glm::dmat4 model{1.0};          ///< world space
    glm::dmat3 normal_matrix{1.0};  ///< cofactor·sign(det) of the model's 3×3
    bool lamp = false;              ///< the unlit lamp cube at lights[0], in the light's colour
};

/// Everything one frame draws. The object's draws come first, in part order, then the lamp's
/// (present when SceneParams::light.draw_lamp and the lamp is not too near the eye,
/// lamp_too_near; the GPU also leaves it out when it is outside the view).
struct FrameDesc {
    uint32_t width = 0;  ///< the image (or view region) the projection's aspect is made for
    uint32_t height = 0;
    glm::dmat4 view{1.0};  ///< camera-relative (no translation)
    glm::dmat4 proj{1.0};
    double near_plane = 0.0;
    double far_plane = 0.0;
    glm::dvec3 eye{0.0};             ///< world space
    std::vector<FrameLight> lights;  ///< one today (SceneParams has one light)
    std::vector<FrameMaterial> materials;
    std::vector<FrameDraw> draws;
    glm::dvec3 clear_color{0.0};
    Shading shading = Shading::kPhong;
    LightingModel lighting = LightingModel::kPhong;
    SpecularTint specular_tint = SpecularTint::kObject;
    bool two_sided = false;  ///< back faces drawn and lit with the flipped normal
    Mistake mistake = Mistake::kNone;
    Overlays overlays;  ///< lines over the object (engine/rendering/overlay_renderer.h)
    Terms terms;        ///< the lighting terms drawn (`--terms`); the lamp is unlit either way
    /// The object's mesh is convex (is_convex of its kind, engine/scene/mesh.h): what the
    /// depth-free shortcut's single_coverage (engine/rendering/shortcuts.h) needs of the mesh.
    bool convex = false;

    glm::dmat4 view_proj() const { return proj * view; }
    /// The lamp's draw, or nullptr when the lamp is not drawn.
    const FrameDraw* lamp() const;
};

/// Fills `desc` for `params` at time t with one material and one draw per drawn part (`parts`,
/// engine/scene/mesh_parts.h), reusing its vectors' storage: a steady frame loop allocates nothing.
void describe_frame(FrameDesc& desc, const SceneParams& params, std::span<const DrawnPart> parts,
                    double t);
/// The frame of `params` at t drawing a mesh with `parts` and `triangle_count` triangles
/// (drawn_parts; no parts: one draw of the whole mesh in the scene's material).
FrameDesc describe_frame(const SceneParams& params, const std::vector<MeshPart>& parts,
                         size_t triangle_count, double t);
/// The frame of `params` at t drawing `mesh`.
FrameDesc describe_frame(const SceneParams& params, const Mesh& mesh, double t);

}  // namespace engine

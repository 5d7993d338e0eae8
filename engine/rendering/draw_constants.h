// engine/rendering/draw_constants.h — SceneParams into what the shaders receive: the per-frame
// set-up in double, then the push constants and the frame uniforms in float.
//
// This is where double becomes float, so it is where "finite as double, infinite as float" is
// decided: validate() bounds every input so that each value converted here is finite
// (engine/scene/scene_params.h, limits::), and what is not bounded is carried: the normal matrix
// is rescaled by a power of two before the cast (the shaders re-normalise, so its scale is
// free), and a shininess above FLT_MAX is sent as FLT_MAX (the lobe is the same: exp2(s·log2 x) is
// 0 below x = 1 and 1 at it for both).
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "engine/core/error.h"
#include "engine/rendering/shader_interface.h"
#include "engine/scene/mesh.h"
#include "engine/scene/mesh_parts.h"
#include "engine/scene/scene_params.h"

namespace engine {

/// The per-frame values both the GPU path and the CPU reference derive from SceneParams.
struct FrameSetup {
    glm::dmat4 model;          ///< world space
    glm::dmat3 normal_matrix;  ///< cofactor·sign(det) of the model's 3×3
    glm::dmat4 view;           ///< camera-relative (no translation)
    glm::dmat4 proj;
    glm::dvec3 eye;        ///< world space
    glm::dvec3 light_pos;  ///< world space, at time t
};
FrameSetup frame_setup(const SceneParams& params, double t);

/// The object's push constants: model relative to the camera (subtracted in double), the normal
/// matrix rescaled into float's range (to_gpu_normal_matrix), the scene's surface
/// (apply_surface; a material part's draw replaces it with its own).
DrawConstants object_constants(const SceneParams& params, const FrameSetup& setup);

/// Puts a draw's surface into its push constants: the colour in color.rgb, the specular strength
/// in color.a, the shininess (to_gpu_exponent) in normal_matrix[0].w (the slots the 128 bytes
/// had free; shaders/lighting.glsl reads them there).
void apply_surface(DrawConstants& constants, const Surface& surface);

/// The lamp's push constants: only its size and colour (lamp.vert adds the light position from the
/// frame uniforms, so a moving light does not change what is recorded).
DrawConstants lamp_constants(const SceneParams& params);

/// The frame's uniforms: camera-relative view-projection and light, light colour, material.
FrameUniforms frame_uniforms(const SceneParams& params, const FrameSetup& setup);

/// The shininess as the shaders receive it: clamped to FLT_MAX, same lobe.
float to_gpu_exponent(double shininess);

/// The normal matrix as the shaders receive it: scaled by a power of two so that its largest entry
/// is in [0.5, 1) (a zero matrix stays zero), so a cofactor of 1e40 or 1e-50 neither overflows nor
/// flushes to zero in float.
glm::mat3 to_gpu_normal_matrix(const glm::dmat3& normal_matrix);

/// Refuses a mesh with a coordinate beyond ±limits::kMaxCoordinate (an OBJ kept at its own size)
/// or a non-finite normal: beyond that bound, scaled and projected positions could overflow float
/// on the GPU. The error is about Param::kObjPath, with the bound as its limit.
Result<void> check_mesh_range(const Mesh& mesh);

/// Whether every float in the block is finite (tests, and asserts on the way to the GPU).
bool is_finite(const DrawConstants& constants);
bool is_finite(const FrameUniforms& uniforms);

}  // namespace engine

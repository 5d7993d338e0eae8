// engine/rendering/draw_constants.h — a FrameDesc (engine/scene/frame_desc.h, double) into what the
// shaders receive: the push constants and the frame uniforms in float.
//
// This is where double becomes float, so it is where "finite as double, infinite as float" is
// decided: validate() bounds every input so that each value converted here is finite
// (engine/scene/scene_params.h, limits::), and what is not bounded is carried: the normal matrix
// is rescaled by a power of two before the cast (the shaders re-normalise, so its scale is
// free), and a shininess above FLT_MAX is sent as FLT_MAX (the lobe is the same: exp2(s·log2 x) is
// 0 below x = 1 and 1 at it for both).
#pragma once

#include <glm/mat3x3.hpp>

#include "engine/core/error.h"
#include "engine/rendering/shader_interface.h"
#include "engine/scene/frame_desc.h"
#include "engine/scene/mesh.h"
#include "engine/scene/mesh_parts.h"

namespace engine {

/// An object draw's push constants: its model relative to the camera (subtracted in double), the
/// normal matrix rescaled into float's range (to_gpu_normal_matrix), its material's index.
DrawConstants object_constants(const FrameDesc& frame, const FrameDraw& draw);

/// The lamp's push constants: only its size (the 3×3 of its model); lamp.vert adds the light
/// position and lamp.frag takes the light's colour from the frame uniforms, so a moving light
/// does not change what is recorded.
DrawConstants lamp_constants(const FrameDraw& lamp);

/// A material as the shaders receive it (the shininess through to_gpu_exponent).
GpuMaterial to_gpu_material(const FrameMaterial& material);

/// The frame's uniforms: camera-relative view-projection, eye and lights, and the materials
/// (at most kMaxMaterials: check_material_count).
FrameUniforms frame_uniforms(const FrameDesc& frame);
/// The bytes of frame_uniforms() the shaders can read: the header, the lights and the frame's
/// materials (the rest of the array is never indexed).
size_t used_bytes(const FrameDesc& frame);

/// Refuses a model with more material parts than the frame block holds (kMaxMaterials); the
/// error is about Param::kObjPath, with the bound as its limit.
Result<void> check_material_count(size_t parts);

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

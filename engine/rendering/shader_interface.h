// engine/rendering/shader_interface.h — C++ mirrors of the blocks in shaders/lighting.glsl.
//
// The static_asserts pin every offset to the GLSL layout (push constants std430, the frame block
// std140); a change on one side that is not made on the other fails to compile. Every field is
// named; the only unnamed bytes are the padding the layouts require.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>

namespace engine {

/// layout(push_constant, std430) uniform DrawConstants — per draw.
struct DrawConstants {
    glm::mat4 model;  ///< model space -> camera-relative world
    /// The normal matrix, a mat3: std430 puts its columns 16 bytes apart (.w is that padding).
    glm::vec4 normal_matrix[3];
    uint32_t material = 0;  ///< index into FrameUniforms::materials (the lamp has none)
    uint32_t padding[3] = {};
};
static_assert(offsetof(DrawConstants, model) == 0);
static_assert(offsetof(DrawConstants, normal_matrix) == 64);
static_assert(offsetof(DrawConstants, material) == 112);
static_assert(sizeof(DrawConstants) == 128, "128 bytes is the guaranteed maxPushConstantsSize");

/// struct Light of lighting.glsl (std140: each vec3 starts a 16-byte slot).
struct GpuLight {
    alignas(16) glm::vec3 position;  ///< camera-relative
    alignas(16) glm::vec3 color;
};
static_assert(offsetof(GpuLight, position) == 0);
static_assert(offsetof(GpuLight, color) == 16);
static_assert(sizeof(GpuLight) == 32);

/// struct Material of lighting.glsl (std140: ka fills the vec3's last 4 bytes).
struct GpuMaterial {
    glm::vec3 color;  ///< object colour
    float ka = 0.0f;
    float kd = 0.0f;
    float ks = 0.0f;
    float shininess = 0.0f;  ///< to_gpu_exponent
    float padding = 0.0f;
};
static_assert(offsetof(GpuMaterial, color) == 0);
static_assert(offsetof(GpuMaterial, ka) == 12);
static_assert(offsetof(GpuMaterial, kd) == 16);
static_assert(offsetof(GpuMaterial, ks) == 20);
static_assert(offsetof(GpuMaterial, shininess) == 24);
static_assert(sizeof(GpuMaterial) == 32);

/// kMaxLights and kMaxMaterials of lighting.glsl: the arrays' sizes in the frame block.
inline constexpr uint32_t kMaxLights = 1;
/// 256 materials keep the block (8.3 KiB) under the 16 KiB maxUniformBufferRange every device
/// has; a model with more material parts is refused (check_material_count).
inline constexpr uint32_t kMaxMaterials = 256;

/// layout(set = 0, binding = 0, std140) uniform FrameUniforms — per frame.
struct FrameUniforms {
    glm::mat4 view_proj;  ///< camera-relative world -> clip
    glm::vec3 view_pos;   ///< camera-relative eye (the origin)
    int32_t light_count = 0;
    /// The world-space light position taken for a view-space one, in camera-relative world
    /// space (transpose(view) · world light): what the view-space-mix mistake lights with.
    alignas(16) glm::vec3 view_space_light;
    alignas(16) GpuLight lights[kMaxLights];
    GpuMaterial materials[kMaxMaterials];
};
static_assert(offsetof(FrameUniforms, view_proj) == 0);
static_assert(offsetof(FrameUniforms, view_pos) == 64);
static_assert(offsetof(FrameUniforms, light_count) == 76);
static_assert(offsetof(FrameUniforms, view_space_light) == 80);
static_assert(offsetof(FrameUniforms, lights) == 96);
static_assert(offsetof(FrameUniforms, materials) == 96 + 32 * kMaxLights);
static_assert(sizeof(FrameUniforms) == 96 + 32 * kMaxLights + 32 * kMaxMaterials);

/// Specialization constant ids of lighting.glsl: a term whose strength is 0 is compiled out.
/// kSpecTwoSided: back faces are drawn and lit with the flipped normal. kSpecMistake (an int,
/// shaders/mistakes.glsl): the classic mistake drawn, 0 for none. kSpecBlinnPhong: the
/// Blinn-Phong model; kSpecLightTint: the highlight in the light's colour.
enum SpecConstant : uint32_t {
    kSpecAmbient = 0,
    kSpecDiffuse = 1,
    kSpecSpecular = 2,
    kSpecTwoSided = 3,
    kSpecMistake = 4,
    kSpecBlinnPhong = 5,
    kSpecLightTint = 6,
    /// The probe variants' output (shaders/probe.glsl, ProbeOutput); apart from the others, so
    /// that constants added for the shading itself keep their consecutive ids.
    kSpecProbeOutput = 16
};

}  // namespace engine

// engine/rendering/shader_interface.h — C++ mirrors of the blocks in shaders/lighting.glsl.
//
// The static_asserts pin every offset to the GLSL layout (push constants std430, the frame block
// std140); a change on one side that is not made on the other fails to compile.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>

namespace engine {

/// layout(push_constant, std430) uniform DrawConstants — per draw.
struct DrawConstants {
    glm::mat4 model;  ///< model space -> camera-relative world
    /// Columns of the normal matrix (mat3 columns are 16 bytes apart); [0].w: the draw's shininess.
    glm::vec4 normal_matrix[3];
    /// The draw's object colour (rgb) and specular strength (a); the lamp's is the light colour.
    glm::vec4 color;
};
static_assert(offsetof(DrawConstants, model) == 0);
static_assert(offsetof(DrawConstants, normal_matrix) == 64);
static_assert(offsetof(DrawConstants, color) == 112);
static_assert(sizeof(DrawConstants) == 128, "128 bytes is the guaranteed maxPushConstantsSize");

/// layout(set = 0, binding = 0, std140) uniform FrameUniforms — per frame.
struct FrameUniforms {
    glm::mat4 view_proj;  ///< camera-relative world -> clip
    glm::vec4 light_pos;  ///< camera-relative
    glm::vec4 light_color;
    glm::vec4
        material;  ///< ambient, diffuse, specular, shininess (the draws carry their own ks, s)
    glm::vec4 view_pos;  ///< camera-relative eye (the origin)
    /// The world-space light position taken for a view-space one, in camera-relative world
    /// space (transpose(view) · world light): what the view-space-mix mistake lights with.
    glm::vec4 view_space_light;
};
static_assert(offsetof(FrameUniforms, view_proj) == 0);
static_assert(offsetof(FrameUniforms, light_pos) == 64);
static_assert(offsetof(FrameUniforms, light_color) == 80);
static_assert(offsetof(FrameUniforms, material) == 96);
static_assert(offsetof(FrameUniforms, view_pos) == 112);
static_assert(offsetof(FrameUniforms, view_space_light) == 128);
static_assert(sizeof(FrameUniforms) == 144);

/// Specialization constant ids of lighting.glsl: a term whose strength is 0 is compiled out.
/// kSpecTwoSided: back faces are drawn and lit with the flipped normal. kSpecMistake (an int,
/// shaders/mistakes.glsl): the classic mistake drawn, 0 for none.
enum SpecConstant : uint32_t {
    kSpecAmbient = 0,
    kSpecDiffuse = 1,
    kSpecSpecular = 2,
    kSpecTwoSided = 3,
    kSpecMistake = 4
};

}  // namespace engine

// engine/core/graphics_pipeline.h — shader modules from embedded SPIR-V, and the one graphics
// pipeline shape vkshade uses, described by a plain value before it is built.
//
// Every vkshade pipeline draws filled triangle lists at one sample, with viewport and scissor set
// per command buffer and no blending; they differ in their shaders, vertex input, culling and
// depth test. The Phong, Gouraud and lamp pipelines (engine/rendering/pipelines.cpp) and the
// split and difference views' composite (engine/view/composite.cpp) are built here; the overlays'
// pipeline (engine/rendering/overlay_renderer.cpp) draws line lists.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>

#include "engine/core/error.h"
#include "engine/core/handle.h"

namespace engine {

/// A shader module over `code` (SPIR-V words embedded by cmake/Shaders.cmake). `name` goes into
/// the error: "vkCreateShaderModule (composite) failed: ...".
Result<ShaderModuleHandle> create_shader_module(VkDevice device, std::span<const uint32_t> code,
                                                const char* name);

struct GraphicsPipelineDesc {
    const char* name = "pipeline";  ///< in the error: "vkCreateGraphicsPipelines (lamp) failed"
    VkShaderModule vertex = VK_NULL_HANDLE;
    VkShaderModule fragment = VK_NULL_HANDLE;
    const VkSpecializationInfo* specialization = nullptr;  ///< both stages, or none
    /// No vertex buffers (a full-screen triangle made in the shader) when empty.
    std::span<const VkVertexInputBindingDescription> bindings;
    std::span<const VkVertexInputAttributeDescription> attributes;
    /// Triangle lists; the overlays (engine/rendering/overlay_renderer.h) draw line lists.
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkCullModeFlags cull = VK_CULL_MODE_NONE;
    VkFrontFace front_face = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    bool depth_test = false;  ///< test and write depth with LESS
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkRenderPass render_pass = VK_NULL_HANDLE;  ///< subpass 0
    VkPipelineCache cache = VK_NULL_HANDLE;
};

Result<PipelineHandle> create_graphics_pipeline(VkDevice device, const GraphicsPipelineDesc& desc);

}  // namespace engine

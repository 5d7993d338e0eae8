// engine/core/pipeline_layout.h — descriptor set layouts, pipeline layouts, descriptor pools and
// their sets: the resource interface of a pipeline, built from plain values.
//
// The lighting pipelines (engine/rendering/pipelines.cpp, renderer.cpp), the compare views'
// composite (engine/view/composite.cpp) and the viewer's ImGui pool all build theirs here. `call`
// names the Vulkan call in errors, with what it was for: "vkCreateDescriptorPool (composite)".
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/handle.h"

namespace engine {

Result<DescriptorSetLayoutHandle> create_set_layout(
    VkDevice device, std::span<const VkDescriptorSetLayoutBinding> bindings,
    const char* call = "vkCreateDescriptorSetLayout");

/// A layout of one descriptor set and at most one push-constant range.
Result<PipelineLayoutHandle> create_pipeline_layout(
    VkDevice device, VkDescriptorSetLayout set_layout,
    std::optional<VkPushConstantRange> push_constants, const char* call = "vkCreatePipelineLayout");

Result<DescriptorPoolHandle> create_descriptor_pool(VkDevice device,
                                                    std::span<const VkDescriptorPoolSize> sizes,
                                                    uint32_t max_sets,
                                                    VkDescriptorPoolCreateFlags flags = 0,
                                                    const char* call = "vkCreateDescriptorPool");

/// `count` sets of `layout` from `pool` (freed with the pool).
Result<std::vector<VkDescriptorSet>> allocate_descriptor_sets(
    VkDevice device, VkDescriptorPool pool, VkDescriptorSetLayout layout, uint32_t count,
    const char* call = "vkAllocateDescriptorSets");

/// Points binding `binding` of `set` at the first `bytes` of uniform buffer `buffer`. The set must
/// not be in use by a pending command buffer.
void write_uniform_buffer(VkDevice device, VkDescriptorSet set, uint32_t binding, VkBuffer buffer,
                          VkDeviceSize bytes);

}  // namespace engine

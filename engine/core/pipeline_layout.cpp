// engine/core/pipeline_layout.cpp — set layouts, pipeline layouts, descriptor pools and sets.
#include "engine/core/pipeline_layout.h"

namespace engine {

Result<DescriptorSetLayoutHandle> create_set_layout(
    VkDevice device, std::span<const VkDescriptorSetLayoutBinding> bindings, const char* call) {
    VkDescriptorSetLayoutCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
    info.bindingCount = static_cast<uint32_t>(bindings.size());
    info.pBindings = bindings.data();
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    if (VkResult r = vkCreateDescriptorSetLayout(device, &info, nullptr, &layout);
        r != VK_SUCCESS) {
        return vk_fail(call, r);
    }
    return DescriptorSetLayoutHandle(device, layout);
}

Result<PipelineLayoutHandle> create_pipeline_layout(
    VkDevice device, VkDescriptorSetLayout set_layout,
    std::optional<VkPushConstantRange> push_constants, const char* call) {
    VkPipelineLayoutCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
    info.setLayoutCount = 1;
    info.pSetLayouts = &set_layout;
    info.pushConstantRangeCount = push_constants ? 1 : 0;
    info.pPushConstantRanges = push_constants ? &*push_constants : nullptr;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    if (VkResult r = vkCreatePipelineLayout(device, &info, nullptr, &layout); r != VK_SUCCESS) {
        return vk_fail(call, r);
    }
    return PipelineLayoutHandle(device, layout);
}

Result<DescriptorPoolHandle> create_descriptor_pool(VkDevice device,
                                                    std::span<const VkDescriptorPoolSize> sizes,
                                                    uint32_t max_sets,
                                                    VkDescriptorPoolCreateFlags flags,
                                                    const char* call) {
    VkDescriptorPoolCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
    info.flags = flags;
    info.maxSets = max_sets;
    info.poolSizeCount = static_cast<uint32_t>(sizes.size());
    info.pPoolSizes = sizes.data();
    VkDescriptorPool pool = VK_NULL_HANDLE;
    if (VkResult r = vkCreateDescriptorPool(device, &info, nullptr, &pool); r != VK_SUCCESS) {
        return vk_fail(call, r);
    }
    return DescriptorPoolHandle(device, pool);
}

Result<std::vector<VkDescriptorSet>> allocate_descriptor_sets(VkDevice device,
                                                              VkDescriptorPool pool,
                                                              VkDescriptorSetLayout layout,
                                                              uint32_t count, const char* call) {
    const std::vector<VkDescriptorSetLayout> layouts(count, layout);
    VkDescriptorSetAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
    alloc.descriptorPool = pool;
    alloc.descriptorSetCount = count;
    alloc.pSetLayouts = layouts.data();
    std::vector<VkDescriptorSet> sets(count);
    if (VkResult r = vkAllocateDescriptorSets(device, &alloc, sets.data()); r != VK_SUCCESS) {
        return vk_fail(call, r);
    }
    return sets;
}

void write_uniform_buffer(VkDevice device, VkDescriptorSet set, uint32_t binding, VkBuffer buffer,
                          VkDeviceSize bytes) {
    const VkDescriptorBufferInfo info{buffer, 0, bytes};
    VkWriteDescriptorSet write{};
    write.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    write.dstSet = set;
    write.dstBinding = binding;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    write.pBufferInfo = &info;
    vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
}

}  // namespace engine

// app/viewer/composite.cpp — sampler, descriptor sets and the full-screen pipeline.
#include "app/viewer/composite.h"

#include <array>
#include <span>

#include "engine/core/graphics_pipeline.h"
#include "shaders/composite.frag.h"
#include "shaders/composite.vert.h"

namespace viewer {

namespace {

engine::Result<engine::PipelineHandle> build_pipeline(VkDevice device, VkRenderPass pass,
                                                      VkPipelineLayout layout) {
    auto vert = engine::create_shader_module(device, kCompositeVert, "composite");
    auto frag = engine::create_shader_module(device, kCompositeFrag, "composite");
    if (!vert || !frag) {
        return std::unexpected(vert ? frag.error() : vert.error());
    }
    // A full-screen triangle made in the vertex shader: no vertex input, no culling, no depth.
    engine::GraphicsPipelineDesc desc;
    desc.name = "composite";
    desc.vertex = vert->get();
    desc.fragment = frag->get();
    desc.layout = layout;
    desc.render_pass = pass;
    return engine::create_graphics_pipeline(device, desc);
}

}  // namespace

engine::Result<Composite> Composite::create(const engine::Context& context,
                                            VkRenderPass render_pass, uint32_t slots) {
    Composite c;
    const VkDevice device = context.device();
    c.device_ = device;

    VkSamplerCreateInfo sampler_info{};
    sampler_info.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
    sampler_info.magFilter = VK_FILTER_NEAREST;
    sampler_info.minFilter = VK_FILTER_NEAREST;
    sampler_info.addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler_info.addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler_info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VkSampler sampler = VK_NULL_HANDLE;
    if (VkResult r = vkCreateSampler(device, &sampler_info, nullptr, &sampler); r != VK_SUCCESS) {
        return engine::vk_fail("vkCreateSampler", r);
    }
    c.sampler_ = engine::Handle<VkSampler, vkDestroySampler>(device, sampler);

    std::array<VkDescriptorSetLayoutBinding, 2> bindings{};
    for (uint32_t i = 0; i < 2; ++i) {
        bindings[i].binding = i;
        bindings[i].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        bindings[i].descriptorCount = 1;
        bindings[i].stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT;
    }
    VkDescriptorSetLayoutCreateInfo set_info{};
    set_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
    set_info.bindingCount = static_cast<uint32_t>(bindings.size());
    set_info.pBindings = bindings.data();
    VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
    if (VkResult r = vkCreateDescriptorSetLayout(device, &set_info, nullptr, &set_layout);
        r != VK_SUCCESS) {
        return engine::vk_fail("vkCreateDescriptorSetLayout (composite)", r);
    }
    c.set_layout_ = engine::DescriptorSetLayoutHandle(device, set_layout);

    VkPushConstantRange range{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(CompositeConstants)};
    VkPipelineLayoutCreateInfo layout_info{};
    layout_info.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
    layout_info.setLayoutCount = 1;
    layout_info.pSetLayouts = &set_layout;
    layout_info.pushConstantRangeCount = 1;
    layout_info.pPushConstantRanges = &range;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    if (VkResult r = vkCreatePipelineLayout(device, &layout_info, nullptr, &layout);
        r != VK_SUCCESS) {
        return engine::vk_fail("vkCreatePipelineLayout (composite)", r);
    }
    c.layout_ = engine::PipelineLayoutHandle(device, layout);
    auto pipeline = build_pipeline(device, render_pass, layout);
    if (!pipeline) {
        return std::unexpected(pipeline.error());
    }
    c.pipeline_ = std::move(*pipeline);

    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2 * slots};
    VkDescriptorPoolCreateInfo pool_info{};
    pool_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
    pool_info.maxSets = slots;
    pool_info.poolSizeCount = 1;
    pool_info.pPoolSizes = &size;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    if (VkResult r = vkCreateDescriptorPool(device, &pool_info, nullptr, &pool); r != VK_SUCCESS) {
        return engine::vk_fail("vkCreateDescriptorPool (composite)", r);
    }
    c.pool_ = engine::DescriptorPoolHandle(device, pool);
    const std::vector<VkDescriptorSetLayout> layouts(slots, set_layout);
    VkDescriptorSetAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
    alloc.descriptorPool = pool;
    alloc.descriptorSetCount = slots;
    alloc.pSetLayouts = layouts.data();
    c.sets_.resize(slots);
    if (VkResult r = vkAllocateDescriptorSets(device, &alloc, c.sets_.data()); r != VK_SUCCESS) {
        return engine::vk_fail("vkAllocateDescriptorSets (composite)", r);
    }
    return c;
}

void Composite::bind_images(uint32_t slot, VkImageView a, VkImageView b) {
    const std::array<VkDescriptorImageInfo, 2> images{
        VkDescriptorImageInfo{sampler_.get(), a, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
        VkDescriptorImageInfo{sampler_.get(), b, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}};
    std::array<VkWriteDescriptorSet, 2> writes{};
    for (uint32_t i = 0; i < 2; ++i) {
        writes[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
        writes[i].dstSet = sets_[slot];
        writes[i].dstBinding = i;
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        writes[i].pImageInfo = &images[i];
    }
    vkUpdateDescriptorSets(device_, static_cast<uint32_t>(writes.size()), writes.data(), 0,
                           nullptr);
}

void Composite::record(VkCommandBuffer cmd, uint32_t slot, VkExtent2D extent,
                       const CompositeConstants& constants) const {
    const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &sets_[slot],
                            0, nullptr);
    vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(constants),
                       &constants);
    vkCmdDraw(cmd, 3, 1, 0, 0);
}

const char* to_string(ViewMode mode) {
    switch (mode) {
        case ViewMode::kSingle:
            return "single";
        case ViewMode::kSplit:
            return "split";
        case ViewMode::kDifference:
            return "difference";
    }
    return "single";
}

}  // namespace viewer

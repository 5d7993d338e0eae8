// engine/view/composite.cpp — sampler, descriptor sets, annotation buffers and the pipeline.
#include "engine/view/composite.h"

#include <array>
#include <cstring>

#include "engine/core/graphics_pipeline.h"
#include "engine/core/pipeline_layout.h"
#include "engine/view/pair_layout.h"
#include "engine/view/terms_layout.h"
#include "shaders/composite.frag.h"
#include "shaders/composite.vert.h"

namespace engine::view {

namespace {

Result<PipelineHandle> build_pipeline(VkDevice device, VkRenderPass pass, VkPipelineLayout layout) {
    auto vert = create_shader_module(device, kCompositeVert, "composite");
    auto frag = create_shader_module(device, kCompositeFrag, "composite");
    if (!vert || !frag) {
        return std::unexpected(vert ? frag.error() : vert.error());
    }
    // A triangle over the viewport made in the vertex shader: no vertex input, no culling, no
    // depth.
    GraphicsPipelineDesc desc;
    desc.name = "composite";
    desc.vertex = vert->get();
    desc.fragment = frag->get();
    desc.layout = layout;
    desc.render_pass = pass;
    return create_graphics_pipeline(device, desc);
}

Result<Handle<VkSampler, vkDestroySampler>> create_sampler(VkDevice device) {
    VkSamplerCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
    info.magFilter = VK_FILTER_NEAREST;
    info.minFilter = VK_FILTER_NEAREST;
    info.addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    info.addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VkSampler sampler = VK_NULL_HANDLE;
    if (VkResult r = vkCreateSampler(device, &info, nullptr, &sampler); r != VK_SUCCESS) {
        return vk_fail("vkCreateSampler", r);
    }
    return Handle<VkSampler, vkDestroySampler>(device, sampler);
}

// The images a, b (binding 0, 1), the annotations (2), the terms view's c and d (3, 4).
constexpr uint32_t kImages = 4;
constexpr std::array<VkDescriptorSetLayoutBinding, 5> kBindings{{
    {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
    {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
    {2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
    {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
    {4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
}};

}  // namespace

Result<Composite> Composite::create(const Context& context, VkRenderPass render_pass,
                                    uint32_t slots) {
    Composite c;
    const VkDevice device = context.device();
    c.device_ = device;
    auto sampler = create_sampler(device);
    if (!sampler) {
        return std::unexpected(sampler.error());
    }
    c.sampler_ = std::move(*sampler);
    auto set_layout =
        create_set_layout(device, kBindings, "vkCreateDescriptorSetLayout (composite)");
    if (!set_layout) {
        return std::unexpected(set_layout.error());
    }
    c.set_layout_ = std::move(*set_layout);
    const VkPushConstantRange range{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(CompositeConstants)};
    auto layout = create_pipeline_layout(device, c.set_layout_.get(), range,
                                         "vkCreatePipelineLayout (composite)");
    if (!layout) {
        return std::unexpected(layout.error());
    }
    c.layout_ = std::move(*layout);
    auto pipeline = build_pipeline(device, render_pass, c.layout_.get());
    if (!pipeline) {
        return std::unexpected(pipeline.error());
    }
    c.pipeline_ = std::move(*pipeline);
    const std::array<VkDescriptorPoolSize, 2> sizes{
        VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kImages * slots},
        VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, slots}};
    auto pool =
        create_descriptor_pool(device, sizes, slots, 0, "vkCreateDescriptorPool (composite)");
    if (!pool) {
        return std::unexpected(pool.error());
    }
    c.pool_ = std::move(*pool);
    auto sets = allocate_descriptor_sets(device, c.pool_.get(), c.set_layout_.get(), slots,
                                         "vkAllocateDescriptorSets (composite)");
    if (!sets) {
        return std::unexpected(sets.error());
    }
    c.sets_ = std::move(*sets);
    if (auto buffers = c.create_annotation_buffers(context); !buffers) {
        return std::unexpected(buffers.error());
    }
    return c;
}

Result<void> Composite::create_annotation_buffers(const Context& context) {
    for (VkDescriptorSet set : sets_) {
        auto buffer = Buffer::create(context, sizeof(AnnotationBlock),
                                     VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::kUpload);
        if (!buffer) {
            return std::unexpected(buffer.error());
        }
        write_uniform_buffer(device_, set, 2, buffer->get(), sizeof(AnnotationBlock));
        annotations_.push_back(std::move(*buffer));
    }
    return {};
}

void Composite::bind_images(uint32_t slot, VkImageView a, VkImageView b) {
    bind_images(slot, a, b, a, a);
}

void Composite::bind_images(uint32_t slot, VkImageView a, VkImageView b, VkImageView c,
                            VkImageView d) {
    const std::array<VkImageView, kImages> views{a, b, c, d};
    const std::array<uint32_t, kImages> bindings{0, 1, 3, 4};
    std::array<VkDescriptorImageInfo, kImages> images{};
    std::array<VkWriteDescriptorSet, kImages> writes{};
    for (uint32_t i = 0; i < kImages; ++i) {
        images[i] = {sampler_.get(), views[i], VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        writes[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
        writes[i].dstSet = sets_[slot];
        writes[i].dstBinding = bindings[i];
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        writes[i].pImageInfo = &images[i];
    }
    vkUpdateDescriptorSets(device_, static_cast<uint32_t>(writes.size()), writes.data(), 0,
                           nullptr);
}

void Composite::record(VkCommandBuffer cmd, uint32_t slot, VkRect2D region,
                       const ViewSettings& settings, bool srgb) {
    const AnnotationBlock block = annotate(settings, region.extent.width, region.extent.height);
    std::memcpy(annotations_[slot].mapped(), &block, sizeof(block));
    CompositeConstants constants;
    constants.mode = static_cast<int32_t>(settings.mode);
    constants.srgb = srgb ? 1 : 0;
    constants.split_x = settings.split * float(region.extent.width);
    constants.full_scale = settings.diff_scale;
    constants.origin_x = region.offset.x;
    constants.origin_y = region.offset.y;
    if (settings.mode == ViewMode::kPair) {
        const PairLayout pair = pair_layout(region.extent.width, region.extent.height);
        constants.pair_width = static_cast<int32_t>(pair.image_width);
        constants.pair_height = static_cast<int32_t>(pair.image_height);
        constants.pair_left_x = pair.left.x0;
        constants.pair_left_y = pair.left.y0;
        constants.pair_right_x = pair.right.x0;
        constants.pair_right_y = pair.right.y0;
    } else if (settings.mode == ViewMode::kTerms) {
        const TermsLayout terms = terms_layout(region.extent.width, region.extent.height);
        constants.pair_width = static_cast<int32_t>(terms.image_width);
        constants.pair_height = static_cast<int32_t>(terms.image_height);
        constants.pair_right_x = terms.cells[3].x0;
        constants.pair_right_y = terms.cells[3].y0;
    }
    const VkViewport viewport{float(region.offset.x),
                              float(region.offset.y),
                              float(region.extent.width),
                              float(region.extent.height),
                              0.0f,
                              1.0f};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &region);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &sets_[slot],
                            0, nullptr);
    vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(constants),
                       &constants);
    vkCmdDraw(cmd, 3, 1, 0, 0);
}

}  // namespace engine::view

// app/viewer/scene_targets.cpp — the scene render pass, float targets and their read-back.
#include "app/viewer/scene_targets.h"

#include <array>
#include <cstring>

#include "engine/core/render_pass.h"

namespace viewer {

engine::Result<engine::RenderPassHandle> create_scene_pass(const engine::Context& context,
                                                           VkFormat depth_format) {
    engine::RenderPassDesc desc;
    desc.name = "scene";
    desc.color_format = kSceneFormat;
    desc.depth_format = depth_format;
    desc.color_final_layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    // Before: the same frame slot's previous composite read the colour (its fence was waited, but
    // the layout transition from UNDEFINED must still come after that read). After: the
    // composite's fragment shader samples it.
    desc.before = {VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, 0};
    desc.after = {VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT};
    return engine::create_render_pass(context, desc);
}

namespace {

void transition(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to,
                VkPipelineStageFlags src_stage, VkAccessFlags src_access,
                VkPipelineStageFlags dst_stage, VkAccessFlags dst_access) {
    VkImageMemoryBarrier b{};
    b.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER;
    b.srcAccessMask = src_access;
    b.dstAccessMask = dst_access;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdPipelineBarrier(cmd, src_stage, dst_stage, 0, 0, nullptr, 0, nullptr, 1, &b);
}

}  // namespace

engine::Result<SceneTarget> SceneTarget::create(const engine::Context& context, VkRenderPass pass,
                                                VkFormat depth_format, VkExtent2D extent) {
    SceneTarget t;
    auto color =
        engine::GpuImage::create(context, kSceneFormat, extent,
                                 VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                     VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                 VK_IMAGE_ASPECT_COLOR_BIT);
    if (!color) {
        return std::unexpected(color.error());
    }
    t.color_ = std::move(*color);
    auto depth = engine::GpuImage::create(context, depth_format, extent,
                                          VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                                          VK_IMAGE_ASPECT_DEPTH_BIT);
    if (!depth) {
        return std::unexpected(depth.error());
    }
    t.depth_ = std::move(*depth);
    const std::array<VkImageView, 2> views{t.color_.view(), t.depth_.view()};
    VkFramebufferCreateInfo fb{};
    fb.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
    fb.renderPass = pass;
    fb.attachmentCount = static_cast<uint32_t>(views.size());
    fb.pAttachments = views.data();
    fb.width = extent.width;
    fb.height = extent.height;
    fb.layers = 1;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    if (VkResult r = vkCreateFramebuffer(context.device(), &fb, nullptr, &framebuffer);
        r != VK_SUCCESS) {
        return engine::vk_fail("vkCreateFramebuffer (scene)", r);
    }
    t.framebuffer_ = engine::FramebufferHandle(context.device(), framebuffer);
    // The composite's descriptor set names both images even when a view draws only one, and the
    // validation layer checks the layout of every image a shader can read: start them readable.
    VkImage image = t.color_.image();
    auto ready = context.submit_and_wait([&](VkCommandBuffer cmd) {
        transition(cmd, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                   VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
                   VK_ACCESS_SHADER_READ_BIT);
    });
    if (!ready) {
        return std::unexpected(ready.error());
    }
    return t;
}

engine::Result<engine::ImageRgba32f> SceneTarget::read_back(const engine::Context& context) const {
    const VkExtent2D e = extent();
    const VkDeviceSize bytes = VkDeviceSize{e.width} * e.height * 16;
    auto buffer = engine::Buffer::create(context, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                         engine::MemoryUse::kReadback);
    if (!buffer) {
        return std::unexpected(buffer.error());
    }
    VkImage image = color_.image();
    auto done = context.submit_and_wait([&](VkCommandBuffer cmd) {
        transition(cmd, image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                   VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, 0,
                   VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {e.width, e.height, 1};
        vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer->get(), 1,
                               &region);
        transition(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT, 0,
                   VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
        // Device writes become visible to the host only through this barrier.
        VkMemoryBarrier host{};
        host.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
        host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1,
                             &host, 0, nullptr, 0, nullptr);
    });
    if (!done) {
        return std::unexpected(done.error());
    }
    if (auto r = buffer->invalidate(); !r) {
        return std::unexpected(r.error());
    }
    engine::ImageRgba32f out;
    out.width = e.width;
    out.height = e.height;
    out.pixels.resize(size_t{e.width} * e.height);
    std::memcpy(out.pixels.data(), buffer->mapped(), bytes);
    return out;
}

}  // namespace viewer

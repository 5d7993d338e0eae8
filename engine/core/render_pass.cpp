// engine/core/render_pass.cpp — one-subpass render passes from a RenderPassDesc.
#include "engine/core/render_pass.h"

#include <array>
#include <string>

namespace engine {
namespace {

VkAttachmentDescription attachment(VkFormat format, VkAttachmentLoadOp load,
                                   VkAttachmentStoreOp store, VkImageLayout final_layout,
                                   VkImageLayout initial_layout = VK_IMAGE_LAYOUT_UNDEFINED) {
    VkAttachmentDescription a{};
    a.format = format;
    a.samples = VK_SAMPLE_COUNT_1_BIT;
    a.loadOp = load;
    a.storeOp = store;
    a.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    a.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    a.initialLayout = initial_layout;  // UNDEFINED: the pass clears or overwrites it all
    a.finalLayout = final_layout;
    return a;
}

// Before the pass: whoever used the colour last (and, with depth, the previous frame's depth
// writes: the depth image is shared by the frames in flight) comes before this pass's writes.
VkSubpassDependency dependency_before(const RenderPassDesc& desc, bool depth) {
    VkSubpassDependency d{};
    d.srcSubpass = VK_SUBPASS_EXTERNAL;
    d.dstSubpass = 0;
    d.srcStageMask = desc.before.stages;
    d.srcAccessMask = desc.before.access;
    d.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    d.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    if (desc.color_load == VK_ATTACHMENT_LOAD_OP_LOAD || desc.color_load_dependency) {
        // The kept colour: the previous pass's writes come before this pass's load.
        d.srcStageMask |= VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
        d.srcAccessMask |= VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
        d.dstAccessMask |= VK_ACCESS_COLOR_ATTACHMENT_READ_BIT;
    }
    if (depth) {
        d.srcStageMask |= VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
        d.srcAccessMask |= VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
        d.dstStageMask |=
            VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
        d.dstAccessMask |= VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                           VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    }
    return d;
}

// After the pass: the colour writes come before whoever reads the colour next.
VkSubpassDependency dependency_after(const RenderPassDesc& desc) {
    VkSubpassDependency d{};
    d.srcSubpass = 0;
    d.dstSubpass = VK_SUBPASS_EXTERNAL;
    d.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    d.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    d.dstStageMask = desc.after.stages;
    d.dstAccessMask = desc.after.access;
    return d;
}

}  // namespace

Result<RenderPassHandle> create_render_pass(const Context& context, const RenderPassDesc& desc) {
    const bool depth = desc.depth_format != VK_FORMAT_UNDEFINED;
    std::array<VkAttachmentDescription, 2> attachments = {
        attachment(desc.color_format, desc.color_load, VK_ATTACHMENT_STORE_OP_STORE,
                   desc.color_final_layout, desc.color_initial_layout),
        attachment(desc.depth_format, desc.depth_load, VK_ATTACHMENT_STORE_OP_DONT_CARE,
                   VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL)};

    const VkAttachmentReference color_ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    const VkAttachmentReference depth_ref{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &color_ref;
    subpass.pDepthStencilAttachment = depth ? &depth_ref : nullptr;

    std::array<VkSubpassDependency, 2> deps = {dependency_before(desc, depth),
                                               dependency_after(desc)};
    const uint32_t dependency_count = desc.after.stages != 0 ? 2 : 1;

    VkRenderPassCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
    info.attachmentCount = depth ? 2 : 1;
    info.pAttachments = attachments.data();
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    info.dependencyCount = dependency_count;
    info.pDependencies = deps.data();
    VkRenderPass pass = VK_NULL_HANDLE;
    if (VkResult r = vkCreateRenderPass(context.device(), &info, nullptr, &pass); r != VK_SUCCESS) {
        return vk_fail(("vkCreateRenderPass (" + std::string(desc.name) + ")").c_str(), r);
    }
    return RenderPassHandle(context.device(), pass);
}

Result<FramebufferHandle> create_framebuffer(VkDevice device, VkRenderPass pass,
                                             std::span<const VkImageView> attachments,
                                             VkExtent2D extent, const char* name) {
    VkFramebufferCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
    info.renderPass = pass;
    info.attachmentCount = static_cast<uint32_t>(attachments.size());
    info.pAttachments = attachments.data();
    info.width = extent.width;
    info.height = extent.height;
    info.layers = 1;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    if (VkResult r = vkCreateFramebuffer(device, &info, nullptr, &framebuffer); r != VK_SUCCESS) {
        return vk_fail((std::string("vkCreateFramebuffer (") + name + ")").c_str(), r);
    }
    return FramebufferHandle(device, framebuffer);
}

}  // namespace engine

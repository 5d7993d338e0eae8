// engine/core/render_pass.h — every render pass vkshade makes: one subpass, one colour attachment,
// an optional depth attachment, described by a plain value before it is built.
//
// The offscreen target, the viewer's float scene targets and the window all differ only in
// formats, what happens to the colour at load, its final layout, and who touches the colour
// before and after the pass; the subpass and its dependencies are derived from those.
#pragma once

#include <vulkan/vulkan.h>

#include <span>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/handle.h"

namespace engine {

/// The stages and accesses of the commands outside the pass that use its colour attachment.
struct AttachmentUse {
    VkPipelineStageFlags stages = 0;  ///< 0: no dependency on that side
    VkAccessFlags access = 0;
};

struct RenderPassDesc {
    const char* name = "render pass";  ///< in the error: "vkCreateRenderPass (window) failed"
    VkFormat color_format = VK_FORMAT_UNDEFINED;
    VkFormat depth_format = VK_FORMAT_UNDEFINED;  ///< UNDEFINED: no depth attachment
    VkAttachmentLoadOp color_load = VK_ATTACHMENT_LOAD_OP_CLEAR;
    /// CLEAR, or DONT_CARE for a twin pass whose frames draw without a depth test (it stays
    /// compatible with the CLEAR pass: load operations do not enter compatibility).
    VkAttachmentLoadOp depth_load = VK_ATTACHMENT_LOAD_OP_CLEAR;
    VkImageLayout color_final_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    /// With color_load LOAD: the layout the previous pass left the colour in (its contents are
    /// kept, and its writes come before this pass's reads); otherwise UNDEFINED.
    VkImageLayout color_initial_layout = VK_IMAGE_LAYOUT_UNDEFINED;
    /// The dependency a colour-loading pass needs (the previous colour writes before this pass's
    /// reads), also on a pass that clears: passes that differ in their dependencies are not
    /// compatible, and a colour-kept twin must be compatible with the clearing pass.
    bool color_load_dependency = false;
    /// Who used the colour before the pass (a read-back copy, a composite's sampling, the
    /// presentation engine through the acquire semaphore's wait stage). The layout transition
    /// from UNDEFINED waits for it. With depth, the previous frame's depth writes are waited too.
    AttachmentUse before;
    /// Who reads the colour after the pass (the copy, a sampler); 0 stages where an external
    /// mechanism orders it (presentation waits on a semaphore).
    AttachmentUse after;
};

/// Builds `desc`: the colour is stored; depth, when present, is loaded as desc.depth_load says
/// and not stored.
Result<RenderPassHandle> create_render_pass(const Context& context, const RenderPassDesc& desc);

/// A framebuffer of `pass` over `attachments` (colour, then depth when the pass has one).
/// `name` goes into the error: "vkCreateFramebuffer (scene) failed: ...".
Result<FramebufferHandle> create_framebuffer(VkDevice device, VkRenderPass pass,
                                             std::span<const VkImageView> attachments,
                                             VkExtent2D extent, const char* name);

}  // namespace engine

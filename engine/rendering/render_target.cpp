// engine/rendering/render_target.cpp — offscreen attachments, their render pass and framebuffer,
// and the read-back copy.
#include "engine/rendering/render_target.h"

#include <array>
#include <cstring>
#include <string>

namespace engine {

VkFormat vk_format(ColorFormat format) {
    switch (format) {
        case ColorFormat::kRgba8Unorm:
            return VK_FORMAT_R8G8B8A8_UNORM;
        case ColorFormat::kRgba8Srgb:
            return VK_FORMAT_R8G8B8A8_SRGB;
        case ColorFormat::kRgba32f:
            return VK_FORMAT_R32G32B32A32_SFLOAT;
    }
    return VK_FORMAT_UNDEFINED;
}

uint32_t bytes_per_pixel(ColorFormat format) {
    return format == ColorFormat::kRgba32f ? 16 : 4;
}

namespace {

/// The offscreen pass: colour left for the copy into the read-back buffer, depth discarded.
RenderPassDesc offscreen_pass(ColorFormat format, VkFormat depth_format) {
    RenderPassDesc pass_desc;
    pass_desc.name = "offscreen";
    pass_desc.color_format = vk_format(format);
    pass_desc.depth_format = depth_format;
    pass_desc.color_final_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    // The previous frame's copy into the read-back buffer read the colour image; this frame's
    // copy reads it after the pass.
    pass_desc.before = {
        VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, 0};
    pass_desc.after = {VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT};
    pass_desc.color_load_dependency = true;  // the same as its colour-kept twin's
    return pass_desc;
}

}  // namespace

Result<RenderTarget> RenderTarget::create(const Context& context, ColorFormat format,
                                          uint32_t width, uint32_t height) {
    const uint32_t limit = context.limits().maxImageDimension2D;
    if (width == 0 || height == 0 || width > limit || height > limit) {
        return fail_input(Param::kImageSize,
                          std::to_string(width) + "x" + std::to_string(height) +
                              ": each side must be between 1 and the device's maximum image "
                              "size " +
                              std::to_string(limit),
                          double(limit));
    }
    RenderTarget target;
    target.format_ = format;
    const VkExtent2D extent{width, height};
    auto color =
        GpuImage::create(context, vk_format(format), extent,
                         VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                         VK_IMAGE_ASPECT_COLOR_BIT);
    if (!color) {
        return std::unexpected(color.error());
    }
    target.color_ = std::move(*color);
    auto depth_format = choose_depth_format(context);
    if (!depth_format) {
        return std::unexpected(depth_format.error());
    }
    auto depth =
        GpuImage::create(context, *depth_format, extent,
                         VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
    if (!depth) {
        return std::unexpected(depth.error());
    }
    target.depth_ = std::move(*depth);
    auto pass = create_render_pass(context, offscreen_pass(format, *depth_format));
    if (!pass) {
        return std::unexpected(pass.error());
    }
    target.render_pass_ = std::move(*pass);
    RenderPassDesc depth_free = offscreen_pass(format, *depth_format);
    depth_free.name = "offscreen, depth-free";
    depth_free.depth_load = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    auto free_pass = create_render_pass(context, depth_free);
    if (!free_pass) {
        return std::unexpected(free_pass.error());
    }
    target.depth_free_pass_ = std::move(*free_pass);
    RenderPassDesc kept = depth_free;
    kept.name = "offscreen, depth-free, colour kept";
    kept.color_load = VK_ATTACHMENT_LOAD_OP_LOAD;
    kept.color_initial_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;  // offscreen_pass's final
    auto kept_pass = create_render_pass(context, kept);
    if (!kept_pass) {
        return std::unexpected(kept_pass.error());
    }
    target.kept_colour_pass_ = std::move(*kept_pass);

    const std::array<VkImageView, 2> views{target.color_.view(), target.depth_.view()};
    VkFramebufferCreateInfo fb{};
    fb.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
    fb.renderPass = target.render_pass_.get();
    fb.attachmentCount = static_cast<uint32_t>(views.size());
    fb.pAttachments = views.data();
    fb.width = width;
    fb.height = height;
    fb.layers = 1;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    if (VkResult r = vkCreateFramebuffer(context.device(), &fb, nullptr, &framebuffer);
        r != VK_SUCCESS) {
        return vk_fail("vkCreateFramebuffer", r);
    }
    target.framebuffer_ = FramebufferHandle(context.device(), framebuffer);
    return target;
}

VkDeviceSize RenderTarget::image_bytes() const {
    const VkExtent2D e = extent();
    return VkDeviceSize{e.width} * e.height * bytes_per_pixel(format_);
}

void RenderTarget::record_copy_to(VkCommandBuffer cmd, const Buffer& buffer) const {
    VkBufferImageCopy region{};
    region.bufferOffset = 0;
    region.bufferRowLength = 0;  // tightly packed
    region.bufferImageHeight = 0;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent().width, extent().height, 1};
    vkCmdCopyImageToBuffer(cmd, color_.image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer.get(),
                           1, &region);
    buffer.record_transfer_to_host(cmd);
}

Result<ImageRgba32f> RenderTarget::read_rgba32f(const Buffer& buffer) const {
    if (format_ != ColorFormat::kRgba32f) {
        return fail(Error::Kind::kVulkan, "read_rgba32f needs an RGBA32F render target");
    }
    if (auto r = buffer.invalidate(); !r) {
        return std::unexpected(r.error());
    }
    ImageRgba32f image;
    image.width = extent().width;
    image.height = extent().height;
    image.pixels.resize(size_t{image.width} * image.height);
    std::memcpy(image.pixels.data(), buffer.mapped(), image_bytes());
    return image;
}

Result<ImageRgba8> RenderTarget::read_rgba8(const Buffer& buffer) const {
    if (format_ == ColorFormat::kRgba32f) {
        return fail(Error::Kind::kVulkan, "read_rgba8 needs an 8-bit render target");
    }
    if (auto r = buffer.invalidate(); !r) {
        return std::unexpected(r.error());
    }
    ImageRgba8 image;
    image.width = extent().width;
    image.height = extent().height;
    image.bytes.resize(image_bytes());
    std::memcpy(image.bytes.data(), buffer.mapped(), image_bytes());
    return image;
}

}  // namespace engine

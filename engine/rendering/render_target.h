// engine/rendering/render_target.h — the offscreen colour + depth target, its render pass, and
// read-back.
//
// The render pass clears both attachments, and leaves colour in TRANSFER_SRC_OPTIMAL so the frame's
// command buffer can copy it straight into a host-visible buffer.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

#include "engine/core/buffer.h"
#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/gpu_image.h"
#include "engine/core/handle.h"
#include "engine/core/render_pass.h"
#include "engine/image/image.h"

namespace engine {

enum class ColorFormat {
    kRgba8Unorm,  ///< values written as they are (the seed's look)
    kRgba8Srgb,   ///< gamma-correct output (`--srgb`)
    kRgba32f,     ///< unclamped float, for tests and the report
};

VkFormat vk_format(ColorFormat format);
uint32_t bytes_per_pixel(ColorFormat format);

class RenderTarget {
  public:
    /// Fails with kInvalidInput about Param::kImageSize when the size exceeds the device's
    /// maxImageDimension2D ("20000x600: each side must be ...", the limit as Error::limit).
    static Result<RenderTarget> create(const Context& context, ColorFormat format, uint32_t width,
                                       uint32_t height);
    RenderTarget() = default;

    VkRenderPass render_pass() const { return render_pass_.get(); }
    /// The same pass with the depth attachment neither cleared nor stored, for frames drawn
    /// without a depth test (SceneRenderer::set_shortcuts); compatible with render_pass().
    VkRenderPass depth_free_pass() const { return depth_free_pass_.get(); }
    /// depth_free_pass() that keeps the colour image as the previous frame left it (no clear), for
    /// a frame whose object covers exactly the pixels the previous frame's did.
    VkRenderPass kept_colour_pass() const { return kept_colour_pass_.get(); }
    VkFramebuffer framebuffer() const { return framebuffer_.get(); }
    VkExtent2D extent() const { return color_.extent(); }
    ColorFormat format() const { return format_; }
    VkDeviceSize image_bytes() const;

    /// Records, after the render pass has ended: copy colour into `buffer` (image_bytes() long) and
    /// a barrier that makes it visible to the host once the frame's fence signals.
    void record_copy_to(VkCommandBuffer cmd, const Buffer& buffer) const;

    /// Reads a buffer filled by record_copy_to (after its fence) as float or 8-bit pixels.
    Result<ImageRgba32f> read_rgba32f(const Buffer& buffer) const;
    Result<ImageRgba8> read_rgba8(const Buffer& buffer) const;

  private:
    ColorFormat format_ = ColorFormat::kRgba8Unorm;
    GpuImage color_;
    GpuImage depth_;
    RenderPassHandle render_pass_;
    RenderPassHandle depth_free_pass_;
    RenderPassHandle kept_colour_pass_;
    FramebufferHandle framebuffer_;
};

}  // namespace engine

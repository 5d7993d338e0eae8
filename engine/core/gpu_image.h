// engine/core/gpu_image.h — a 2D image with its own memory and one view (attachments, read-back
// sources).
#pragma once

#include <vulkan/vulkan.h>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/handle.h"

namespace engine {

class GpuImage {
  public:
    /// A device-local, single-mip 2D image of `format` with a view covering `aspect`.
    static Result<GpuImage> create(const Context& context, VkFormat format, VkExtent2D extent,
                                   VkImageUsageFlags usage, VkImageAspectFlags aspect);
    GpuImage() = default;

    VkImage image() const { return image_.get(); }
    VkImageView view() const { return view_.get(); }
    VkFormat format() const { return format_; }
    VkExtent2D extent() const { return extent_; }

  private:
    // Declaration order = creation order: the view goes first, then the image, then the memory.
    MemoryHandle memory_;
    ImageHandle image_;
    ImageViewHandle view_;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkExtent2D extent_{0, 0};
};

/// What every image of vkshade is: 2D, one mip, one layer, one sample, exclusive, created in
/// UNDEFINED layout (GpuImage's, the viewer's shared-memory window images).
VkImageCreateInfo image_2d_info(VkFormat format, VkExtent2D extent, VkImageUsageFlags usage,
                                VkImageTiling tiling);

/// A 2D view of one mip and layer of `image` (the GpuImage's own, a swapchain image). `call` names
/// it in errors: "vkCreateImageView (swapchain) failed: ...".
Result<ImageViewHandle> create_image_view(VkDevice device, VkImage image, VkFormat format,
                                          VkImageAspectFlags aspect, const char* call);

/// The first depth format the device can use as a depth attachment (D32_SFLOAT preferred).
Result<VkFormat> choose_depth_format(const Context& context);

}  // namespace engine

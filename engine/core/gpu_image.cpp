// engine/core/gpu_image.cpp — image, memory and view creation.
#include "engine/core/gpu_image.h"

#include <array>
#include <utility>

#include "engine/core/memory.h"

namespace engine {

VkImageCreateInfo image_2d_info(VkFormat format, VkExtent2D extent, VkImageUsageFlags usage,
                                VkImageTiling tiling) {
    VkImageCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {extent.width, extent.height, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = tiling;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    return info;
}

Result<GpuImage> GpuImage::create(const Context& context, VkFormat format, VkExtent2D extent,
                                  VkImageUsageFlags usage, VkImageAspectFlags aspect) {
    VkDevice device = context.device();
    GpuImage out;
    out.format_ = format;
    out.extent_ = extent;

    const VkImageCreateInfo info = image_2d_info(format, extent, usage, VK_IMAGE_TILING_OPTIMAL);
    VkImage image = VK_NULL_HANDLE;
    if (VkResult r = vkCreateImage(device, &info, nullptr, &image); r != VK_SUCCESS) {
        return vk_fail("vkCreateImage", r);
    }
    // Owned at once, so every failure below destroys it.
    out.image_ = ImageHandle(device, image);
    VkMemoryRequirements req{};
    vkGetImageMemoryRequirements(device, image, &req);
    auto allocation =
        allocate_memory(context, req, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, "image");
    if (!allocation) {
        return std::unexpected(allocation.error());
    }
    out.memory_ = std::move(allocation->memory);
    if (VkResult r = vkBindImageMemory(device, image, out.memory_.get(), 0); r != VK_SUCCESS) {
        return vk_fail("vkBindImageMemory", r);
    }

    auto view = create_image_view(device, image, format, aspect, "vkCreateImageView");
    if (!view) {
        return std::unexpected(view.error());
    }
    out.view_ = std::move(*view);
    return out;
}

Result<ImageViewHandle> create_image_view(VkDevice device, VkImage image, VkFormat format,
                                          VkImageAspectFlags aspect, const char* call) {
    VkImageViewCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    info.image = image;
    info.viewType = VK_IMAGE_VIEW_TYPE_2D;
    info.format = format;
    info.subresourceRange = {aspect, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    if (VkResult r = vkCreateImageView(device, &info, nullptr, &view); r != VK_SUCCESS) {
        return vk_fail(call, r);
    }
    return ImageViewHandle(device, view);
}

Result<VkFormat> choose_depth_format(const Context& context) {
    constexpr std::array<VkFormat, 3> kCandidates{
        VK_FORMAT_D32_SFLOAT, VK_FORMAT_X8_D24_UNORM_PACK32, VK_FORMAT_D16_UNORM};
    for (VkFormat f : kCandidates) {
        VkFormatProperties props{};
        vkGetPhysicalDeviceFormatProperties(context.physical_device(), f, &props);
        if ((props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) != 0) {
            return f;
        }
    }
    return fail(Error::Kind::kVulkan, "the device supports no depth attachment format");
}

}  // namespace engine

// engine/core/gpu_image.cpp — image, memory and view creation.
#include "engine/core/gpu_image.h"

#include <array>

namespace engine {

Result<GpuImage> GpuImage::create(const Context& context, VkFormat format, VkExtent2D extent,
                                  VkImageUsageFlags usage, VkImageAspectFlags aspect) {
    VkDevice device = context.device();
    GpuImage out;
    out.format_ = format;
    out.extent_ = extent;

    VkImageCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {extent.width, extent.height, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImage image = VK_NULL_HANDLE;
    if (VkResult r = vkCreateImage(device, &info, nullptr, &image); r != VK_SUCCESS) {
        return vk_fail("vkCreateImage", r);
    }
    VkMemoryRequirements req{};
    vkGetImageMemoryRequirements(device, image, &req);
    const auto type =
        context.find_memory_type(req.memoryTypeBits, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (!type) {
        vkDestroyImage(device, image, nullptr);
        return fail(Error::Kind::kVulkan, "no memory type for an image");
    }
    if (const VkDeviceSize heap = context.heap_bytes_of_type(*type); req.size > heap) {
        vkDestroyImage(device, image, nullptr);
        return fail(Error::Kind::kVulkan,
                    "vkAllocateMemory (image) failed: VK_ERROR_OUT_OF_DEVICE_MEMORY: " +
                        mebibytes(req.size) + " is more than the device's whole " +
                        mebibytes(heap) + " memory heap",
                    VK_ERROR_OUT_OF_DEVICE_MEMORY);
    }
    VkMemoryAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = *type;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    if (VkResult r = vkAllocateMemory(device, &alloc, nullptr, &memory); r != VK_SUCCESS) {
        vkDestroyImage(device, image, nullptr);
        return vk_fail("vkAllocateMemory (image)", r);
    }
    out.memory_ = MemoryHandle(device, memory);
    out.image_ = ImageHandle(device, image);
    if (VkResult r = vkBindImageMemory(device, image, memory, 0); r != VK_SUCCESS) {
        return vk_fail("vkBindImageMemory", r);
    }

    VkImageViewCreateInfo view_info{};
    view_info.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    view_info.image = image;
    view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view_info.format = format;
    view_info.subresourceRange = {aspect, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    if (VkResult r = vkCreateImageView(device, &view_info, nullptr, &view); r != VK_SUCCESS) {
        return vk_fail("vkCreateImageView", r);
    }
    out.view_ = ImageViewHandle(device, view);
    return out;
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

// engine/core/swapchain.cpp — swapchain creation, image views, framebuffers, acquire and present.
#include "engine/core/swapchain.h"

#include <algorithm>
#include <utility>

#include "engine/core/commands.h"
#include "engine/core/gpu_image.h"

namespace engine {

namespace {

Result<VkSurfaceCapabilitiesKHR> capabilities(const Context& context, VkSurfaceKHR surface) {
    VkSurfaceCapabilitiesKHR caps{};
    if (VkResult r =
            vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context.physical_device(), surface, &caps);
        r != VK_SUCCESS) {
        return vk_fail("vkGetPhysicalDeviceSurfaceCapabilitiesKHR", r);
    }
    return caps;
}

// currentExtent is 0xFFFFFFFF where the window takes whatever size the swapchain has (Wayland);
// otherwise the swapchain must match the window exactly.
VkExtent2D pick_extent(const VkSurfaceCapabilitiesKHR& caps, VkExtent2D wanted) {
    if (caps.currentExtent.width != UINT32_MAX) {
        return caps.currentExtent;
    }
    return {std::clamp(wanted.width, caps.minImageExtent.width, caps.maxImageExtent.width),
            std::clamp(wanted.height, caps.minImageExtent.height, caps.maxImageExtent.height)};
}

Result<SwapchainStatus> status_of(const char* call, VkResult r) {
    switch (r) {
        case VK_SUCCESS:
            return SwapchainStatus::kOk;
        case VK_SUBOPTIMAL_KHR:
            return SwapchainStatus::kSuboptimal;
        case VK_ERROR_OUT_OF_DATE_KHR:
            return SwapchainStatus::kOutOfDate;
        default:
            return vk_fail(call, r);
    }
}

}  // namespace

Result<VkSurfaceFormatKHR> choose_surface_format(const Context& context, VkSurfaceKHR surface,
                                                 const std::vector<VkFormat>& preferred) {
    uint32_t count = 0;
    if (VkResult r = vkGetPhysicalDeviceSurfaceFormatsKHR(context.physical_device(), surface,
                                                          &count, nullptr);
        r != VK_SUCCESS) {
        return vk_fail("vkGetPhysicalDeviceSurfaceFormatsKHR", r);
    }
    std::vector<VkSurfaceFormatKHR> formats(count);
    if (VkResult r = vkGetPhysicalDeviceSurfaceFormatsKHR(context.physical_device(), surface,
                                                          &count, formats.data());
        r != VK_SUCCESS && r != VK_INCOMPLETE) {
        return vk_fail("vkGetPhysicalDeviceSurfaceFormatsKHR", r);
    }
    if (formats.empty()) {
        return fail(Error::Kind::kVulkan, "the window surface offers no formats");
    }
    for (VkFormat want : preferred) {
        for (const VkSurfaceFormatKHR& f : formats) {
            if (f.format == want && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
                return f;
            }
        }
    }
    return formats.front();
}

Result<VkPresentModeKHR> choose_present_mode(const Context& context, VkSurfaceKHR surface,
                                             bool vsync) {
    if (vsync) {
        return VK_PRESENT_MODE_FIFO_KHR;  // the only mode every implementation must support
    }
    uint32_t count = 0;
    if (VkResult r = vkGetPhysicalDeviceSurfacePresentModesKHR(context.physical_device(), surface,
                                                               &count, nullptr);
        r != VK_SUCCESS) {
        return vk_fail("vkGetPhysicalDeviceSurfacePresentModesKHR", r);
    }
    std::vector<VkPresentModeKHR> modes(count);
    if (VkResult r = vkGetPhysicalDeviceSurfacePresentModesKHR(context.physical_device(), surface,
                                                               &count, modes.data());
        r != VK_SUCCESS && r != VK_INCOMPLETE) {
        return vk_fail("vkGetPhysicalDeviceSurfacePresentModesKHR", r);
    }
    for (VkPresentModeKHR want : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR}) {
        if (std::find(modes.begin(), modes.end(), want) != modes.end()) {
            return want;
        }
    }
    return VK_PRESENT_MODE_FIFO_KHR;
}

const char* to_string(VkPresentModeKHR mode) {
    switch (mode) {
        case VK_PRESENT_MODE_FIFO_KHR:
            return "fifo";
        case VK_PRESENT_MODE_FIFO_RELAXED_KHR:
            return "fifo-relaxed";
        case VK_PRESENT_MODE_MAILBOX_KHR:
            return "mailbox";
        case VK_PRESENT_MODE_IMMEDIATE_KHR:
            return "immediate";
        default:
            return "other";
    }
}

Result<bool> Swapchain::surface_is_zero_sized(const Context& context, VkSurfaceKHR surface) {
    auto caps = capabilities(context, surface);
    if (!caps) {
        return std::unexpected(caps.error());
    }
    return caps->currentExtent.width == 0 || caps->currentExtent.height == 0;
}

namespace {

// One more image than the minimum, so the driver never makes acquire wait for its own work.
uint32_t image_count_for(const VkSurfaceCapabilitiesKHR& caps) {
    uint32_t images = caps.minImageCount + 1;
    if (caps.maxImageCount > 0) {
        images = std::min(images, caps.maxImageCount);
    }
    return images;
}

VkSwapchainCreateInfoKHR create_info(VkSurfaceKHR surface, const VkSurfaceCapabilitiesKHR& caps,
                                     const SwapchainConfig& config, VkExtent2D extent,
                                     VkPresentModeKHR mode, VkSwapchainKHR old) {
    VkSwapchainCreateInfoKHR info{};
    info.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR;
    info.surface = surface;
    info.minImageCount = image_count_for(caps);
    info.imageFormat = config.format.format;
    info.imageColorSpace = config.format.colorSpace;
    info.imageExtent = extent;
    info.imageArrayLayers = 1;
    info.imageUsage =
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | (config.extra_usage & caps.supportedUsageFlags);
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;  // one queue family draws and presents
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    if ((caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR) == 0) {
        info.compositeAlpha = VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR;
    }
    info.presentMode = mode;
    info.clipped = VK_TRUE;
    info.oldSwapchain = old;
    return info;
}

}  // namespace

Result<Swapchain> Swapchain::create(const Context& context, VkSurfaceKHR surface,
                                    const SwapchainConfig& config, VkSwapchainKHR old) {
    auto caps = capabilities(context, surface);
    if (!caps) {
        return std::unexpected(caps.error());
    }
    const VkExtent2D extent = pick_extent(*caps, config.extent);
    if (extent.width == 0 || extent.height == 0) {
        return fail(Error::Kind::kVulkan, "the window is 0x0 (minimised)");
    }
    auto mode = choose_present_mode(context, surface, config.vsync);
    if (!mode) {
        return std::unexpected(mode.error());
    }
    const VkSwapchainCreateInfoKHR info = create_info(surface, *caps, config, extent, *mode, old);
    Swapchain s;
    s.context_ = &context;
    s.extent_ = extent;
    s.format_ = config.format;
    s.present_mode_ = *mode;
    s.min_image_count_ = caps->minImageCount;
    s.usage_ = info.imageUsage;
    if (VkResult r = vkCreateSwapchainKHR(context.device(), &info, nullptr, &s.swapchain_);
        r != VK_SUCCESS) {
        return vk_fail("vkCreateSwapchainKHR", r);
    }
    if (auto images = s.create_image_objects(); !images) {
        return std::unexpected(images.error());
    }
    return s;
}

Result<void> Swapchain::create_image_objects() {
    const VkDevice device = context_->device();
    uint32_t count = 0;
    if (VkResult r = vkGetSwapchainImagesKHR(device, swapchain_, &count, nullptr);
        r != VK_SUCCESS) {
        return vk_fail("vkGetSwapchainImagesKHR", r);
    }
    images_.resize(count);
    if (VkResult r = vkGetSwapchainImagesKHR(device, swapchain_, &count, images_.data());
        r != VK_SUCCESS) {
        return vk_fail("vkGetSwapchainImagesKHR", r);
    }
    for (VkImage image : images_) {
        auto view = create_image_view(device, image, format_.format, VK_IMAGE_ASPECT_COLOR_BIT,
                                      "vkCreateImageView (swapchain)");
        if (!view) {
            return std::unexpected(view.error());
        }
        views_.push_back(std::move(*view));
        auto semaphore = create_semaphore(device);
        if (!semaphore) {
            return std::unexpected(semaphore.error());
        }
        render_finished_.push_back(std::move(*semaphore));
    }
    return {};
}

Swapchain::Swapchain(Swapchain&& other) noexcept
    : context_(other.context_),
      swapchain_(std::exchange(other.swapchain_, VK_NULL_HANDLE)),
      extent_(other.extent_),
      format_(other.format_),
      present_mode_(other.present_mode_),
      min_image_count_(other.min_image_count_),
      usage_(other.usage_),
      images_(std::move(other.images_)),
      views_(std::move(other.views_)),
      render_finished_(std::move(other.render_finished_)) {}

Swapchain& Swapchain::operator=(Swapchain&& other) noexcept {
    if (this != &other) {
        destroy();
        context_ = other.context_;
        swapchain_ = std::exchange(other.swapchain_, VK_NULL_HANDLE);
        extent_ = other.extent_;
        format_ = other.format_;
        present_mode_ = other.present_mode_;
        min_image_count_ = other.min_image_count_;
        usage_ = other.usage_;
        images_ = std::move(other.images_);
        views_ = std::move(other.views_);
        render_finished_ = std::move(other.render_finished_);
    }
    return *this;
}

Swapchain::~Swapchain() {
    destroy();
}

void Swapchain::destroy() {
    // The views refer to the swapchain's images: they go first.
    render_finished_.clear();
    views_.clear();
    images_.clear();
    if (swapchain_ != VK_NULL_HANDLE) {
        vkDestroySwapchainKHR(context_->device(), swapchain_, nullptr);
        swapchain_ = VK_NULL_HANDLE;
    }
}

Result<SwapchainStatus> Swapchain::acquire(VkSemaphore image_ready, uint32_t& image_index) {
    // Bounded like the fence waits: a presentation engine that never hands an image back ends the
    // viewer with a message instead of freezing it.
    const VkResult r = vkAcquireNextImageKHR(context_->device(), swapchain_, kGpuTimeoutNs,
                                             image_ready, VK_NULL_HANDLE, &image_index);
    if (r == VK_TIMEOUT || r == VK_NOT_READY) {
        return fail(Error::Kind::kVulkan,
                    "no swapchain image became available within 60 s (vkAcquireNextImageKHR)", r);
    }
    return status_of("vkAcquireNextImageKHR", r);
}

Result<SwapchainStatus> Swapchain::present(uint32_t image_index) {
    VkSemaphore wait = render_finished_[image_index].get();
    VkPresentInfoKHR info{};
    info.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR;
    info.waitSemaphoreCount = 1;
    info.pWaitSemaphores = &wait;
    info.swapchainCount = 1;
    info.pSwapchains = &swapchain_;
    info.pImageIndices = &image_index;
    const VkResult r = vkQueuePresentKHR(context_->queue(), &info);
    return status_of("vkQueuePresentKHR", r);
}

}  // namespace engine

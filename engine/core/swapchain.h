// engine/core/swapchain.h — a VkSwapchainKHR for a surface, its image views and the per-image
// "rendering finished" semaphores.
//
// The engine knows nothing of windows: the caller creates the VkSurfaceKHR (the viewer uses GLFW)
// and passes the framebuffer size it wants; it also makes the framebuffers (the viewer's pair each
// image with a depth image of the same size). A swapchain is immutable; on resize, OUT_OF_DATE or
// SUBOPTIMAL the caller creates a new one, passing the old one so the driver can recycle it.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/handle.h"

namespace engine {

/// What a swapchain is built with.
struct SwapchainConfig {
    VkExtent2D extent{0, 0};  ///< wanted size (the window's framebuffer); clamped to the surface
    bool vsync = true;        ///< FIFO; false prefers MAILBOX, then IMMEDIATE, then FIFO
    VkSurfaceFormatKHR format{VK_FORMAT_B8G8R8A8_UNORM, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR};
    /// Usage beyond COLOR_ATTACHMENT, where the surface supports it (see Swapchain::usage()).
    VkImageUsageFlags extra_usage = 0;
};

/// The outcome of acquire/present that is not an error: the caller recreates on kOutOfDate, and
/// may keep drawing on kSuboptimal but should recreate soon.
enum class SwapchainStatus { kOk, kSuboptimal, kOutOfDate };

/// The first of `preferred` the surface supports, else the surface's first format. UNORM formats
/// are preferred by callers that encode the output themselves.
Result<VkSurfaceFormatKHR> choose_surface_format(const Context& context, VkSurfaceKHR surface,
                                                 const std::vector<VkFormat>& preferred);

/// The present mode `vsync` asks for, among those the surface supports (FIFO is always there).
Result<VkPresentModeKHR> choose_present_mode(const Context& context, VkSurfaceKHR surface,
                                             bool vsync);

const char* to_string(VkPresentModeKHR mode);

class Swapchain {
  public:
    /// Creates the swapchain and one view and semaphore per image. Fails with kVulkan when the
    /// surface's current extent is 0×0 (a minimised window): the caller should wait for a non-zero
    /// size instead. `old` may be VK_NULL_HANDLE; it is retired but must still be destroyed by its
    /// owner (after its images are no longer in use).
    static Result<Swapchain> create(const Context& context, VkSurfaceKHR surface,
                                    const SwapchainConfig& config,
                                    VkSwapchainKHR old = VK_NULL_HANDLE);

    /// Whether a swapchain for `surface` would be 0×0 now (minimised); then create() would fail.
    static Result<bool> surface_is_zero_sized(const Context& context, VkSurfaceKHR surface);

    Swapchain() = default;
    Swapchain(Swapchain&& other) noexcept;
    Swapchain& operator=(Swapchain&&) noexcept;
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;
    ~Swapchain();

    /// Acquires the next image, signalling `image_ready` when it can be written. On kOutOfDate
    /// nothing was acquired and the semaphore is untouched. Waits at most kGpuTimeoutNs
    /// (engine/core/commands.h); longer is an error.
    Result<SwapchainStatus> acquire(VkSemaphore image_ready, uint32_t& image_index);

    /// Queues image `image_index` for presentation after its rendering-finished semaphore.
    Result<SwapchainStatus> present(uint32_t image_index);

    VkSwapchainKHR get() const { return swapchain_; }
    VkExtent2D extent() const { return extent_; }
    VkSurfaceFormatKHR format() const { return format_; }
    VkPresentModeKHR present_mode() const { return present_mode_; }
    uint32_t image_count() const { return static_cast<uint32_t>(images_.size()); }
    uint32_t min_image_count() const { return min_image_count_; }
    /// The images' usage: COLOR_ATTACHMENT and what of SwapchainConfig::extra_usage the surface
    /// supports.
    VkImageUsageFlags usage() const { return usage_; }
    VkImage image(uint32_t index) const { return images_[index]; }
    VkImageView view(uint32_t index) const { return views_[index].get(); }
    /// Signalled by the frame that renders image `index`, waited on by its presentation. One per
    /// image, not per frame in flight: presentation may hold a semaphore after the frame's fence.
    VkSemaphore render_finished(uint32_t index) const { return render_finished_[index].get(); }

  private:
    Result<void> create_image_objects();
    void destroy();

    const Context* context_ = nullptr;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;  // destroyed last, after what refers to its images
    VkExtent2D extent_{0, 0};
    VkSurfaceFormatKHR format_{};
    VkPresentModeKHR present_mode_ = VK_PRESENT_MODE_FIFO_KHR;
    uint32_t min_image_count_ = 0;
    VkImageUsageFlags usage_ = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    std::vector<VkImage> images_;  // owned by the swapchain
    std::vector<ImageViewHandle> views_;
    std::vector<SemaphoreHandle> render_finished_;
};

}  // namespace engine

// app/viewer/presenter_swapchain.h — the Presenter of a Vulkan swapchain (engine/core/swapchain.h)
// of the window's surface.
//
// Acquire signals the frame's image_ready semaphore, the frame's submission signals the image's
// render-finished semaphore and presentation waits on it. A swapchain is immutable: resize() makes
// a new one, handing the old one to the driver to recycle. OUT_OF_DATE and SUBOPTIMAL come back to
// FrameLoop, which calls resize().
#pragma once

#include <vulkan/vulkan.h>

#include "app/viewer/presenter.h"
#include "app/viewer/surface.h"
#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/swapchain.h"

namespace viewer {

class SwapchainPresenter final : public Presenter {
  public:
    /// Chooses the surface's format (a UNORM one where offered); the swapchain is made by the first
    /// resize(). `vsync`: FIFO, else MAILBOX or IMMEDIATE where the surface has them.
    static engine::Result<SwapchainPresenter> create(const engine::Context& context,
                                                     Surface surface, bool vsync);

    const char* name() const override { return engine::to_string(swapchain_.present_mode()); }
    VkFormat format() const override { return format_.format; }
    VkImageLayout present_layout() const override { return VK_IMAGE_LAYOUT_PRESENT_SRC_KHR; }
    bool can_copy_into_image() const override {
        return (swapchain_.usage() & VK_IMAGE_USAGE_TRANSFER_DST_BIT) != 0;
    }
    /// No: the presentation engine decides which image comes back, and may change its pixels.
    bool keeps_pixels() const override { return false; }

    bool has_images() const override { return swapchain_.get() != VK_NULL_HANDLE; }
    engine::Result<bool> resize(VkExtent2D extent) override;
    VkExtent2D extent() const override { return swapchain_.extent(); }
    uint32_t min_image_count() const override { return swapchain_.min_image_count(); }
    uint32_t image_count() const override { return swapchain_.image_count(); }
    VkImage image(uint32_t index) const override { return swapchain_.image(index); }
    VkImageView view(uint32_t index) const override { return swapchain_.view(index); }

    engine::Result<engine::SwapchainStatus> acquire(VkSemaphore image_ready,
                                                    uint32_t& index) override {
        return swapchain_.acquire(image_ready, index);
    }
    SubmitSemaphores semaphores(uint32_t index, VkSemaphore image_ready) const override {
        return {image_ready, swapchain_.render_finished(index)};
    }
    void record_end_of_frame(VkCommandBuffer) const override {}  // the semaphore orders it
    engine::Result<engine::SwapchainStatus> present(uint32_t index, VkFence) override {
        return swapchain_.present(index);
    }
    engine::Result<void> show_presented() override { return {}; }  // the queue presents

  private:
    const engine::Context* context_ = nullptr;
    Surface surface_;
    bool vsync_ = true;
    VkSurfaceFormatKHR format_{};
    engine::Swapchain swapchain_;
};

}  // namespace viewer

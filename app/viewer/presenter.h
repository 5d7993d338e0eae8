// app/viewer/presenter.h — how the viewer's frames reach the window: the images a frame draws
// into, and what hands a drawn image to the window.
//
// Two implementations: SwapchainPresenter (presenter_swapchain.h), a Vulkan swapchain of the
// window's surface, and ShmPresenter (shm_present.h), X11 MIT-SHM images for a CPU device on a
// server without DRI3; make_presenter() (presenter_factory.h) chooses. FrameLoop (frame_loop.h)
// owns one and knows nothing of which: it makes the framebuffers over the images, waits for the
// frames in flight before resize(), and submits each frame with the semaphores the presenter names.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/swapchain.h"

namespace viewer {

/// What a frame's submission waits for and signals (VK_NULL_HANDLE: nothing).
struct SubmitSemaphores {
    VkSemaphore wait = VK_NULL_HANDLE;  ///< waited at COLOR_ATTACHMENT_OUTPUT
    VkSemaphore signal = VK_NULL_HANDLE;
};

class Presenter {
  public:
    Presenter() = default;
    Presenter(const Presenter&) = delete;
    Presenter& operator=(const Presenter&) = delete;
    virtual ~Presenter() = default;

    /// How frames reach the window: "mit-shm", or the swapchain's present mode ("mailbox").
    virtual const char* name() const = 0;
    /// The images' format, fixed for the presenter's life.
    virtual VkFormat format() const = 0;
    /// The layout a frame leaves its image in for present().
    virtual VkImageLayout present_layout() const = 0;
    /// Whether an image may be a copy's destination (the panel cache's copy).
    virtual bool can_copy_into_image() const = 0;
    /// Whether an image, acquired again, still holds what the last frame drawn into it left
    /// there (nothing else writes it), so a frame may redraw only part of it.
    virtual bool keeps_pixels() const = 0;

    /// Whether resize() has made images (and none was lost since).
    virtual bool has_images() const = 0;
    /// Makes the images anew at `extent`; the caller has waited for every frame that used the old
    /// ones and dropped what names them. false: the window is 0×0 now (minimised), none made.
    virtual engine::Result<bool> resize(VkExtent2D extent) = 0;
    virtual VkExtent2D extent() const = 0;
    /// How many images there are, at least and in all (ImGui's backend wants both).
    virtual uint32_t min_image_count() const = 0;
    virtual uint32_t image_count() const = 0;
    virtual VkImage image(uint32_t index) const = 0;
    virtual VkImageView view(uint32_t index) const = 0;

    /// The image to draw next into `index`. `image_ready` is unsignalled; where
    /// semaphores(index, image_ready).wait names it, acquire has it signalled once the image
    /// may be written. On kOutOfDate nothing was acquired.
    virtual engine::Result<engine::SwapchainStatus> acquire(VkSemaphore image_ready,
                                                            uint32_t& index) = 0;
    /// What the submission that draws image `index` waits for and signals.
    virtual SubmitSemaphores semaphores(uint32_t index, VkSemaphore image_ready) const = 0;
    /// Records, at the end of the frame's command buffer, what present() needs of the writes.
    virtual void record_end_of_frame(VkCommandBuffer cmd) const = 0;
    /// Hands image `index` to the window; `rendered` is the fence of the submission that draws
    /// it. A presenter may show it only at the next acquire() or show_presented().
    virtual engine::Result<engine::SwapchainStatus> present(uint32_t index, VkFence rendered) = 0;
    /// Shows now what present() was given (waiting for its frame), e.g. before the viewer sleeps.
    virtual engine::Result<void> show_presented() = 0;

  protected:
    Presenter(Presenter&&) = default;  // for the implementations' own moves
    Presenter& operator=(Presenter&&) = default;
};

}  // namespace viewer

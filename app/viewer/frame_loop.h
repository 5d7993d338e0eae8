// app/viewer/frame_loop.h — the window's render pass, its framebuffers and the frames in flight,
// over a Presenter (presenter.h) that owns the window images.
//
// The window pass draws straight into the presenter's image: colour (cleared to the scene's clear
// colour) and a depth image of the same size, so the single view's scene, a compare view's
// composite and ImGui's panel all go into one pass. Where the presenter's images keep their
// pixels (MIT-SHM), a pass may clear and draw only the view and leave the panel's column as the
// frame before drew it. Each FrameData owns what one frame in flight
// needs: a FrameSlot (engine/rendering/frame_slot.h: command buffer, fence, timestamp queries, as
// the offscreen renderer's slots) and the semaphore that acquire may signal.
// begin() waits for the slot's previous frame, acquires an image and hands back a recording
// command buffer; end() submits and presents. Every wait is bounded (engine/core/commands.h).
// Images that are OUT_OF_DATE or SUBOPTIMAL, or whose size no longer matches the window, are made
// anew; a 0×0 window yields no frame until it has a size again.
#pragma once

#include <vulkan/vulkan.h>

#include <algorithm>
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "app/viewer/frame_data.h"
#include "app/viewer/presenter.h"
#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/gpu_image.h"
#include "engine/core/handle.h"
#include "engine/core/render_pass.h"

namespace viewer {

inline constexpr uint32_t kFramesInFlight = 2;

/// The window pass and the passes that must be compatible with it (the panel cache's: ImGui's
/// one pipeline draws into both), differing only in the colour's final layout. Compatible passes
/// have identical dependencies, so every one carries what any of them needs: before, the acquire
/// semaphore's wait stage and earlier copies; after, the copies that read or write the colour.
engine::RenderPassDesc window_pass_desc(VkFormat color, VkFormat depth, VkImageLayout final_layout);

/// A frame being recorded.
struct Frame {
    uint32_t slot = 0;   ///< index of the FrameData (and of the renderers' uniform buffers)
    uint32_t image = 0;  ///< the presenter's image
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkExtent2D extent{0, 0};
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    /// The image holds the frame before this one (Presenter::keeps_pixels, the same image, not
    /// made anew since): a kKeepOutside pass may redraw only part of it.
    bool holds_last_frame = false;
};

/// What a window pass leaves outside its area, and for whom.
enum class WindowPass {
    kPresent,      ///< nothing kept outside the area; ends ready for presentation
    kKeepOutside,  ///< the pixels outside the area stay (only where Frame::holds_last_frame)
    kBeforeCopy,   ///< nothing kept; ends in TRANSFER_DST_OPTIMAL for end_pass_and_copy
};

class FrameLoop {
  public:
    /// Frames of `extent` presented by `presenter` (make_presenter()).
    static engine::Result<FrameLoop> create(const engine::Context& context,
                                            std::unique_ptr<Presenter> presenter,
                                            VkExtent2D extent);
    FrameLoop() = default;
    FrameLoop(FrameLoop&& other) noexcept;
    FrameLoop& operator=(FrameLoop&&) = delete;
    FrameLoop(const FrameLoop&) = delete;
    ~FrameLoop();

    /// Waits for the slot's previous frame, acquires an image and begins the command buffer.
    /// nullopt when there is nothing to draw into now (0×0 window, swapchain just recreated).
    engine::Result<std::optional<Frame>> begin(VkExtent2D window_extent);
    /// Begins the window pass on `frame`, clearing `area` to `clear`; `pass` says what it keeps
    /// outside the area and whether a copy follows.
    void begin_pass(const Frame& frame, VkRect2D area, const float (&clear)[3],
                    WindowPass pass) const;
    /// Ends a pass begun as kBeforeCopy, records `copy` (which writes the image in
    /// TRANSFER_DST_OPTIMAL) and readies the image for presentation.
    template <typename Copy>
    void end_pass_and_copy(const Frame& frame, Copy&& copy) const {
        vkCmdEndRenderPass(frame.cmd);
        copy(frame.cmd, image(frame.image));
        to_present(frame);
    }
    /// Ends the command buffer, submits it and presents. The presenter may show the frame only
    /// when the next one begins (MIT-SHM: so the next is built while the device draws this one).
    engine::Result<void> end(const Frame& frame);
    /// Shows the frame end() presented last, waiting for it, e.g. before the viewer sleeps.
    [[nodiscard]] engine::Result<void> show_presented();

    /// The window pass (any of its variants: they are compatible).
    VkRenderPass render_pass() const { return render_pass_.get(); }
    /// Whether end_pass_and_copy can be used (the images may be a copy's target).
    bool can_copy_into_image() const { return presenter_->can_copy_into_image(); }
    /// Whether the images keep their pixels between frames (Presenter::keeps_pixels).
    bool keeps_pixels() const { return presenter_->keeps_pixels(); }
    VkFormat color_format() const { return presenter_->format(); }
    VkFormat depth_format() const { return depth_format_; }
    VkImageView depth_view() const { return depth_.view(); }
    /// The window images' size, and how many there are for ImGui's backend (at least, and in
    /// all): it keeps a vertex buffer per image and wants 2 at least, as many as the frames in
    /// flight.
    VkExtent2D extent() const { return presenter_->extent(); }
    uint32_t min_image_count() const {
        return std::max(presenter_->min_image_count(), kFramesInFlight);
    }
    uint32_t image_count() const { return std::max(presenter_->image_count(), kFramesInFlight); }
    /// How frames reach the window: "mit-shm", or the swapchain's present mode ("mailbox").
    const char* present_name() const { return presenter_->name(); }
    /// GPU time of the last finished frame whose timestamps were read.
    std::optional<double> last_gpu_ms() const { return last_gpu_ms_; }
    /// Every GPU time read since clear_gpu_times(), oldest first.
    const std::vector<double>& gpu_times() const { return gpu_times_; }
    void clear_gpu_times() { gpu_times_.clear(); }
    /// Waits (bounded, engine::kGpuTimeoutNs) for everything submitted to the queue, e.g. before
    /// resources the frames in flight use change or go away, reads their GPU times and shows the
    /// last frame presented.
    [[nodiscard]] engine::Result<void> wait_idle();
    /// Notes a failure from anywhere in a frame, so the waits on the way out fit it: none after a
    /// timeout (the device stopped answering), vkDeviceWaitIdle after a lost device.
    void note_error(const engine::Error& error);

  private:
    engine::Result<void> wait_queue_idle();  // wait_idle but for showing the last frame
    engine::Result<bool> recreate(VkExtent2D extent);
    /// Window images of `window_extent` exist (made anew where the size changed or the swapchain
    /// asked for it); false when there is nothing to draw into now (0×0, minimised).
    engine::Result<bool> images_fit(VkExtent2D window_extent);
    engine::Result<void> create_window_targets();
    engine::Result<void> read_gpu_time(FrameData& f);
    void to_present(const Frame& frame) const;
    VkImage image(uint32_t index) const { return presenter_->image(index); }

    const engine::Context* context_ = nullptr;
    std::unique_ptr<Presenter> presenter_;  // owns the window images
    VkFormat depth_format_ = VK_FORMAT_UNDEFINED;
    engine::RenderPassHandle render_pass_;       // ends in the presenter's present_layout()
    engine::RenderPassHandle copy_render_pass_;  // ends in TRANSFER_DST_OPTIMAL, for a copy
    engine::RenderPassHandle keep_render_pass_;  // starts from present_layout(), keeps pixels
    engine::GpuImage depth_;  // one for all frames: the pass orders their depth writes
    std::vector<engine::FramebufferHandle> framebuffers_;  // one per presenter image
    std::array<FrameData, kFramesInFlight> frames_;
    engine::FenceHandle idle_fence_;  // wait_idle's
    bool idle_pending_ = false;       // submitted with idle_fence_, not yet seen to finish
    bool lost_ = false;               // a call reported VK_ERROR_DEVICE_LOST
    bool stuck_ = false;              // a wait ran out of time
    uint32_t next_slot_ = 0;
    std::optional<uint32_t> last_drawn_;  // the image the last frame drew into, since made
    std::optional<double> last_gpu_ms_;
    std::vector<double> gpu_times_;
    bool recreate_pending_ = false;
};

}  // namespace viewer

// app/viewer/frame_loop.cpp — window targets per resize, acquire, submit, present, GPU timestamps.
#include "app/viewer/frame_loop.h"

#include <algorithm>
#include <cassert>
#include <utility>

#include "engine/core/commands.h"

namespace viewer {

engine::RenderPassDesc window_pass_desc(VkFormat color, VkFormat depth,
                                        VkImageLayout final_layout) {
    engine::RenderPassDesc desc;
    desc.name = "window";
    desc.color_format = color;
    desc.depth_format = depth;
    desc.color_final_layout = final_layout;
    // The submit waits for the acquire semaphore at COLOR_ATTACHMENT_OUTPUT, so the layout
    // transition from UNDEFINED must wait there too, not at the top of the pipe; the panel's
    // image was last read by a copy. Presentation waits on the render-finished semaphore.
    desc.before = {VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                   0};
    desc.after = {VK_PIPELINE_STAGE_TRANSFER_BIT,
                  VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT};
    return desc;
}

engine::Result<FrameLoop> FrameLoop::create(const engine::Context& context,
                                            std::unique_ptr<Presenter> presenter,
                                            VkExtent2D extent) {
    FrameLoop loop;
    loop.context_ = &context;
    loop.presenter_ = std::move(presenter);
    auto depth = engine::choose_depth_format(context);
    if (!depth) {
        return std::unexpected(depth.error());
    }
    loop.depth_format_ = *depth;
    // Variants: left for presentation, or for the panel's copy into the image first; and where
    // the images keep their pixels, one that starts from the layout the last frame left (a
    // transition from UNDEFINED would discard what lies outside the render area).
    const VkImageLayout present = loop.presenter_->present_layout();
    for (WindowPass kind :
         {WindowPass::kPresent, WindowPass::kBeforeCopy, WindowPass::kKeepOutside}) {
        if (kind == WindowPass::kKeepOutside && !loop.presenter_->keeps_pixels()) {
            continue;
        }
        engine::RenderPassDesc desc = window_pass_desc(
            loop.presenter_->format(), loop.depth_format_,
            kind == WindowPass::kBeforeCopy ? VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL : present);
        if (kind == WindowPass::kKeepOutside) {
            desc.color_initial_layout = present;
        }
        auto pass = engine::create_render_pass(context, desc);
        if (!pass) {
            return std::unexpected(pass.error());
        }
        (kind == WindowPass::kPresent      ? loop.render_pass_
         : kind == WindowPass::kBeforeCopy ? loop.copy_render_pass_
                                           : loop.keep_render_pass_) = std::move(*pass);
    }
    auto idle_fence = engine::create_fence(context.device(), /*signaled=*/false);
    if (!idle_fence) {
        return std::unexpected(idle_fence.error());
    }
    loop.idle_fence_ = std::move(*idle_fence);
    if (auto made = loop.recreate(extent); !made) {
        return std::unexpected(made.error());
    }
    // After the window images: their memory is the first the viewer allocates (a failure to
    // import MIT-SHM memory then names the images, tests/viewer/test_viewer_faults.cpp).
    for (FrameData& f : loop.frames_) {
        if (auto r = create_frame_data(context, f); !r) {
            return std::unexpected(r.error());
        }
    }
    return loop;
}

FrameLoop::FrameLoop(FrameLoop&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)),
      presenter_(std::move(other.presenter_)),
      depth_format_(other.depth_format_),
      render_pass_(std::move(other.render_pass_)),
      copy_render_pass_(std::move(other.copy_render_pass_)),
      keep_render_pass_(std::move(other.keep_render_pass_)),
      depth_(std::move(other.depth_)),
      framebuffers_(std::move(other.framebuffers_)),
      frames_(std::move(other.frames_)),
      idle_fence_(std::move(other.idle_fence_)),
      idle_pending_(other.idle_pending_),
      lost_(other.lost_),
      stuck_(other.stuck_),
      next_slot_(other.next_slot_),
      last_drawn_(other.last_drawn_),
      last_gpu_ms_(other.last_gpu_ms_),
      gpu_times_(std::move(other.gpu_times_)),
      recreate_pending_(other.recreate_pending_) {}

FrameLoop::~FrameLoop() {
    if (context_ != nullptr) {
        // Teardown: a lost device has nothing left to wait for. The frames' command buffers are
        // freed after this, with frames_.
        (void)wait_idle();
    }
}

void FrameLoop::note_error(const engine::Error& error) {
    if (error.vk_result == VK_ERROR_DEVICE_LOST) {
        lost_ = true;
    } else if (error.vk_result == VK_TIMEOUT) {
        stuck_ = true;
    }
}

engine::Result<void> FrameLoop::wait_idle() {
    if (auto idle = wait_queue_idle(); !idle || lost_ || !presenter_) {
        return idle;  // a lost device shows nothing more
    }
    return show_presented();
}

engine::Result<void> FrameLoop::show_presented() {
    if (auto shown = presenter_->show_presented(); !shown) {
        note_error(shown.error());
        return shown;
    }
    return {};
}

engine::Result<void> FrameLoop::wait_queue_idle() {
    if (context_ == nullptr || !idle_fence_) {
        return {};
    }
    if (stuck_) {
        // A wait already gave up on this device; another would only add a minute to the exit.
        return engine::fail(engine::Error::Kind::kVulkan,
                            "the device stopped answering (a wait timed out)", VK_TIMEOUT);
    }
    if (lost_) {
        // On a lost device vkDeviceWaitIdle returns in finite time (the spec says so), and it is
        // the one wait after which every submission counts as finished.
        if (VkResult r = vkDeviceWaitIdle(context_->device()); r != VK_SUCCESS) {
            return engine::vk_fail("vkDeviceWaitIdle", r);
        }
        return {};
    }
    const bool any_in_flight = std::any_of(frames_.begin(), frames_.end(),
                                           [](const FrameData& f) { return f.slot.pending(); });
    if (!any_in_flight && !idle_pending_) {
        return {};  // nothing submitted since the last wait (uploads wait for themselves)
    }
    // vkQueueWaitIdle with a bound: an empty submission's fence signals once everything submitted
    // before it has finished (every frame, and what presentation waits for). After a failed wait
    // the submission is still pending: the next call waits for it again rather than submit twice.
    const VkFence fence = idle_fence_.get();
    if (!idle_pending_) {
        if (VkResult r = vkQueueSubmit(context_->queue(), 0, nullptr, fence); r != VK_SUCCESS) {
            idle_pending_ = true;  // a lost device may still have taken it
            auto failed = engine::vk_fail("vkQueueSubmit (wait for the frames in flight)", r);
            note_error(failed.error());
            return failed;
        }
        idle_pending_ = true;
    }
    if (auto waited = engine::wait_for_fences(context_->device(), {&fence, 1}); !waited) {
        note_error(waited.error());
        return waited;
    }
    idle_pending_ = false;
    if (VkResult r = vkResetFences(context_->device(), 1, &fence); r != VK_SUCCESS) {
        return engine::vk_fail("vkResetFences", r);
    }
    for (FrameData& f : frames_) {
        f.slot.note_finished();
        if (auto read = read_gpu_time(f); !read) {
            return read;
        }
    }
    return {};
}

engine::Result<void> FrameLoop::read_gpu_time(FrameData& f) {
    if (!f.gpu_time_unread) {
        return {};
    }
    auto ms = f.slot.gpu_ms(0, 1);
    if (!ms) {
        note_error(ms.error());
        return std::unexpected(ms.error());
    }
    f.gpu_time_unread = false;
    if (*ms) {
        last_gpu_ms_ = *ms;
        gpu_times_.push_back(**ms);
    }
    return {};
}

engine::Result<void> FrameLoop::create_window_targets() {
    framebuffers_.clear();
    depth_ = engine::GpuImage{};
    auto depth = engine::GpuImage::create(*context_, depth_format_, extent(),
                                          VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                                          VK_IMAGE_ASPECT_DEPTH_BIT);
    if (!depth) {
        return std::unexpected(depth.error());
    }
    depth_ = std::move(*depth);
    for (uint32_t i = 0; i < presenter_->image_count(); ++i) {
        const std::array<VkImageView, 2> views{presenter_->view(i), depth_.view()};
        auto framebuffer = engine::create_framebuffer(context_->device(), render_pass_.get(), views,
                                                      extent(), "window image");
        if (!framebuffer) {
            return std::unexpected(framebuffer.error());
        }
        framebuffers_.push_back(std::move(*framebuffer));
    }
    return {};
}

engine::Result<bool> FrameLoop::recreate(VkExtent2D extent) {
    if (extent.width == 0 || extent.height == 0) {
        return false;  // minimised: wait for a size instead of failing
    }
    // The old images may still be read by a pending frame.
    if (auto idle = wait_idle(); !idle) {
        return std::unexpected(idle.error());
    }
    framebuffers_.clear();  // they name the old images
    last_drawn_.reset();    // the new ones hold nothing yet
    auto made = presenter_->resize(extent);
    if (!made) {
        return std::unexpected(made.error());
    }
    if (!*made) {
        recreate_pending_ = true;  // the surface is 0×0 (minimised): try again next frame
        return false;
    }
    if (auto targets = create_window_targets(); !targets) {
        return std::unexpected(targets.error());
    }
    recreate_pending_ = false;
    return true;
}

engine::Result<bool> FrameLoop::images_fit(VkExtent2D window_extent) {
    if (window_extent.width == 0 || window_extent.height == 0) {
        return false;
    }
    const VkExtent2D current = extent();
    if (recreate_pending_ || !presenter_->has_images() || current.width != window_extent.width ||
        current.height != window_extent.height) {
        return recreate(window_extent);
    }
    return true;
}

engine::Result<std::optional<Frame>> FrameLoop::begin(VkExtent2D window_extent) {
    auto ready = images_fit(window_extent);
    if (!ready) {
        return std::unexpected(ready.error());
    }
    if (!*ready) {
        return std::optional<Frame>{};
    }
    const uint32_t slot = next_slot_;
    FrameData& f = frames_[slot];
    if (f.slot.pending()) {
        if (auto waited = f.slot.wait(); !waited) {
            return std::unexpected(waited.error());
        }
    }
    if (auto read = read_gpu_time(f); !read) {
        return std::unexpected(read.error());
    }
    Frame frame;
    frame.slot = slot;
    auto status = presenter_->acquire(f.image_ready.get(), frame.image);
    if (!status) {
        return std::unexpected(status.error());
    }
    if (*status == engine::SwapchainStatus::kOutOfDate) {
        recreate_pending_ = true;  // nothing was acquired; the semaphore is still unsignalled
        return std::optional<Frame>{};
    }
    if (*status == engine::SwapchainStatus::kSuboptimal) {
        recreate_pending_ = true;  // draw and present this one, then rebuild
    }
    next_slot_ = (next_slot_ + 1) % kFramesInFlight;
    frame.extent = extent();
    frame.framebuffer = framebuffers_[frame.image].get();
    frame.holds_last_frame = presenter_->keeps_pixels() && last_drawn_ == frame.image;
    // Every frame writes its start and end timestamps (the viewer's frames do not overlap).
    auto cmd = f.slot.begin(0, VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT, /*timed=*/true);
    if (!cmd) {
        return std::unexpected(cmd.error());
    }
    frame.cmd = *cmd;
    return std::optional<Frame>(frame);
}

void FrameLoop::begin_pass(const Frame& frame, VkRect2D area, const float (&clear)[3],
                           WindowPass pass) const {
    assert((pass != WindowPass::kKeepOutside || frame.holds_last_frame) &&
           "a kKeepOutside pass needs an image that holds the last frame");
    std::array<VkClearValue, 2> clears{};
    clears[0].color = {{clear[0], clear[1], clear[2], 1.0f}};
    clears[1].depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    begin.renderPass = pass == WindowPass::kPresent      ? render_pass_.get()
                       : pass == WindowPass::kBeforeCopy ? copy_render_pass_.get()
                                                         : keep_render_pass_.get();
    begin.framebuffer = frame.framebuffer;
    begin.renderArea = area;
    begin.clearValueCount = static_cast<uint32_t>(clears.size());
    begin.pClearValues = clears.data();
    vkCmdBeginRenderPass(frame.cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
}

void FrameLoop::to_present(const Frame& frame) const {
    VkImageMemoryBarrier b{};
    b.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER;
    b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    b.dstAccessMask = 0;  // presentation waits on the render-finished semaphore
    b.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    b.newLayout = presenter_->present_layout();
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image(frame.image);
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdPipelineBarrier(frame.cmd, VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0, 0, nullptr, 0, nullptr, 1, &b);
}

engine::Result<void> FrameLoop::end(const Frame& frame) {
    FrameData& f = frames_[frame.slot];
    f.slot.record_time(0, 1);
    presenter_->record_end_of_frame(frame.cmd);
    if (auto ended = f.slot.end(0, 2); !ended) {
        return ended;
    }
    // What the presenter orders the frame with (a swapchain: acquire's semaphore before, the
    // image's render-finished one after; MIT-SHM: only the fence).
    const SubmitSemaphores sync = presenter_->semaphores(frame.image, f.image_ready.get());
    engine::SubmitSync submit;
    submit.wait = sync.wait;
    submit.wait_stage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    submit.signal = sync.signal;
    if (auto submitted = f.slot.submit(context_->queue(), 0, submit); !submitted) {
        return submitted;
    }
    f.gpu_time_unread = true;
    last_drawn_ = frame.image;
    const VkFence fence = f.slot.fence();
    auto status = presenter_->present(frame.image, fence);
    if (!status) {
        note_error(status.error());
        return std::unexpected(status.error());
    }
    if (*status != engine::SwapchainStatus::kOk) {
        recreate_pending_ = true;
    }
    return {};
}

}  // namespace viewer

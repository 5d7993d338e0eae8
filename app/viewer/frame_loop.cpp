// app/viewer/frame_loop.cpp — swapchain (re)creation, acquire, submit, present, GPU timestamps.
#include "app/viewer/frame_loop.h"

#include <algorithm>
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

engine::Result<FrameLoop> FrameLoop::create(const engine::Context& context, Surface surface,
                                            VkExtent2D extent, bool vsync, GLFWwindow* shm_window) {
    FrameLoop loop;
    loop.context_ = &context;
    loop.vsync_ = vsync;
    loop.shm_window_ = shm_window;
    if (shm_window != nullptr) {
        // The X server reads the image's memory once the frame's fence has signalled.
        loop.present_layout_ = VK_IMAGE_LAYOUT_GENERAL;
    }
    // UNORM: the scene's shaders write values as they are (DESIGN.md's default encoding), as into
    // the capture's RGBA8 UNORM target, and ImGui's colours stay as ImGui means them.
    if (shm_window != nullptr) {
        loop.format_ = {ShmPresenter::kFormat, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR};
    } else {
        auto format = engine::choose_surface_format(
            context, surface.get(), {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM});
        if (!format) {
            return std::unexpected(format.error());
        }
        loop.format_ = *format;
    }
    loop.surface_ = std::move(surface);
    auto depth = engine::choose_depth_format(context);
    if (!depth) {
        return std::unexpected(depth.error());
    }
    loop.depth_format_ = *depth;
    // Two variants: left for presentation, or for the panel's copy into the image first.
    for (bool copy_after : {false, true}) {
        auto pass = engine::create_render_pass(
            context, window_pass_desc(
                         loop.format_.format, loop.depth_format_,
                         copy_after ? VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL : loop.present_layout_));
        if (!pass) {
            return std::unexpected(pass.error());
        }
        (copy_after ? loop.copy_render_pass_ : loop.render_pass_) = std::move(*pass);
    }
    for (FrameData& f : loop.frames_) {
        if (auto r = create_frame_data(context, f); !r) {
            return std::unexpected(r.error());
        }
    }
    auto idle_fence = engine::create_fence(context.device(), /*signaled=*/false);
    if (!idle_fence) {
        return std::unexpected(idle_fence.error());
    }
    loop.idle_fence_ = std::move(*idle_fence);
    if (auto made = loop.recreate(extent); !made) {
        return std::unexpected(made.error());
    }
    return loop;
}

FrameLoop::FrameLoop(FrameLoop&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)),
      surface_(std::move(other.surface_)),
      vsync_(other.vsync_),
      format_(other.format_),
      depth_format_(other.depth_format_),
      render_pass_(std::move(other.render_pass_)),
      copy_render_pass_(std::move(other.copy_render_pass_)),
      swapchain_(std::move(other.swapchain_)),
      shm_window_(other.shm_window_),
      shm_(std::move(other.shm_)),
      present_layout_(other.present_layout_),
      depth_(std::move(other.depth_)),
      framebuffers_(std::move(other.framebuffers_)),
      frames_(std::move(other.frames_)),
      idle_fence_(std::move(other.idle_fence_)),
      idle_pending_(other.idle_pending_),
      lost_(other.lost_),
      stuck_(other.stuck_),
      next_slot_(other.next_slot_),
      last_gpu_ms_(other.last_gpu_ms_),
      gpu_times_(std::move(other.gpu_times_)),
      recreate_pending_(other.recreate_pending_) {}

FrameLoop::~FrameLoop() {
    if (context_ != nullptr) {
        (void)wait_idle();  // teardown: a lost device has nothing left to wait for
        for (FrameData& f : frames_) {
            if (f.cmd != VK_NULL_HANDLE) {
                vkFreeCommandBuffers(context_->device(), context_->command_pool(), 1, &f.cmd);
            }
        }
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
    const bool any_in_flight =
        std::any_of(frames_.begin(), frames_.end(), [](const FrameData& f) { return f.in_flight; });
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
        f.in_flight = false;
        if (auto read = read_gpu_time(f); !read) {
            return read;
        }
    }
    return {};
}

engine::Result<void> FrameLoop::read_gpu_time(FrameData& f) {
    if (!f.queries || !f.timestamps_pending) {
        return {};
    }
    auto ms = engine::read_timestamps_ms(*context_, f.queries.get());
    if (!ms) {
        note_error(ms.error());
        return std::unexpected(ms.error());
    }
    f.timestamps_pending = false;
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
    for (uint32_t i = 0; i < (shm_ ? shm_->image_count() : swapchain_.image_count()); ++i) {
        const std::array<VkImageView, 2> views{shm_ ? shm_->view(i) : swapchain_.view(i),
                                               depth_.view()};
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
    auto zero = engine::Swapchain::surface_is_zero_sized(*context_, surface_.get());
    if (!zero) {
        return std::unexpected(zero.error());
    }
    if (*zero) {
        return false;
    }
    // The old swapchain's images may still be read by a pending frame.
    if (auto idle = wait_idle(); !idle) {
        return std::unexpected(idle.error());
    }
    if (shm_window_ != nullptr) {
        framebuffers_.clear();  // they name the old images
        shm_.reset();
        auto images = ShmPresenter::create(*context_, shm_window_, extent);
        if (!images) {
            return std::unexpected(images.error());
        }
        shm_.emplace(std::move(*images));
        if (auto targets = create_window_targets(); !targets) {
            return std::unexpected(targets.error());
        }
        recreate_pending_ = false;
        return true;
    }
    engine::SwapchainConfig config;
    config.extent = extent;
    config.vsync = vsync_;
    config.format = format_;
    config.extra_usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;  // the panel's copy, where supported
    auto fresh = engine::Swapchain::create(*context_, surface_.get(), config, swapchain_.get());
    if (!fresh) {
        return std::unexpected(fresh.error());
    }
    framebuffers_.clear();           // they name the old images
    swapchain_ = std::move(*fresh);  // retires and destroys the old one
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
    const bool none = shm_window_ != nullptr ? !shm_ : swapchain_.get() == VK_NULL_HANDLE;
    if (recreate_pending_ || none || current.width != window_extent.width ||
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
    if (f.in_flight) {
        const VkFence fence = f.fence.get();
        if (auto waited = engine::wait_for_fences(context_->device(), {&fence, 1}); !waited) {
            return std::unexpected(waited.error());
        }
        f.in_flight = false;
    }
    if (auto read = read_gpu_time(f); !read) {
        return std::unexpected(read.error());
    }
    Frame frame;
    frame.slot = slot;
    auto status = shm_ ? engine::Result<engine::SwapchainStatus>(engine::SwapchainStatus::kOk)
                       : swapchain_.acquire(f.image_ready.get(), frame.image);
    if (shm_) {
        frame.image = shm_->acquire();
    }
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
    frame.cmd = f.cmd;
    frame.extent = extent();
    frame.framebuffer = framebuffers_[frame.image].get();
    if (VkResult r = vkResetCommandBuffer(f.cmd, 0); r != VK_SUCCESS) {
        return engine::vk_fail("vkResetCommandBuffer", r);
    }
    VkCommandBufferBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    if (VkResult r = vkBeginCommandBuffer(f.cmd, &begin); r != VK_SUCCESS) {
        return engine::vk_fail("vkBeginCommandBuffer", r);
    }
    if (f.queries) {
        engine::record_timestamp_start(f.cmd, f.queries.get());
    }
    return std::optional<Frame>(frame);
}

void FrameLoop::begin_pass(const Frame& frame, VkRect2D area, const float (&clear)[3],
                           bool copy_after) const {
    std::array<VkClearValue, 2> clears{};
    clears[0].color = {{clear[0], clear[1], clear[2], 1.0f}};
    clears[1].depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    begin.renderPass = copy_after ? copy_render_pass_.get() : render_pass_.get();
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
    b.newLayout = present_layout_;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image(frame.image);
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdPipelineBarrier(frame.cmd, VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0, 0, nullptr, 0, nullptr, 1, &b);
}

engine::Result<void> FrameLoop::end(const Frame& frame) {
    FrameData& f = frames_[frame.slot];
    if (f.queries) {
        engine::record_timestamp_end(f.cmd, f.queries.get());
    }
    if (shm_) {
        // The X server reads the image as host memory once the fence has signalled: make the
        // pass's or the copy's writes available to the host.
        VkMemoryBarrier host{};
        host.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
        host.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
        host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
        vkCmdPipelineBarrier(
            f.cmd, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
            VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &host, 0, nullptr, 0, nullptr);
    }
    if (VkResult r = vkEndCommandBuffer(f.cmd); r != VK_SUCCESS) {
        return engine::vk_fail("vkEndCommandBuffer", r);
    }
    // Reset only now, right before the submit that signals it again: a frame abandoned after
    // begin() leaves its fence as it was.
    const VkFence fence = f.fence.get();
    if (VkResult r = vkResetFences(context_->device(), 1, &fence); r != VK_SUCCESS) {
        return engine::vk_fail("vkResetFences", r);
    }
    // A swapchain image is written after acquire signals, and presented after the frame signals;
    // a shared-memory image is free once present() returned, and read after the fence.
    const VkSemaphore wait = f.image_ready.get();
    const VkSemaphore signal = shm_ ? VK_NULL_HANDLE : swapchain_.render_finished(frame.image);
    const VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkSubmitInfo submit{};
    submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
    submit.waitSemaphoreCount = shm_ ? 0 : 1;
    submit.pWaitSemaphores = &wait;
    submit.pWaitDstStageMask = &wait_stage;
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &f.cmd;
    submit.signalSemaphoreCount = shm_ ? 0 : 1;
    submit.pSignalSemaphores = &signal;
    if (VkResult r = vkQueueSubmit(context_->queue(), 1, &submit, fence); r != VK_SUCCESS) {
        return engine::vk_fail("vkQueueSubmit", r);
    }
    f.in_flight = true;
    f.timestamps_pending = static_cast<bool>(f.queries);
    if (shm_) {
        if (auto shown = shm_->present(frame.image, fence); !shown) {
            note_error(shown.error());
            return shown;
        }
        return {};
    }
    auto status = swapchain_.present(frame.image);
    if (!status) {
        return std::unexpected(status.error());
    }
    if (*status != engine::SwapchainStatus::kOk) {
        recreate_pending_ = true;
    }
    return {};
}

const char* FrameLoop::present_name() const {
    return shm_window_ != nullptr ? "mit-shm" : engine::to_string(swapchain_.present_mode());
}

}  // namespace viewer

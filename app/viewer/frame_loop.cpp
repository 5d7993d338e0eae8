// app/viewer/frame_loop.cpp — swapchain (re)creation, acquire, submit, present, GPU timestamps.
#include "app/viewer/frame_loop.h"

#include <utility>

#include "engine/core/render_pass.h"

namespace viewer {

Surface::Surface(Surface&& other) noexcept
    : instance_(other.instance_), surface_(std::exchange(other.surface_, VK_NULL_HANDLE)) {}

Surface& Surface::operator=(Surface&& other) noexcept {
    if (this != &other) {
        if (surface_ != VK_NULL_HANDLE) {
            vkDestroySurfaceKHR(instance_, surface_, nullptr);
        }
        instance_ = other.instance_;
        surface_ = std::exchange(other.surface_, VK_NULL_HANDLE);
    }
    return *this;
}

Surface::~Surface() {
    if (surface_ != VK_NULL_HANDLE) {
        vkDestroySurfaceKHR(instance_, surface_, nullptr);
    }
}

namespace {

// The window's pass: colour only (the composite covers every pixel, ImGui draws on top), left in
// PRESENT_SRC_KHR for presentation.
engine::Result<engine::RenderPassHandle> create_window_pass(const engine::Context& context,
                                                            VkFormat format) {
    engine::RenderPassDesc desc;
    desc.name = "window";
    desc.color_format = format;
    desc.color_load = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    desc.color_final_layout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
    // The submit waits for the acquire semaphore at COLOR_ATTACHMENT_OUTPUT; the layout
    // transition from UNDEFINED must wait there too, not at the top of the pipe. Presentation
    // waits on the render-finished semaphore, so no dependency after.
    desc.before = {VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, 0};
    return engine::create_render_pass(context, desc);
}

engine::Result<void> create_frame_data(const engine::Context& context, FrameData& f) {
    const VkDevice device = context.device();
    VkCommandBufferAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
    alloc.commandPool = context.command_pool();
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    if (VkResult r = vkAllocateCommandBuffers(device, &alloc, &f.cmd); r != VK_SUCCESS) {
        return engine::vk_fail("vkAllocateCommandBuffers", r);
    }
    VkFenceCreateInfo fence_info{};
    fence_info.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
    fence_info.flags = VK_FENCE_CREATE_SIGNALED_BIT;  // the first begin() must not wait forever
    VkFence fence = VK_NULL_HANDLE;
    if (VkResult r = vkCreateFence(device, &fence_info, nullptr, &fence); r != VK_SUCCESS) {
        return engine::vk_fail("vkCreateFence", r);
    }
    f.fence = engine::FenceHandle(device, fence);
    VkSemaphoreCreateInfo sem_info{};
    sem_info.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
    VkSemaphore semaphore = VK_NULL_HANDLE;
    if (VkResult r = vkCreateSemaphore(device, &sem_info, nullptr, &semaphore); r != VK_SUCCESS) {
        return engine::vk_fail("vkCreateSemaphore", r);
    }
    f.image_ready = engine::SemaphoreHandle(device, semaphore);
    if (context.device_info().timestamp_period_ns > 0.0f) {
        VkQueryPoolCreateInfo query_info{};
        query_info.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
        query_info.queryType = VK_QUERY_TYPE_TIMESTAMP;
        query_info.queryCount = 2;
        VkQueryPool pool = VK_NULL_HANDLE;
        if (VkResult r = vkCreateQueryPool(device, &query_info, nullptr, &pool); r != VK_SUCCESS) {
            return engine::vk_fail("vkCreateQueryPool", r);
        }
        f.queries = engine::QueryPoolHandle(device, pool);
    }
    return {};
}

}  // namespace

engine::Result<FrameLoop> FrameLoop::create(const engine::Context& context, Surface surface,
                                            VkExtent2D extent, bool vsync) {
    FrameLoop loop;
    loop.context_ = &context;
    loop.vsync_ = vsync;
    // UNORM: the composite shader writes the output encoding itself (DESIGN.md: values as they
    // are by default, sRGB when asked), and ImGui's colours stay as ImGui means them.
    auto format = engine::choose_surface_format(
        context, surface.get(), {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM});
    if (!format) {
        return std::unexpected(format.error());
    }
    loop.format_ = *format;
    loop.surface_ = std::move(surface);
    auto pass = create_window_pass(context, loop.format_.format);
    if (!pass) {
        return std::unexpected(pass.error());
    }
    loop.render_pass_ = std::move(*pass);
    for (FrameData& f : loop.frames_) {
        if (auto r = create_frame_data(context, f); !r) {
            return std::unexpected(r.error());
        }
    }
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
      render_pass_(std::move(other.render_pass_)),
      swapchain_(std::move(other.swapchain_)),
      frames_(std::move(other.frames_)),
      next_slot_(other.next_slot_),
      last_gpu_ms_(other.last_gpu_ms_),
      swapchains_created_(other.swapchains_created_),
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

engine::Result<void> FrameLoop::wait_idle() const {
    if (context_ != nullptr) {
        if (VkResult r = vkDeviceWaitIdle(context_->device()); r != VK_SUCCESS) {
            return engine::vk_fail("vkDeviceWaitIdle", r);
        }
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
    // The old swapchain's images may still be read by presentation or a pending frame.
    if (auto idle = wait_idle(); !idle) {
        return std::unexpected(idle.error());
    }
    engine::SwapchainConfig config;
    config.extent = extent;
    config.vsync = vsync_;
    config.format = format_;
    auto fresh = engine::Swapchain::create(*context_, surface_.get(), config, render_pass_.get(),
                                           swapchain_.get());
    if (!fresh) {
        return std::unexpected(fresh.error());
    }
    swapchain_ = std::move(*fresh);  // retires and destroys the old one
    ++swapchains_created_;
    recreate_pending_ = false;
    return true;
}

engine::Result<std::optional<Frame>> FrameLoop::begin(VkExtent2D window_extent) {
    if (window_extent.width == 0 || window_extent.height == 0) {
        return std::optional<Frame>{};
    }
    const VkExtent2D current = swapchain_.extent();
    if (recreate_pending_ || swapchain_.get() == VK_NULL_HANDLE ||
        current.width != window_extent.width || current.height != window_extent.height) {
        auto made = recreate(window_extent);
        if (!made) {
            return std::unexpected(made.error());
        }
        if (!*made) {
            return std::optional<Frame>{};
        }
    }
    const uint32_t slot = next_slot_;
    FrameData& f = frames_[slot];
    VkFence fence = f.fence.get();
    // Bounded, like the capture's: a device that stops signalling ends the viewer with a message
    // instead of freezing its window.
    constexpr uint64_t kFenceTimeoutNs = 60ull * 1000 * 1000 * 1000;
    if (VkResult r = vkWaitForFences(context_->device(), 1, &fence, VK_TRUE, kFenceTimeoutNs);
        r == VK_TIMEOUT) {
        return engine::fail(engine::Error::Kind::kVulkan,
                            "a frame did not finish within 60 s (vkWaitForFences)", r);
    } else if (r != VK_SUCCESS) {
        return engine::vk_fail("vkWaitForFences", r);
    }
    if (f.queries && f.timestamps_written) {
        uint64_t stamps[2] = {0, 0};
        const VkResult q =
            vkGetQueryPoolResults(context_->device(), f.queries.get(), 0, 2, sizeof(stamps), stamps,
                                  sizeof(uint64_t), VK_QUERY_RESULT_64_BIT);
        if (q == VK_SUCCESS) {
            last_gpu_ms_ = double(stamps[1] - stamps[0]) *
                           double(context_->device_info().timestamp_period_ns) * 1e-6;
        } else if (q != VK_NOT_READY) {  // no GPU time is fine; a lost device is not
            return engine::vk_fail("vkGetQueryPoolResults (frame timestamps)", q);
        }
    }
    Frame frame;
    frame.slot = slot;
    auto status = swapchain_.acquire(f.image_ready.get(), frame.image);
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
    if (VkResult r = vkResetFences(context_->device(), 1, &fence); r != VK_SUCCESS) {
        return engine::vk_fail("vkResetFences", r);
    }
    next_slot_ = (next_slot_ + 1) % kFramesInFlight;

    frame.cmd = f.cmd;
    frame.extent = swapchain_.extent();
    frame.framebuffer = swapchain_.framebuffer(frame.image);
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
        vkCmdResetQueryPool(f.cmd, f.queries.get(), 0, 2);
        vkCmdWriteTimestamp(f.cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, f.queries.get(), 0);
    }
    return std::optional<Frame>(frame);
}

engine::Result<void> FrameLoop::end(const Frame& frame) {
    FrameData& f = frames_[frame.slot];
    if (f.queries) {
        vkCmdWriteTimestamp(f.cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, f.queries.get(), 1);
        f.timestamps_written = true;
    }
    if (VkResult r = vkEndCommandBuffer(f.cmd); r != VK_SUCCESS) {
        return engine::vk_fail("vkEndCommandBuffer", r);
    }
    const VkSemaphore wait = f.image_ready.get();
    const VkSemaphore signal = swapchain_.render_finished(frame.image);
    const VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkSubmitInfo submit{};
    submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
    submit.waitSemaphoreCount = 1;
    submit.pWaitSemaphores = &wait;
    submit.pWaitDstStageMask = &wait_stage;
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &f.cmd;
    submit.signalSemaphoreCount = 1;
    submit.pSignalSemaphores = &signal;
    if (VkResult r = vkQueueSubmit(context_->queue(), 1, &submit, f.fence.get()); r != VK_SUCCESS) {
        return engine::vk_fail("vkQueueSubmit", r);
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

}  // namespace viewer

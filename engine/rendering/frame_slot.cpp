// engine/rendering/frame_slot.cpp — a frame in flight's command buffers, fence and timestamps.
#include "engine/rendering/frame_slot.h"

#include <chrono>
#include <utility>

#include "engine/core/commands.h"

namespace engine {

namespace {

double now_ms() {
    using Clock = std::chrono::steady_clock;
    return std::chrono::duration<double, std::milli>(Clock::now().time_since_epoch()).count();
}

}  // namespace

Result<FrameSlot> FrameSlot::create(const Context& context, uint32_t command_buffers,
                                    uint32_t timestamps) {
    if (command_buffers == 0 || command_buffers > kMaxCommandBuffers) {
        return fail(Error::Kind::kVulkan, "FrameSlot::create: command_buffers must be 1 or 2");
    }
    FrameSlot s;
    s.context_ = &context;  // from here the destructor frees what was allocated
    for (uint32_t i = 0; i < command_buffers; ++i) {
        auto cmd = allocate_command_buffer(context);
        if (!cmd) {
            return std::unexpected(cmd.error());
        }
        s.cmds_[i] = *cmd;
    }
    // Unsignalled: waited for only once submitted (pending()).
    auto fence = create_fence(context.device(), /*signaled=*/false);
    if (!fence) {
        return std::unexpected(fence.error());
    }
    s.fence_ = std::move(*fence);
    auto queries = TimestampQueries::create(context, timestamps);
    if (!queries) {
        return std::unexpected(queries.error());
    }
    s.queries_ = std::move(*queries);
    return s;
}

FrameSlot::FrameSlot(FrameSlot&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)),
      cmds_(std::exchange(other.cmds_, {})),
      writes_times_(other.writes_times_),
      fence_(std::move(other.fence_)),
      queries_(std::move(other.queries_)),
      pending_(std::exchange(other.pending_, false)),
      timed_(other.timed_),
      submitted_ms_(other.submitted_ms_) {}

FrameSlot& FrameSlot::operator=(FrameSlot&& other) noexcept {
    if (this != &other) {
        free_command_buffers();
        context_ = std::exchange(other.context_, nullptr);
        cmds_ = std::exchange(other.cmds_, {});
        writes_times_ = other.writes_times_;
        fence_ = std::move(other.fence_);
        queries_ = std::move(other.queries_);
        pending_ = std::exchange(other.pending_, false);
        timed_ = other.timed_;
        submitted_ms_ = other.submitted_ms_;
    }
    return *this;
}

FrameSlot::~FrameSlot() {
    free_command_buffers();
}

void FrameSlot::free_command_buffers() {
    if (context_ == nullptr) {
        return;
    }
    for (VkCommandBuffer& cmd : cmds_) {
        if (cmd != VK_NULL_HANDLE) {
            vkFreeCommandBuffers(context_->device(), context_->command_pool(), 1, &cmd);
            cmd = VK_NULL_HANDLE;
        }
    }
}

Result<VkCommandBuffer> FrameSlot::begin(uint32_t index, VkCommandBufferUsageFlags usage,
                                         bool timed) {
    VkCommandBuffer cmd = cmds_[index];
    writes_times_[index] = false;  // until the timestamps are recorded below
    if (VkResult res = vkResetCommandBuffer(cmd, 0); res != VK_SUCCESS) {
        return vk_fail("vkResetCommandBuffer", res);
    }
    VkCommandBufferBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    begin.flags = usage;
    if (VkResult res = vkBeginCommandBuffer(cmd, &begin); res != VK_SUCCESS) {
        return vk_fail("vkBeginCommandBuffer", res);
    }
    if (timed && queries_) {
        // The reset must come first, outside any render pass.
        queries_.record_reset(cmd);
        queries_.record_write(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0);
        writes_times_[index] = true;
    }
    return cmd;
}

void FrameSlot::record_time(uint32_t index, uint32_t query) const {
    if (writes_times_[index]) {
        queries_.record_write(cmds_[index], VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, query);
    }
}

Result<void> FrameSlot::end(uint32_t index, uint32_t written) const {
    if (writes_times_[index]) {
        queries_.record_copy(cmds_[index], written);
    }
    if (VkResult res = vkEndCommandBuffer(cmds_[index]); res != VK_SUCCESS) {
        return vk_fail("vkEndCommandBuffer", res);
    }
    return {};
}

Result<void> FrameSlot::submit(VkQueue queue, uint32_t index, const SubmitSync& sync) {
    VkFence fence = fence_.get();
    // Reset only now, right before the submit that signals it again: a frame abandoned after
    // begin() leaves the fence as it was.
    if (VkResult res = vkResetFences(context_->device(), 1, &fence); res != VK_SUCCESS) {
        return vk_fail("vkResetFences (frame)", res);
    }
    const VkCommandBuffer cmd = cmds_[index];
    VkSubmitInfo submit{};
    submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
    submit.waitSemaphoreCount = sync.wait != VK_NULL_HANDLE ? 1 : 0;
    submit.pWaitSemaphores = &sync.wait;
    submit.pWaitDstStageMask = &sync.wait_stage;
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    submit.signalSemaphoreCount = sync.signal != VK_NULL_HANDLE ? 1 : 0;
    submit.pSignalSemaphores = &sync.signal;
    submitted_ms_ = now_ms();
    if (VkResult res = vkQueueSubmit(queue, 1, &submit, fence); res != VK_SUCCESS) {
        return vk_fail("vkQueueSubmit (frame)", res);
    }
    pending_ = true;
    timed_ = writes_times_[index];
    return {};
}

Result<double> FrameSlot::wait() {
    if (!pending_) {
        return fail(Error::Kind::kVulkan, "wait() on a frame slot that was not submitted");
    }
    const VkFence fence = fence_.get();
    if (auto waited = wait_for_fences(context_->device(), {&fence, 1}, "vkWaitForFences (frame)");
        !waited) {
        return std::unexpected(waited.error());
    }
    pending_ = false;
    return now_ms() - submitted_ms_;
}

Result<std::optional<double>> FrameSlot::gpu_ms(uint32_t from, uint32_t to) const {
    if (!timed_) {
        return std::optional<double>{};
    }
    return queries_.ms_between(from, to);
}

}  // namespace engine

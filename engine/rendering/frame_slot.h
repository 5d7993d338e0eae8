// engine/rendering/frame_slot.h — one frame in flight: its command buffers, the fence its
// submission signals, its timestamp queries, whether it is pending and when it was submitted.
//
// The offscreen renderer (offscreen.h: two command buffers a slot, untimed and timed, each
// submitted again while its frame is unchanged, and a read-back buffer) and the viewer's frame
// loop (app/viewer/frame_loop.h: one command buffer recorded anew each frame, and the semaphore
// acquire signals) keep one FrameSlot per frame in flight. A frame is recorded between begin()
// and end(), submitted with submit() and collected with wait(); gpu_ms() then reads the times the
// frame's own command buffer copied for the host (TimestampQueries). Waits are bounded
// (engine::kGpuTimeoutNs), so a device that stops answering ends in an error, not a hang.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <optional>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/handle.h"
#include "engine/core/timestamps.h"

namespace engine {

/// The semaphores a frame's submission waits for and signals (a swapchain's); none by default.
struct SubmitSync {
    VkSemaphore wait = VK_NULL_HANDLE;
    VkPipelineStageFlags wait_stage = 0;  ///< the stage that waits for `wait`
    VkSemaphore signal = VK_NULL_HANDLE;
};

class FrameSlot {
  public:
    static constexpr uint32_t kMaxCommandBuffers = 2;

    /// `command_buffers` (1 to kMaxCommandBuffers) primary command buffers from the context's
    /// pool, an unsignalled fence and `timestamps` timestamp queries (1 to
    /// TimestampQueries::kMaxCount; none where the queue has no timestamps: can_time() false).
    static Result<FrameSlot> create(const Context& context, uint32_t command_buffers,
                                    uint32_t timestamps);

    FrameSlot() = default;
    FrameSlot(FrameSlot&& other) noexcept;
    FrameSlot& operator=(FrameSlot&& other) noexcept;
    FrameSlot(const FrameSlot&) = delete;
    FrameSlot& operator=(const FrameSlot&) = delete;
    /// Frees the command buffers (a moved-from slot frees nothing). The owner first waits for
    /// what it submitted: a pending frame's command buffer must not be freed.
    ~FrameSlot();

    VkCommandBuffer command_buffer(uint32_t index) const { return cmds_[index]; }
    VkFence fence() const { return fence_.get(); }
    /// Whether frames can write timestamps (the queue has them).
    bool can_time() const { return static_cast<bool>(queries_); }
    /// Submitted, and not yet seen to finish (wait() or note_finished()).
    bool pending() const { return pending_; }

    /// Resets command buffer `index` and begins it with `usage` (0 for a buffer that is submitted
    /// again). Where `timed` and can_time(), also records the reset of the queries and timestamp 0
    /// at the top of the pipe: the buffer then writes timestamps, and its frames have GPU times.
    Result<VkCommandBuffer> begin(uint32_t index, VkCommandBufferUsageFlags usage, bool timed);
    /// Where command buffer `index` writes timestamps, records timestamp `query` once the
    /// commands before it have finished (bottom of the pipe); otherwise nothing.
    void record_time(uint32_t index, uint32_t query) const;
    /// Where command buffer `index` writes timestamps, records the copy of the first `written`
    /// (each recorded before) for the host; then ends the buffer.
    Result<void> end(uint32_t index, uint32_t written) const;

    /// Resets the fence and submits command buffer `index` (recorded with begin()/end()) with
    /// `sync`; the slot is then pending. Waits for nothing: the caller has collected the slot's
    /// previous frame.
    Result<void> submit(VkQueue queue, uint32_t index, const SubmitSync& sync = {});
    /// Waits (bounded) for the pending frame and returns the host milliseconds from its
    /// vkQueueSubmit until the fence was seen signalled. A slot that is not pending is an error;
    /// after a failed wait the frame still counts as pending.
    Result<double> wait();
    /// The caller saw the pending frame finish another way (a fence submitted after it).
    void note_finished() { pending_ = false; }
    /// Milliseconds from timestamp `from` to `to` of the frame submitted last, once it finished;
    /// nullopt where that frame wrote no timestamps or the clock went backwards.
    Result<std::optional<double>> gpu_ms(uint32_t from, uint32_t to) const;

  private:
    void free_command_buffers();

    const Context* context_ = nullptr;  // null: nothing to free (default-made or moved from)
    std::array<VkCommandBuffer, kMaxCommandBuffers> cmds_{};
    std::array<bool, kMaxCommandBuffers> writes_times_{};  // as begin() last recorded each
    FenceHandle fence_;
    TimestampQueries queries_;
    bool pending_ = false;
    bool timed_ = false;  // the frame submitted last writes timestamps
    double submitted_ms_ = 0.0;
};

}  // namespace engine

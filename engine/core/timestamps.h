// engine/core/timestamps.h — a frame's timestamp queries, copied to the host by the frame itself.
//
// The command buffer that writes the timestamps also copies them into a small host-visible buffer
// (vkCmdCopyQueryPoolResults), which the host reads once the frame's fence has signalled, instead
// of calling vkGetQueryPoolResults: lavapipe (Mesa 22.3, lvp_query.c) begins that with
// vkDeviceWaitIdle, so reading one frame's times would wait for the next frame in flight as well.
// One per frame slot (engine/rendering/frame_slot.h), so the offscreen renderer and the viewer's
// frame loop time their frames the same way; docs/bench.md has the measurements behind it.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>

#include "engine/core/buffer.h"
#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/handle.h"

namespace engine {

class TimestampQueries {
  public:
    /// Queries whose results a frame can copy, at most kMaxCount.
    static constexpr uint32_t kMaxCount = 4;

    /// `count` timestamp queries and the buffer their results are copied into, or an empty object
    /// (operator bool false) when the queue has no timestamps (DeviceInfo::timestamp_period_ns 0).
    static Result<TimestampQueries> create(const Context& context, uint32_t count);

    TimestampQueries() = default;

    explicit operator bool() const { return static_cast<bool>(pool_); }
    uint32_t count() const { return count_; }

    /// Records the reset of every query: first in the command buffer, outside a render pass.
    void record_reset(VkCommandBuffer cmd) const;
    /// Records timestamp `query` once the earlier commands have reached `stage`.
    void record_write(VkCommandBuffer cmd, VkPipelineStageFlagBits stage, uint32_t query) const;
    /// Records the copy of the first `written` results (each written before it, in this command
    /// buffer) into the host buffer, and the barrier that makes them visible to the host once the
    /// fence has signalled. Last in the command buffer, outside a render pass.
    void record_copy(VkCommandBuffer cmd, uint32_t written) const;

    /// Milliseconds from timestamp `from` to timestamp `to` as the frame that recorded the copy
    /// left them, once its fence has signalled; nullopt where the clock went backwards (a counter
    /// wrapped). Fails only where the host cannot see the memory (vkInvalidateMappedMemoryRanges).
    Result<std::optional<double>> ms_between(uint32_t from, uint32_t to) const;

  private:
    QueryPoolHandle pool_;
    Buffer results_;  // kReadback: count_ uint64_t
    uint32_t count_ = 0;
    double period_ms_ = 0.0;
};

}  // namespace engine

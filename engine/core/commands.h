// engine/core/commands.h — what a frame in flight owns besides its images: a command buffer, a
// fence, semaphores and a pair of timestamp queries, and the bounded waits on them.
//
// The offscreen renderer (engine/rendering/offscreen.cpp) and the viewer's frame loop
// (app/viewer/frame_loop.cpp) both keep one of each per frame slot; they are created and waited
// for here, so both ends of vkshade give up on a device that stops answering the same way: after
// kGpuTimeoutNs, with one line, instead of hanging.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>
#include <span>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/handle.h"

namespace engine {

/// How long any wait for the GPU (a fence, a swapchain image) may take before vkshade calls the
/// device unresponsive. Generous: a 1M-triangle frame on lavapipe takes well under a second.
inline constexpr uint64_t kGpuTimeoutNs = 60ull * 1000 * 1000 * 1000;

/// One primary command buffer from the context's pool; the caller frees it with
/// vkFreeCommandBuffers (it lives as long as the frame slot that owns it).
Result<VkCommandBuffer> allocate_command_buffer(const Context& context);

/// A fence, signalled from the start when `signaled` (a slot's first wait then returns at once).
Result<FenceHandle> create_fence(VkDevice device, bool signaled);

Result<SemaphoreHandle> create_semaphore(VkDevice device);

/// A pool of `count` timestamp queries (the viewer's two: start, end), or an empty handle when the
/// queue has no timestamps (DeviceInfo::timestamp_period_ns == 0).
Result<QueryPoolHandle> create_timestamp_queries(const Context& context, uint32_t count = 2);

/// Waits at most kGpuTimeoutNs for all of `fences`. A timeout is an error that says so; `call`
/// names the wait in other errors ("vkWaitForFences (frame) failed: VK_ERROR_DEVICE_LOST").
Result<void> wait_for_fences(VkDevice device, std::span<const VkFence> fences,
                             const char* call = "vkWaitForFences");

/// The milliseconds between the two timestamps of `queries`, once the frame that wrote them has
/// finished; nullopt when they are not available (VK_NOT_READY). Other results are errors.
Result<std::optional<double>> read_timestamps_ms(const Context& context, VkQueryPool queries);

/// Records the reset of both queries and the start timestamp (at the top of the command buffer).
void record_timestamp_start(VkCommandBuffer cmd, VkQueryPool queries);
/// Records the end timestamp (at the bottom of the command buffer).
void record_timestamp_end(VkCommandBuffer cmd, VkQueryPool queries);

}  // namespace engine

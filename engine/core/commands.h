// engine/core/commands.h — what a frame in flight owns besides its images and timestamps: a
// command buffer, a fence, semaphores, and the bounded waits on them.
//
// The frame slots (engine/rendering/frame_slot.h) that the offscreen renderer and the viewer's
// frame loop keep are made of these and wait with wait_for_fences, as the viewer's other waits
// do, so both ends of vkshade give up on a device that stops answering the same way: after
// kGpuTimeoutNs, with one line, instead of hanging.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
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

/// Waits at most kGpuTimeoutNs for all of `fences`. A timeout is an error that says so; `call`
/// names the wait in other errors ("vkWaitForFences (frame) failed: VK_ERROR_DEVICE_LOST").
Result<void> wait_for_fences(VkDevice device, std::span<const VkFence> fences,
                             const char* call = "vkWaitForFences");

}  // namespace engine

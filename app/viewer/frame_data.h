// app/viewer/frame_data.h — what one frame in flight owns: its command buffer, the fence its
// submission signals, the semaphore acquire signals and its timestamp queries.
#pragma once

#include <vulkan/vulkan.h>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/handle.h"

namespace viewer {

struct FrameData {
    VkCommandBuffer cmd = VK_NULL_HANDLE;  // freed by ~FrameLoop
    engine::FenceHandle fence;
    engine::SemaphoreHandle image_ready;
    engine::QueryPoolHandle queries;  // start and end timestamps
    bool in_flight = false;           // submitted, not yet waited for (its fence will signal)
    bool timestamps_pending = false;  // written by a frame whose times were not read yet
};

/// Allocates `f`'s command buffer and creates its fence (unsignalled), semaphore and queries.
engine::Result<void> create_frame_data(const engine::Context& context, FrameData& f);

}  // namespace viewer

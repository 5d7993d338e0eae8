// app/viewer/frame_data.h — what one frame in flight owns: a FrameSlot (its command buffer, the
// fence its submission signals, its start and end timestamps) and the semaphore acquire signals.
#pragma once

#include <vulkan/vulkan.h>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/handle.h"
#include "engine/rendering/frame_slot.h"

namespace viewer {

struct FrameData {
    engine::FrameSlot slot;  // one command buffer, recorded anew every frame; timestamps 0 and 1
    engine::SemaphoreHandle image_ready;
    bool gpu_time_unread = false;  // submitted; its GPU time not yet read (once a frame)
};

/// Creates `f`'s slot (command buffer, unsignalled fence, timestamps) and semaphore.
engine::Result<void> create_frame_data(const engine::Context& context, FrameData& f);

}  // namespace viewer

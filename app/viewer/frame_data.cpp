// app/viewer/frame_data.cpp — a frame in flight's objects, made once for the viewer's life.
#include "app/viewer/frame_data.h"

#include <utility>

#include "engine/core/commands.h"

namespace viewer {

engine::Result<void> create_frame_data(const engine::Context& context, FrameData& f) {
    // The frame's start and end: its GPU time is the interval between them.
    auto slot = engine::FrameSlot::create(context, 1, 2);
    if (!slot) {
        return std::unexpected(slot.error());
    }
    f.slot = std::move(*slot);
    auto semaphore = engine::create_semaphore(context.device());
    if (!semaphore) {
        return std::unexpected(semaphore.error());
    }
    f.image_ready = std::move(*semaphore);
    return {};
}

}  // namespace viewer

// app/viewer/frame_data.cpp — a frame in flight's objects, made once for the viewer's life.
#include "app/viewer/frame_data.h"

#include <utility>

#include "engine/core/commands.h"

namespace viewer {

engine::Result<void> create_frame_data(const engine::Context& context, FrameData& f) {
    auto cmd = engine::allocate_command_buffer(context);
    if (!cmd) {
        return std::unexpected(cmd.error());
    }
    f.cmd = *cmd;
    // Waited for only once submitted (FrameData::in_flight).
    auto fence = engine::create_fence(context.device(), /*signaled=*/false);
    if (!fence) {
        return std::unexpected(fence.error());
    }
    f.fence = std::move(*fence);
    auto semaphore = engine::create_semaphore(context.device());
    if (!semaphore) {
        return std::unexpected(semaphore.error());
    }
    f.image_ready = std::move(*semaphore);
    auto queries = engine::create_timestamp_queries(context);
    if (!queries) {
        return std::unexpected(queries.error());
    }
    f.queries = std::move(*queries);
    return {};
}

}  // namespace viewer

// engine/offscreen.h — headless rendering: frames in flight into one offscreen target, read back.
//
// Each frame slot has its own command buffer, fence, read-back buffer and timestamp queries, so a
// capture can record and submit frame k+1 while frame k is being read back and encoded. The colour
// and depth attachments are shared; the render pass's external dependencies order the frames.
#pragma once

#include <vulkan/vulkan.h>

#include <optional>
#include <vector>

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/error.h"
#include "engine/handle.h"
#include "engine/image.h"
#include "engine/render_target.h"
#include "engine/renderer.h"

namespace engine {

struct FrameTiming {
    double cpu_ms = 0.0;           ///< host time from recording to the fence, read-back included
    std::optional<double> gpu_ms;  ///< timestamp queries; nullopt without timestamp support
};

class OffscreenRenderer {
  public:
    static Result<OffscreenRenderer> create(const Context& context, ColorFormat format,
                                            uint32_t width, uint32_t height,
                                            uint32_t frames_in_flight = 2, MeshLoader loader = {});
    OffscreenRenderer() = default;
    OffscreenRenderer(OffscreenRenderer&&) noexcept = default;
    OffscreenRenderer& operator=(OffscreenRenderer&&) noexcept = default;
    ~OffscreenRenderer();

    /// Records and submits one frame of `params` at time t into the next free slot, waiting for
    /// that slot's previous frame first (which must have been collected with wait()). Returns the
    /// slot.
    Result<uint32_t> submit(const SceneParams& params, double t);

    /// Waits for the frame in `slot` and returns its timing; its pixels are then readable with
    /// read_rgba8 / read_rgba32f until the slot is submitted again.
    Result<FrameTiming> wait(uint32_t slot);

    Result<ImageRgba8> read_rgba8(uint32_t slot) const;
    Result<ImageRgba32f> read_rgba32f(uint32_t slot) const;

    /// submit + wait + read, for tests and one-off frames.
    Result<ImageRgba32f> render_rgba32f(const SceneParams& params, double t = 0.0);
    Result<ImageRgba8> render_rgba8(const SceneParams& params, double t = 0.0);

    const SceneRenderer& scene() const { return scene_; }
    const RenderTarget& target() const { return target_; }
    uint32_t frames_in_flight() const { return static_cast<uint32_t>(slots_.size()); }

  private:
    struct Slot {
        VkCommandBuffer cmd = VK_NULL_HANDLE;  // freed with the pool in the destructor
        FenceHandle fence;
        QueryPoolHandle queries;
        Buffer readback;
        bool pending = false;  // submitted, not yet waited for
        double submit_start_ms = 0.0;
    };

    const Context* context_ = nullptr;
    RenderTarget target_;
    SceneRenderer scene_;
    std::vector<Slot> slots_;
    uint32_t next_slot_ = 0;
};

}  // namespace engine

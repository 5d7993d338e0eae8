// engine/rendering/offscreen.h — headless rendering: frames in flight into one offscreen target,
// read back.
//
// Each frame slot (a FrameSlot, frame_slot.h: command buffers, fence, timestamp queries) has its
// own read-back buffer, so a capture can record and submit frame k+1 while frame k is being read
// back and encoded. The colour and depth attachments are shared; the render pass's external
// dependencies order the frames.
// With the throughput shortcuts on (set_shortcuts, engine/rendering/shortcuts.h) a slot submits
// its recorded command buffer again while the frame's RecordedPass is unchanged, and a depth-free
// frame over the previous frame's pixels keeps the colour image; a steady frame then only
// rewrites its uniform buffer. No frame creates a Vulkan object.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "engine/core/buffer.h"
#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/image/image.h"
#include "engine/rendering/frame_slot.h"
#include "engine/rendering/render_target.h"
#include "engine/rendering/renderer.h"

namespace engine {

/// What one frame cost. Not the frame interval: with frames in flight, frames overlap, so the
/// interval between frames is the caller's to measure (the capture does).
struct FrameTiming {
    double latency_ms = 0.0;        ///< host time from vkQueueSubmit until wait() saw the fence
    std::optional<double> gpu_ms;   ///< timestamps around the render pass (clear and draws) only
    std::optional<double> copy_ms;  ///< timestamps around the read-back copy; nullopt: no copy
};

/// Whether frames are copied into host-visible buffers for read_*: a render-only capture
/// (`--format none`) needs no pixels and records no copy.
enum class ReadBack { kCopy, kNone };

/// What a submitted frame draws: the scene, or only the clear (the bench's floor).
enum class FrameContent { kScene, kClearOnly };

/// Whether a submitted frame writes timestamps (FrameTiming::gpu_ms). Timestamps are not free on
/// every device, so a long capture times a sample of its frames (--gpu-time-every).
enum class GpuTime { kMeasure, kSkip };

/// What the offscreen renderer did, for tests and --verbose.
struct OffscreenCounters {
    uint64_t frames_submitted = 0;
    uint64_t command_buffers_recorded = 0;  ///< re-records; the rest re-submitted as recorded
    uint64_t colour_kept_frames = 0;        ///< frames that kept the colour image, not cleared
};

/// What a frame slot records in place of the scene's own render pass: engine/view's compare
/// views draw both shading modes into float images and composite them into the renderer's
/// target. The renderer keeps the slots (command buffers, fences, timestamps, read-back).
class FramePass {
  public:
    virtual ~FramePass() = default;
    /// Builds what frames of `params` at t need (OffscreenRenderer::prepare).
    virtual Result<void> prepare(const SceneParams& params, double t) = 0;
    /// Records into `cmd` everything that leaves the frame in `target`: the pass's own work
    /// outside any render pass, then the target's render pass begun and ended here (which leaves
    /// colour ready for the read-back copy). Slot `slot`'s previous frame has finished.
    virtual Result<void> record(VkCommandBuffer cmd, uint32_t slot, const RenderTarget& target,
                                const SceneParams& params, double t) = 0;
    /// The scene renderer that draws the frames (for counters and pipelines).
    virtual const SceneRenderer& scene() const = 0;
};

class OffscreenRenderer {
  public:
    /// `cache` (may be VK_NULL_HANDLE) is used for every pipeline the scene builds.
    static Result<OffscreenRenderer> create(const Context& context, ColorFormat format,
                                            uint32_t width, uint32_t height,
                                            uint32_t frames_in_flight = 2, MeshLoader loader = {},
                                            VkPipelineCache cache = VK_NULL_HANDLE,
                                            ReadBack read_back = ReadBack::kCopy);
    OffscreenRenderer() = default;
    OffscreenRenderer(OffscreenRenderer&&) noexcept = default;
    OffscreenRenderer& operator=(OffscreenRenderer&&) noexcept = default;
    ~OffscreenRenderer();

    /// Builds what a frame of `params` at t needs (the mesh, its upload, the pipelines) without
    /// rendering it: a caller that does this before writing anything refuses a mesh beyond the
    /// device's memory, or is stopped by a signal while tessellating, with nothing on disk.
    Result<void> prepare(const SceneParams& params, double t) {
        return frame_pass_ != nullptr ? frame_pass_->prepare(params, t) : scene_.prepare(params, t);
    }

    /// From the next submit on, slots record `pass` (not owned; it must outlive this renderer's
    /// frames, or be reset to nullptr) instead of the scene. A frame pass is re-recorded for
    /// every frame. The target's format is the pass's output (UNORM: the pass encodes).
    void set_frame_pass(FramePass* pass) { frame_pass_ = pass; }

    /// Records and submits one frame of `params` at time t into the next free slot, waiting for
    /// that slot's previous frame first (which must have been collected with wait()). Returns the
    /// slot.
    Result<uint32_t> submit(const SceneParams& params, double t,
                            FrameContent content = FrameContent::kScene,
                            GpuTime gpu = GpuTime::kMeasure);

    /// Waits for the frame in `slot` and returns its timing; its pixels are then readable with
    /// read_rgba8 / read_rgba32f until the slot is submitted again.
    Result<FrameTiming> wait(uint32_t slot);

    Result<ImageRgba8> read_rgba8(uint32_t slot) const;
    Result<ImageRgba32f> read_rgba32f(uint32_t slot) const;
    /// The frame in `slot` as tightly packed RGBA8 bytes in its mapped read-back buffer, made
    /// visible to the host: no copy. Valid until the slot is submitted again (the capture's
    /// encoders read it in place and release the slot when done).
    Result<std::span<const uint8_t>> mapped_rgba8(uint32_t slot) const;
    /// The slot the next submit() renders into.
    uint32_t next_slot() const { return next_slot_; }

    /// submit + wait + read, for tests and one-off frames.
    Result<ImageRgba32f> render_rgba32f(const SceneParams& params, double t = 0.0);
    Result<ImageRgba8> render_rgba8(const SceneParams& params, double t = 0.0);

    const SceneRenderer& scene() const {
        return frame_pass_ != nullptr ? frame_pass_->scene() : scene_;
    }
    /// The throughput shortcuts (engine/rendering/shortcuts.h) from the next submit on: the scene
    /// renderer's (flat inputs, depth-free, with the target's depth-free passes) and this
    /// renderer's own (kept colour, re-submission). None until set; the capture, the bench and the
    /// report set Shortcuts::all().
    void set_shortcuts(const Shortcuts& shortcuts);
    const Shortcuts& shortcuts() const { return shortcuts_; }
    /// The scene renderer's probe output (SceneRenderer::set_probe_output).
    void set_probe_output(ProbeOutput output) { scene_.set_probe_output(output); }
    const RenderTarget& target() const { return target_; }
    uint32_t frames_in_flight() const { return static_cast<uint32_t>(slots_.size()); }
    const OffscreenCounters& counters() const { return counters_; }

  private:
    /// The pass a slot's command buffer holds, once recorded.
    struct Recording {
        std::optional<RecordedPass> recorded;
    };
    struct Slot {
        /// Command buffer [0] records without timestamps, [1] with: a capture that times every
        /// Nth frame alternates between two recordings instead of re-recording one.
        FrameSlot frame;  // three timestamps: before, after the render pass, after the copy
        std::array<Recording, 2> recordings;
        Buffer readback;  // empty with ReadBack::kNone
    };
    template <typename Draw>
    Result<void> record_slot(uint32_t index, bool timed, Draw&& draw);
    Result<void> create_slot(VkDeviceSize readback_bytes);
    Result<void> read_timestamps(const Slot& slot, FrameTiming& timing) const;

    const Context* context_ = nullptr;
    RenderTarget target_;
    SceneRenderer scene_;
    FramePass* frame_pass_ = nullptr;
    Shortcuts shortcuts_;
    /// The last frame submitted, where a next one could keep its colour (covered_frame).
    std::optional<CoveredFrame> covered_;
    std::vector<Slot> slots_;
    uint32_t next_slot_ = 0;
    ReadBack read_back_ = ReadBack::kCopy;
    OffscreenCounters counters_;
};

}  // namespace engine

// app/capture/capture_loop.h — the capture's frame loop: submit, wait, read back, hand over, time.
//
// Frames are rendered with the renderer's frames in flight (frame k+1 renders while frame k is
// read back and encoded). Each frame's interval is the wall time between two consecutive frames
// handed to the encoders (for --format none: finished), the figure a user's throughput is made
// of; the GPU time and the submit-to-fence latency come from the renderer. The loop allocates
// nothing per frame: a fixed ring of frames in flight, pixels encoded where they were read back
// (app/capture/encoder_pool.h), a reserved or streamed log.
#pragma once

#include <functional>
#include <optional>

#include "app/capture/encoder_pool.h"
#include "app/capture/frame_log.h"
#include "app/capture/video_writer.h"
#include "app/cli/options.h"
#include "engine/core/error.h"
#include "engine/rendering/offscreen.h"

namespace app {

/// How far the loop got: frames [first, end) were handed over; `error` is the Vulkan failure
/// that ended it early (a lost device, memory), if one did.
struct LoopOutcome {
    int end = 0;
    std::optional<engine::Error> error;
};

/// Renders frames [first, options.frames) into `encoders` (null for --format none) and `log`.
/// Stops submitting when a stop signal arrives or a file could not be written (a full disk),
/// after the frames in flight. A Vulkan error stops it at once: the frames in flight are dropped
/// (a lost device's images cannot be trusted), the ones before them are kept. `after_frame`
/// (may be empty) runs after each frame is handed over, with the number of frames handed over.
/// `video` (null without --video) gets each frame, in order, before the encoders; a failure to
/// write one ends the loop like a Vulkan error.
LoopOutcome render_frames(const Options& options, engine::OffscreenRenderer& renderer,
                          EncoderPool* encoders, VideoWriter* video, FrameLog& log, int first,
                          const std::function<void(int)>& after_frame);

}  // namespace app

// app/capture/capture.h — headless capture (`--frames N`): render, read back, encode, write, time.
//
// Never touches GLFW, ImGui or a surface (the viewer is a separate module loaded only by the
// viewer mode). Frames are rendered with two frames in flight, each slot submitting its recorded
// command buffer again while only the uniforms change, and encoded by worker threads, so
// rendering, read-back and encoding overlap (app/capture/capture_loop.h). Images go to
// <out>/frame_NNNN.png (or .ppm; app/capture/frame_name.h) through a temporary file and a rename;
// --format none renders without read-back and writes no image. <out>/capture.json records every
// parameter, the device and driver, what the engine created and per-frame timings
// (app/capture/capture_record.h, app/capture/frame_log.h). After the first frames nothing on the
// capture path allocates. Pipelines come from the on-disk pipeline cache
// (engine/core/pipeline_cache.h), which the capture updates.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "app/capture/frame_log.h"
#include "app/cli/options.h"
#include "engine/core/context.h"
#include "engine/core/error.h"

namespace app {

/// What a caller other than main can adjust: the tests shorten the in-JSON limit to reach the
/// streaming path cheaply and sample the process's counters between frames.
struct CaptureTuning {
    FrameLogSettings log;
    /// Runs after each frame is handed over, with the number of frames handed over so far.
    std::function<void(int)> after_frame;
};

/// Runs the capture `options` describe on `context`; prints progress (when stderr is a terminal
/// and not --quiet) and the one-line summary to `out`. With --verbose, lists on stderr what the
/// engine created and which window-system libraries the process has mapped.
engine::Result<void> run_capture(const Options& options, const engine::Context& context,
                                 std::ostream& out, const CaptureTuning& tuning = {});

/// The window-system libraries mapped into this process (GLFW, Xlib, the viewer module, GL), from
/// /proc/self/maps. Headless runs must report none. (Mesa's Vulkan driver maps its own xcb and
/// wayland-client WSI libraries in every process; those are not counted.)
std::vector<std::string> mapped_window_system_libraries();

/// The number of encoder threads a capture uses: the CPUs this process may use (its affinity
/// and cgroup quota, app/capture/run_host.h), 1 to 4.
unsigned capture_encoder_threads();

/// The number of frame slots (each with a read-back buffer the encoders read in place) an image
/// capture uses on this machine: the encoder threads, plus one when a core is left for rendering.
uint32_t capture_frame_slots();

}  // namespace app

// app/capture.h — headless capture (`--frames N`): render, read back, encode, write, time.
//
// Never touches GLFW, ImGui or a surface. Frames are rendered with two frames in flight and
// encoded by worker threads, so rendering, read-back and PNG encoding overlap. Images go to
// <out>/frame_NNNN.png through a temporary file and a rename; <out>/capture.json records every
// parameter, the device and driver, and per-frame CPU and GPU milliseconds.
#pragma once

#include <ostream>

#include "app/options.h"
#include "engine/context.h"
#include "engine/error.h"

namespace app {

/// Runs the capture `options` describe on `context`; prints progress (when stderr is a terminal
/// and not --quiet) and the one-line summary to `out`.
engine::Result<void> run_capture(const Options& options, const engine::Context& context,
                                 std::ostream& out);

}  // namespace app

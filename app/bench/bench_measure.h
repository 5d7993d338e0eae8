// app/bench/bench_measure.h — the bench's in-process measurements: the frame-time grid (mode ×
// resolution × mesh, plus the clear-only floor) and encoding alone. What a user's process pays
// (captures, memory, start-up) is measured in child processes (app/bench/bench_process.h). They
// return plain values; app/bench/bench.cpp prints and writes them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/options.h"
#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/image/image.h"
#include "engine/rendering/offscreen.h"
#include "engine/scene/scene_params.h"

namespace app {

/// Median and 95th percentile of the frame interval and the GPU time, in ms.
struct FrameStats {
    double frame_median = 0.0;  ///< interval between consecutive frame completions (steady loop)
    double frame_p95 = 0.0;
    double gpu_median = 0.0;  ///< timestamp queries around the render pass
    double gpu_p95 = 0.0;
    int frames = 0;
};

/// Renders warmup + rounds × measured frames of `params` in a two-frames-in-flight loop on a
/// renderer without read-back (what `--format none` renders), and returns the statistics of the
/// round with the lowest median (robust against bursts of load from other processes).
engine::Result<FrameStats> time_frames(engine::OffscreenRenderer& renderer,
                                       const engine::SceneParams& params,
                                       engine::FrameContent content, int warmup, int measured,
                                       int rounds = 1);

/// A sphere of about `triangles` triangles, as MeshParams (rings r, segments 2r: 4r(r−1)).
engine::MeshParams sphere_of(int triangles);

/// Seconds to encode `frames` copies of `frame` with the capture's encoder threads and slots
/// (app/capture/encoder_pool.h), files written into `dir`.
engine::Result<double> encode_only_s(const engine::ImageRgba8& frame, ImageFormat format,
                                     int frames, const std::filesystem::path& dir);

}  // namespace app

// app/bench/bench_measure.h — the measurements behind `vkshade bench`.
//
// Each function measures one thing the performance issue asks about: the frame-time grid (mode ×
// resolution × mesh, plus the clear-only floor), peak memory over a long render loop, capture
// against render-only and encode-only, and start-up with a cold and a warm pipeline cache. They
// return plain values; app/bench/bench.cpp prints and writes them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/options.h"
#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/rendering/offscreen.h"
#include "engine/scene/scene_params.h"

namespace app {

/// Median and 95th percentile of the host frame time and the GPU time, in ms.
struct FrameStats {
    double cpu_median = 0.0;  ///< interval between consecutive frame completions (steady loop)
    double cpu_p95 = 0.0;
    double gpu_median = 0.0;  ///< timestamp queries around the frame's commands
    double gpu_p95 = 0.0;
    int frames = 0;
};

/// Renders warmup + rounds × measured frames of `params` in a two-frames-in-flight loop without
/// reading pixels back to an image or writing files, and returns the statistics of the round with
/// the lowest median (robust against bursts of load from other processes).
engine::Result<FrameStats> time_frames(engine::OffscreenRenderer& renderer,
                                       const engine::SceneParams& params,
                                       engine::FrameContent content, int warmup, int measured,
                                       int rounds = 1);

/// A sphere of about `triangles` triangles, as MeshParams (rings r, segments 2r: 4r(r−1)).
engine::MeshParams sphere_of(int triangles);

/// Peak resident memory (VmHWM) after `short_run` and after `long_run` frames of the default scene
/// at `size`, in one renderer, and whether the engine created anything after the first frames.
struct MemoryResult {
    uint32_t width = 0;
    uint32_t height = 0;
    int short_run = 0;
    int long_run = 0;
    double hwm_short_mib = 0.0;
    double hwm_long_mib = 0.0;
    uint64_t records_short = 0;  ///< command buffers recorded after short_run frames
    uint64_t records_long = 0;
    size_t pipelines_short = 0;
    size_t pipelines_long = 0;
};
engine::Result<MemoryResult> measure_memory(const engine::Context& context, uint32_t width,
                                            uint32_t height, int short_run, int long_run);

/// An N-frame capture's wall time against (a) rendering N frames with read-back but no encoding
/// and (b) encoding N frames alone with the same encoder threads.
struct OverlapResult {
    ImageFormat format = ImageFormat::kPng;
    int frames = 0;
    uint32_t width = 0;
    uint32_t height = 0;
    unsigned threads = 0;
    double render_only_s = 0.0;
    double encode_only_s = 0.0;
    double capture_s = 0.0;
    /// capture_s / max(render_only_s, encode_only_s); the target is <= 1.2.
    double ratio() const;
};
engine::Result<OverlapResult> measure_overlap(const engine::Context& context, ImageFormat format,
                                              int frames, uint32_t width, uint32_t height,
                                              int repeats, const std::filesystem::path& scratch);

/// Seconds from starting `vkshade --frames 1` (800×600) to its exit, the image on disk, with the
/// pipeline cache emptied first (cold) and kept from the previous run (warm); medians.
struct StartupResult {
    double cold_s = 0.0;
    double warm_s = 0.0;
    int runs = 0;
};
engine::Result<StartupResult> measure_startup(const std::filesystem::path& scratch, int repeats);

}  // namespace app

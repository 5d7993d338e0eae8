// app/bench/bench_process.h — the bench's measurements of vkshade as a user runs it: a child
// process per capture (app/common/child_process.h), with its wall time, its peak RSS and page
// faults from the kernel (wait4's rusage) and the capture's own account in capture.json.
//
// An in-process capture shares the bench's heap, page cache state and warmed-up allocator; a
// user's `vkshade --frames N` pays its own start-up, its own malloc and its own page faults.
// Everything here is what that process pays.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli/options.h"
#include "engine/core/error.h"
#include "engine/image/image.h"

namespace app {

/// One finished `vkshade ARGS` child.
struct ProcessRun {
    double wall_s = 0.0;        ///< spawn to exit
    double peak_rss_mib = 0.0;  ///< ru_maxrss: includes the parent's size at fork (see below)
    double minor_faults = 0.0;  ///< ru_minflt
    double cpu_s = 0.0;         ///< user + system
    nlohmann::json capture;     ///< its capture.json (empty when it wrote none)
};

/// Runs this executable with `args` (and `env`, "NAME=value" entries that replace inherited
/// ones); `out` is the --out folder among `args`, whose capture.json is read back.
engine::Result<ProcessRun> run_child_capture(const std::vector<std::string>& args,
                                             const std::vector<std::string>& env,
                                             const std::filesystem::path& out);

/// The arguments of a default-scene capture of `frames` frames at `size` into `out`.
std::vector<std::string> capture_args(int frames, const std::string& size, ImageFormat format,
                                      const std::filesystem::path& out);

/// What a measurement captures, each run a child process: the default scene at width × height,
/// `frames` frames, measured `repeats` times after a run that warms the caches.
struct CaptureCase {
    uint32_t width = 0;
    uint32_t height = 0;
    int frames = 0;        ///< the long run's, where a shorter one is subtracted from it
    int short_frames = 0;  ///< that shorter run's; 0 where there is none
    int repeats = 0;
};

/// An N-frame capture (a child process) against (a) the same frames rendered alone (a child
/// with --format none: no read-back, no encoding) and (b) encoding N frames alone with the same
/// encoder threads (in this process: there is no command for it). Capture and render-only times
/// are the children's own clocks (capture.json's wall_s: first submission to last file).
struct OverlapResult {
    CaptureCase run;
    ImageFormat format = ImageFormat::kPng;
    unsigned threads = 0;
    double render_only_s = 0.0;
    double encode_only_s = 0.0;
    double capture_s = 0.0;
    double process_s = 0.0;  ///< the capture child's whole life, start-up included
    double ratio() const;    ///< capture_s / max(render_only_s, encode_only_s); target <= 1.2
};
/// `frame` is what the encode-only run encodes (the default scene at the capture's size).
engine::Result<OverlapResult> measure_overlap(const engine::ImageRgba8& frame, ImageFormat format,
                                              const CaptureCase& run,
                                              const std::filesystem::path& scratch);

/// The same PNG capture with glibc's malloc left alone and with it told to keep memory
/// (GLIBC_TUNABLES=glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=67108864),
/// alternating; medians of the process wall time. A capture that allocates per frame pays for
/// mmap/munmap and page faults without the tunables; one that does not runs the same either way.
struct TunablesResult {
    CaptureCase run;
    double plain_s = 0.0;
    double tuned_s = 0.0;
    double plain_faults_per_frame = 0.0;
    double tuned_faults_per_frame = 0.0;
    double ratio() const { return tuned_s > 0.0 ? plain_s / tuned_s : 0.0; }  ///< goal <= 1.10
};
engine::Result<TunablesResult> measure_tunables(const CaptureCase& run,
                                                const std::filesystem::path& scratch);

/// Peak RSS of a PNG capture of `run.short_frames` and of `run.frames` frames, each its own process
/// (as capture.json's summary records it: the child's VmHWM; Linux counts a forked child's pre-exec
/// copy of its parent in ru_maxrss), and the engine's counters after the long one (nothing
/// created after the first frames).
struct CaptureMemoryResult {
    CaptureCase run;  ///< repeats: not used (one run each)
    double rss_short_mib = 0.0;
    double rss_long_mib = 0.0;
    double faults_per_frame_long = 0.0;  ///< (long − short faults) / (long − short frames)
    uint64_t command_buffers_recorded = 0;
    uint64_t frames_in_flight = 0;
    size_t pipelines = 0;
};
engine::Result<CaptureMemoryResult> measure_capture_memory(const CaptureCase& run,
                                                           const std::filesystem::path& scratch);

/// The render-only frame: (wall time of `--frames run.frames --format none` − that of `--frames
/// run.short_frames`) / their difference, medians over `run.repeats` alternating pairs. Start-up
/// and the first frames cancel out.
struct RenderOnlyResult {
    CaptureCase run;
    double ms_per_frame = 0.0;
};
engine::Result<RenderOnlyResult> measure_render_only(const CaptureCase& run,
                                                     const std::filesystem::path& scratch);

/// Seconds from starting `vkshade --frames 1` (800×600) to its exit, the image on disk, with the
/// pipeline cache emptied first (cold) and kept from the previous run (warm); medians.
struct StartupResult {
    double cold_s = 0.0;
    double warm_s = 0.0;
    int runs = 0;
};
engine::Result<StartupResult> measure_startup(const std::filesystem::path& scratch, int repeats);

}  // namespace app

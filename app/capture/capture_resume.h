// app/capture/capture_resume.h — where `--resume` continues a capture, and capture.json's partial
// marks.
//
// A capture writes capture.json marked partial before its first frame and again when it stops, so
// even a capture killed outright (SIGKILL, power loss) leaves the scene it was rendering next to
// its frames. Frames are written through a temporary name and a rename, so a frame file that
// exists is complete: --resume checks that capture.json's scene is the one asked for and renders
// from the first frame file that is missing (frame k is the same image on every run).
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/cli/options.h"
#include "engine/core/error.h"

namespace app {

/// Where a capture starts and what an earlier run already recorded.
struct ResumePoint {
    int first_frame = 0;                                      ///< the first frame to render
    nlohmann::json earlier_frames = nlohmann::json::array();  ///< capture.json's "frames"
    bool earlier_streamed = false;  ///< the earlier run streamed its records to frames.jsonl
    int name_digits = 4;            ///< the padding of frame numbers in file names
};

/// For a plain capture, frame 0 (a --shard's first frame) and the padding options.frames needs
/// (app/capture/frame_name.h). With --resume, reads <out>/capture.json (a shard's record,
/// app/capture/shard.h): a missing or unreadable file, one whose scene or format differs from
/// `options`, or one whose frame names are too narrow for --frames, is kInvalidInput naming the
/// file; a shard whose record is missing starts afresh. Leftover temporary files of an
/// interrupted run are removed.
engine::Result<ResumePoint> find_resume_point(const Options& options);

}  // namespace app

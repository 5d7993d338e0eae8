// app/capture/capture_resume.h — where `--resume` continues a capture, and capture.json's partial
// marks.
//
// A capture writes capture.json marked partial before its first frame and again when it stops, so
// even a capture killed outright (SIGKILL, power loss) leaves the scene it was rendering next to
// its frames. --resume trusts nothing else in the folder: it checks that the record's scene is the
// one asked for, then checks each frame file from the block's first (app/capture/frame_check.h: a
// symbolic link is an error naming it) and renders from the first that is missing or damaged
// (frame k is the same image on every run). The record is rebuilt from what is on disk: every
// whole frame before that point is listed again, with the earlier run's timings where its record
// or frames.jsonl kept them, and without timings where the run was killed before it recorded them.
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
    /// --resume of a finished capture whose record lists every frame on disk: nothing to do, and
    /// nothing is rewritten (the record keeps its frames and timings).
    bool finished = false;
};

/// The record of frame `frame` of a capture whose earlier run did not record it (killed before
/// its record was written): its file and time, its timings null.
nlohmann::json unrecorded_frame(int frame, int digits, ImageFormat format, double fps);

/// For a plain capture, frame 0 (a --shard's first frame) and the padding options.frames needs
/// (app/capture/frame_name.h). With --resume, reads <out>/capture.json (a shard's record,
/// app/capture/shard.h): a missing or unreadable file, one whose scene or format differs from
/// `options`, or one whose frame names are too narrow for --frames, is kInvalidInput naming the
/// file, as is a symbolic link in place of the record or a frame; a shard whose record is missing
/// starts afresh. earlier_frames then holds one record for each frame before first_frame, in
/// frame order, its "file" the name its number gives.
engine::Result<ResumePoint> find_resume_point(const Options& options);

/// Removes "<name>.tmp-<pid>" files a killed run of this capture left in --out: never complete,
/// never needed. Only this capture's own (a shard leaves the other shards' alone), and only once
/// its lock is held (app/common/folder_lock.h), so never a live twin's.
void remove_own_temporaries(const Options& options);

}  // namespace app

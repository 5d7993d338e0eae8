// app/merge/merge_plan.h — what `vkshade merge` will do, worked out and checked before anything
// is written: the shards found in the folders, and where each frame comes from.
//
// Every check of the "bad input" list happens here: an unreadable folder, a folder with no
// shard record, a record that is not one, shards of another scene, frame count, format, shard
// count or vkshade version, a shard given twice (overlapping), a record whose frames are not its
// block, a half-written shard (a task killed mid-way: its record is marked partial), a missing
// shard and a missing frame file. Nothing in a folder is trusted: frame names come from frame
// numbers and the records' digit count, every record must list exactly its block's frames under
// those names, and every frame file is checked (app/capture/frame_check.h) before it is counted;
// a symbolic link is refused. Each is kInvalidInput, one line naming the folder or file.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/merge/capture_layout.h"
#include "app/merge/move_journal.h"
#include "engine/core/error.h"

namespace app {

/// A kInvalidInput error worded for merge: "merge: <message>".
std::unexpected<engine::Error> merge_invalid(const std::string& message);

struct MergePlan {
    std::vector<ShardRecord> shards;  ///< one per index 0..N-1, in index order
    int frames = 0;                   ///< the whole capture's --frames
    ImageFormat format = ImageFormat::kPng;
    int digits = 4;  ///< the padding of every frame name (the shards agree on it)
    uint32_t width = 0;
    uint32_t height = 0;
    /// With a MoveContext: frame k's SHA-256, for the journal (app/merge/move_journal.h).
    std::vector<std::string> frame_sha256;
    /// With a MoveContext's journal: whether frame k is in --out already, moved by the
    /// interrupted run (then it is no longer in its shard folder).
    std::vector<bool> moved;
};

/// What a merge --move plans with: its --out, and the journal an interrupted move left there.
struct MoveContext {
    std::filesystem::path out;
    const MoveJournal* journal = nullptr;
};

/// Finds and checks the shard records in `dirs` (one folder is fine: shards that shared it).
/// With `move`, every frame is hashed, and a journal of another capture is refused; a frame
/// missing from its shard folder counts as moved when `move->out` holds it whole with the
/// journal's hash.
engine::Result<MergePlan> plan_merge(const std::vector<std::filesystem::path>& dirs,
                                     const MoveContext* move = nullptr);

/// Where frame `frame` of `plan` is now: the folder of the shard that rendered it / its name.
std::filesystem::path frame_source(const MergePlan& plan, const ShardRecord& shard, int frame);

}  // namespace app

// app/merge/move_journal.h — what makes `vkshade merge --move` rerunnable: a journal in --out
// naming the capture being merged and the SHA-256 of each of its frames.
//
// A move takes the frames out of the shard folders, so a merge killed mid-way (SIGKILL, a lost
// node) leaves some frames in --out and the rest in the shards, and the plan would call the moved
// ones missing. The protocol: before the first frame is moved, merge-move.json is written (through
// a temporary, fsync and a rename) with the capture's identity and every frame's hash; each frame
// is then moved by rename; capture.json is written. The journal stays (a manifest of the frames'
// hashes): whatever moment a merge was killed at, even after its last write, a rerun of the same
// merge finds it, checks that it is of the same capture, counts a frame that is no longer in its
// shard folder as moved when --out holds it whole with the journal's hash, moves the rest and
// finishes: the result is byte for byte an uninterrupted merge's. The shard folders keep their
// records (and the frames not moved yet) at every moment.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/core/error.h"

namespace app {

struct MergePlan;

/// An unfinished move's journal, as read back.
struct MoveJournal {
    nlohmann::json capture;                 ///< the identity of the capture (move_identity)
    std::vector<std::string> frame_sha256;  ///< frame k's hash, for every frame of the capture
};

/// --out's journal: DIR/merge-move.json.
std::filesystem::path move_journal_path(const std::filesystem::path& out);

/// The capture a journal is of: the shards' scene, view, inputs, frame count, format, digits and
/// shard folders and records.
nlohmann::json move_identity(const MergePlan& plan);

/// The journal in `out`, or nullopt when there is none (no move into `out` was started). A
/// journal that is a link, unreadable or not one is kInvalidInput naming it.
engine::Result<std::optional<MoveJournal>> read_move_journal(const std::filesystem::path& out);

/// Writes the journal of `plan` (its frame_sha256 filled) into `out`, durably.
engine::Result<void> write_move_journal(const std::filesystem::path& out, const MergePlan& plan);

}  // namespace app

// app/capture/shard.h — a capture split into frame-range shards: which frames a capture renders
// and where it writes its record.
//
// A capture is a pure function of (scene, frame), so `--shard I/N` renders block I of the frames
// (app/cli/shard_option.h) under their global numbers, into a shared folder or one of its own, and
// `vkshade merge` (app/merge/) puts the blocks back together. A shard writes its record, which is
// what a whole capture writes as capture.json plus a "shard" object, under a name of its own
// (shard-I-of-N.json), so shards that share a folder never write the same file; capture.json
// itself is then written by `vkshade merge`.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "app/cli/options.h"

namespace app {

/// The frames `options` asks this process to render: [0, frames), or its shard's block.
Block capture_frames(const Options& options);

/// "shard-02-of-16.json": I padded to the digits of N, so the names sort in shard order.
std::string shard_record_name(const Shard& shard);

/// The shard whose record `name` is, if it is a shard record's name.
std::optional<Shard> parse_shard_record_name(std::string_view name);

/// Where the capture writes its record: <out>/capture.json, or <out>/shard-I-of-N.json.
std::filesystem::path capture_record_path(const Options& options);

/// "shard-02-of-16.frames.jsonl": where shard `shard` streams its per-frame records.
std::string shard_stream_name(const Shard& shard);

/// Where a long capture streams its per-frame records (app/capture/frame_log.h):
/// <out>/frames.jsonl, or <out>/shard-I-of-N.frames.jsonl, so shards sharing a folder never share
/// the file.
std::filesystem::path capture_stream_path(const Options& options);

/// The "shard" object of a shard record: {"index", "count", "first_frame", "end_frame",
/// "frames"} (end_frame is one past the last; frames is the whole capture's --frames).
nlohmann::json shard_json(const Shard& shard, int frames);

/// Whether the file called `name` in --out belongs to this capture (its record or one of its
/// frames): --resume removes only its own leftover temporaries, since in a shared folder the other
/// shards' may be files being written right now.
bool capture_owns_file(const Options& options, std::string_view name);

}  // namespace app

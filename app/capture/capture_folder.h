// app/capture/capture_folder.h — a folder holds one capture (DESIGN.md, "Capture folders").
//
// Before a capture writes anything into --out, the folder's records and frame files are read: a
// record of another capture (another scene, --frames, format, view or shard count), or frame
// files that no frame of this capture is named (another format, a number at or past --frames,
// another padding), is refused with one line naming what differs, unless --overwrite, which
// removes every capture's files there and only them. Rerunning the same capture into its own
// folder rewrites it; shards of one capture share a folder.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "app/cli/options.h"
#include "engine/core/error.h"

namespace app {

/// Whether `options.out_dir` may take the capture `options` asks for, whose frame names are
/// padded to `digits`: kInvalidInput "--out DIR holds another capture (...)" when it may not.
engine::Result<void> check_one_capture(const Options& options, int digits);

/// Once the mesh files are read: whether every record in `options.out_dir` that identifies its
/// files by content (app/capture/input_identity.h) read the same `inputs` (this capture's
/// "inputs"): a --resume, or a shard beside its siblings, after the OBJ or an MTL changed is
/// kInvalidInput naming the record and the file, unless --overwrite. With `obj_only`, only the
/// first file (the OBJ) of each is compared: `inputs` holds the OBJ alone.
engine::Result<void> check_same_inputs(const Options& options, const nlohmann::json& inputs,
                                       bool obj_only = false);

/// Whether the file called `name` is one a capture writes: frame_*.png|ppm, capture.json,
/// frames.jsonl, shard-I-of-N.json, shard-I-of-N.frames.jsonl, merge-move.json.
bool is_capture_file(const std::string& name);

/// --overwrite: removes the capture files (is_capture_file) in `dir`, nothing else; how many.
/// The error names the file that could not be removed.
engine::Result<int> remove_capture_files(const std::filesystem::path& dir);

}  // namespace app

// app/merge/capture_layout.h — a capture folder as `vkshade merge` reads and writes it: how frames
// are named and where a record keeps each field.
//
// The one place in app/merge/ that knows app/capture's naming and capture.json's field names, so
// that a change there (frame-name width, per-frame timings streamed to a file beside the record)
// is followed here and nowhere else. A shard record (app/capture/shard.h) is read into a
// ShardRecord; the merged capture.json is built from all of them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli/options.h"
#include "app/cli/shard_option.h"
#include "engine/core/error.h"

namespace app {

/// The file name of frame `frame` padded to `digits` in `format`, as the capture names it
/// (app/capture/frame_name.h). Merge takes every name from here, never from a record's strings.
std::string capture_frame_file(int frame, int digits, ImageFormat format);

/// The name of the record a whole (or merged) capture writes: "capture.json".
std::string capture_record_file();

/// One shard's record, with the fields merge checks pulled out.
struct ShardRecord {
    std::filesystem::path dir;   ///< the folder it was found in, as given
    std::filesystem::path path;  ///< dir / its file name
    Shard shard;
    Block block;     ///< the frames its record says it covers
    int frames = 0;  ///< the whole capture's --frames
    ImageFormat format = ImageFormat::kPng;
    int digits = 4;      ///< the padding of its frame names ("frame_name_digits")
    uint32_t width = 0;  ///< the frames' size, from the record's scene
    uint32_t height = 0;
    bool partial = true;
    int frames_completed = 0;  ///< frames [block.begin, frames_completed) are on disk
    std::string stopped_by;    ///< why it stopped early, when its record says
    nlohmann::json doc;        ///< the whole record
};

/// Reads the shard record at `path` (found in `dir`) and the per-frame records it streamed (under
/// the name its shard index gives, never one the record names). A file that cannot be read, is a
/// symbolic link, is not JSON or lacks a field is kInvalidInput, one line naming the file.
engine::Result<ShardRecord> read_shard_record(const std::filesystem::path& dir,
                                              const std::filesystem::path& path);

/// The scene a record was rendered from, for comparing shards.
const nlohmann::json& record_scene(const ShardRecord& record);
/// The record's "view" (app/capture/capture_record.h), or null for a record written before
/// views were recorded.
nlohmann::json record_view(const ShardRecord& record);
/// The vkshade version that wrote it.
std::string record_version(const ShardRecord& record);
/// The per-frame records (frame number, file, t, timings) it holds.
const nlohmann::json& record_frames(const ShardRecord& record);

/// A device (and driver) some shards ran on: its record's "device", their indices and frames.
struct ShardDevices {
    nlohmann::json device;
    std::vector<int> shards;
    int frames = 0;
};

/// The devices `shards` ran on, in the order their first shard comes (one when all agree).
std::vector<ShardDevices> shard_devices(const std::vector<ShardRecord>& shards);

/// A record's "device" in one phrase: "llvmpipe (LLVM 15.0.6, 256 bits) (driver llvmpipe Mesa
/// 22.3.6 (LLVM 15.0.6), version 1)".
std::string describe_device(const nlohmann::json& device);

/// The capture.json of the whole capture, from its shards in index order (each complete): every
/// field a single run writes, with the scene, pipelines, frame count and per-frame records equal
/// to a single run's except each frame's timings, which are its shard's. A single run's device
/// and engine fields are shard 0's; "shards" keeps each shard's range, record, device, engine and
/// summary, and "summary" is over all shards (with "frames_per_device"). "inputs" is shard 0's.
nlohmann::json merged_capture_json(const std::vector<ShardRecord>& shards);

}  // namespace app

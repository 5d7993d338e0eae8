// app/merge/capture_layout.cpp — frame names and record fields for `vkshade merge`
// (app/merge/capture_layout.h).
#include "app/merge/capture_layout.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <sstream>

#include "app/capture/frame_log.h"
#include "app/capture/frame_name.h"
#include "app/capture/shard.h"
#include "app/common/json_text.h"
#include "app/common/stats.h"
#include "app/common/untrusted_file.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::optional<int> int_field(const json& object, const char* key) {
    if (!object.is_object() || !object.contains(key) || !object[key].is_number_integer()) {
        return std::nullopt;
    }
    const auto value = object[key].get<int64_t>();
    if (value < 0 || value > std::numeric_limits<int>::max()) {
        return std::nullopt;
    }
    return static_cast<int>(value);
}

/// Fills the shard's range from the record's "shard" object; false when a field is missing.
bool read_shard_fields(const json& shard, ShardRecord& r) {
    const auto index = int_field(shard, "index");
    const auto count = int_field(shard, "count");
    const auto first = int_field(shard, "first_frame");
    const auto end = int_field(shard, "end_frame");
    const auto frames = int_field(shard, "frames");
    if (!index || !count || !first || !end || !frames || *count < 1 || *index >= *count) {
        return false;
    }
    r.shard = Shard{*index, *count};
    r.block = Block{*first, *end};
    r.frames = *frames;
    return true;
}

/// The format the record's summary names; false when it names none we write.
bool read_format(const json& doc, ShardRecord& r) {
    const json summary = doc.value("summary", json::object());
    const std::string format = summary.is_object() ? summary.value("format", "") : "";
    if (format != "png" && format != "ppm") {
        return false;
    }
    r.format = format == "png" ? ImageFormat::kPng : ImageFormat::kPpm;
    return true;
}

/// The most bytes a record or a frames.jsonl may have: about 200 bytes a frame, for ten million.
constexpr size_t kMaxRecordBytes = size_t{2} << 30;

/// The text of the record file at `path`, read without following a symbolic link.
engine::Result<std::string> read_record_text(const fs::path& path) {
    auto read = read_untrusted_file(path, kMaxRecordBytes, "merge: ");
    if (!read) {
        return std::unexpected(read.error());
    }
    if (!*read) {
        return engine::invalid_input("merge: " + path.string() + ": no such file");
    }
    return std::move(**read);
}

/// The frames' size and name padding; false when the record lacks them or they cannot be ours.
bool read_frame_geometry(const json& doc, ShardRecord& r) {
    const auto width = int_field(doc["scene"], "width");
    const auto height = int_field(doc["scene"], "height");
    const auto digits = doc.contains("frame_name_digits") ? int_field(doc, "frame_name_digits")
                                                          : std::optional<int>(kMinFrameDigits);
    if (!width || !height || *width == 0 || *height == 0 || !digits || *digits > 10 ||
        *digits < frame_name_digits(r.frames)) {
        return false;
    }
    r.width = static_cast<uint32_t>(*width);
    r.height = static_cast<uint32_t>(*height);
    r.digits = *digits;
    return true;
}

engine::Result<json> parse_file(const fs::path& path) {
    auto text = read_record_text(path);
    if (!text) {
        return std::unexpected(text.error());
    }
    json doc = json::parse(*text, nullptr, /*allow_exceptions=*/false);
    if (doc.is_discarded() || !doc.is_object()) {
        return engine::invalid_input("merge: " + path.string() +
                                     " is not a shard record (not a JSON object)");
    }
    return doc;
}

/// The per-frame records of a JSON Lines file, one object a line.
engine::Result<json> read_frame_lines(const fs::path& path) {
    auto text = read_record_text(path);
    if (!text) {
        return std::unexpected(text.error());
    }
    std::istringstream in(std::move(*text));
    json frames = json::array();
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        json record = json::parse(line, nullptr, /*allow_exceptions=*/false);
        if (record.is_discarded() || !record.is_object()) {
            return engine::invalid_input("merge: " + path.string() + ":" + std::to_string(number) +
                                         ": not a frame record");
        }
        frames.push_back(std::move(record));
    }
    return frames;
}

std::vector<double> frame_values(const std::vector<ShardRecord>& shards, const char* key) {
    std::vector<double> values;
    for (const ShardRecord& s : shards) {
        for (const json& f : record_frames(s)) {
            if (f.contains(key) && f[key].is_number()) {
                values.push_back(f[key].get<double>());
            }
        }
    }
    return values;
}

double summary_number(const ShardRecord& s, const char* key) {
    const json& summary = s.doc["summary"];
    return summary.contains(key) && summary[key].is_number() ? summary[key].get<double>() : 0.0;
}

/// summary.frames_per_device: each device (and driver) the shards ran on, with its shards and
/// the frames they rendered.
json frames_per_device(const std::vector<ShardRecord>& shards) {
    json out = json::array();
    for (const ShardDevices& d : shard_devices(shards)) {
        out.push_back({{"device", d.device}, {"shards", d.shards}, {"frames", d.frames}});
    }
    return out;
}

/// A single run's summary fields, computed over every shard's frames and runs.
json summary_over(const std::vector<ShardRecord>& shards) {
    double wall_sum = 0.0, wall_max = 0.0, encode_busy = 0.0, rendered = 0.0;
    for (const ShardRecord& s : shards) {
        const double wall = summary_number(s, "wall_s");
        wall_sum += wall;
        wall_max = std::max(wall_max, wall);
        encode_busy += summary_number(s, "encode_busy_s");
        rendered += summary_number(s, "frames");
    }
    const std::vector<double> frame_ms = frame_values(shards, "frame_ms");
    const std::vector<double> latency = frame_values(shards, "latency_ms");
    const std::vector<double> gpu = frame_values(shards, "gpu_ms");
    json summary = {{"frames", shards.front().frames},
                    {"format", shards.front().doc["summary"]["format"]},
                    {"shards", shards.size()},
                    {"wall_s_sum", wall_sum},
                    {"wall_s_max", wall_max},
                    {"frames_per_s_per_shard", wall_sum > 0.0 ? rendered / wall_sum : 0.0},
                    {"encode_busy_s", encode_busy},
                    {"frame_ms_median", quantile(frame_ms, 0.5)},
                    {"frame_ms_p95", quantile(frame_ms, 0.95)},
                    {"latency_ms_median", quantile(latency, 0.5)},
                    {"latency_ms_p95", quantile(latency, 0.95)},
                    {"statistics_frames", frame_ms.size()}};
    summary["frames_per_device"] = frames_per_device(shards);
    if (!gpu.empty()) {
        summary["gpu_ms_median"] = quantile(gpu, 0.5);
        summary["gpu_ms_p95"] = quantile(gpu, 0.95);
    }
    return summary;
}

json shard_entry(const ShardRecord& s) {
    return {{"index", s.shard.index},
            {"first_frame", s.block.begin},
            {"end_frame", s.block.end},
            {"folder", s.dir.string()},
            {"record", s.path.filename().string()},
            {"device", s.doc.value("device", json::object())},
            {"engine", s.doc.value("engine", json::object())},
            {"run", s.doc.value("run", json::object())},
            {"summary", s.doc["summary"]}};
}

}  // namespace

std::string capture_frame_file(int frame, int digits, ImageFormat format) {
    return frame_file_name(frame, digits, format);
}

std::string capture_record_file() {
    return "capture.json";
}

engine::Result<ShardRecord> read_shard_record(const fs::path& dir, const fs::path& path) {
    auto doc = parse_file(path);
    if (!doc) {
        return std::unexpected(doc.error());
    }
    ShardRecord r;
    r.dir = dir;
    r.path = path;
    const auto completed = int_field(*doc, "frames_completed");
    if (!doc->contains("shard") || !read_shard_fields((*doc)["shard"], r) ||
        !doc->contains("scene") || !(*doc)["scene"].is_object() || !read_format(*doc, r) ||
        !completed || !doc->contains("partial") || !(*doc)["partial"].is_boolean()) {
        return engine::invalid_input(
            "merge: " + path.string() +
            " is not a shard record (it lacks the shard, scene, summary format, "
            "partial or frames_completed field)");
    }
    if (!read_frame_geometry(*doc, r)) {
        return engine::invalid_input(
            "merge: " + path.string() +
            " is not a shard record of this vkshade (its scene has no width and height, or its "
            "frame_name_digits is not 4..10 or too few for its frames)");
    }
    r.partial = (*doc)["partial"].get<bool>();
    r.frames_completed = *completed;
    if (doc->contains("stopped_by") && (*doc)["stopped_by"].is_string()) {
        r.stopped_by = (*doc)["stopped_by"].get<std::string>();
    }
    if (doc->contains("frames_file")) {
        // A long shard streamed its per-frame records beside its record (app/capture/frame_log.h),
        // under the name its index gives: a record naming another file names no file of ours.
        const std::string name = shard_stream_name(r.shard);
        if ((*doc)["frames_file"] != name) {
            return engine::invalid_input("merge: " + path.string() + " names " +
                                         json_text((*doc)["frames_file"]) +
                                         " as its frames_file, not " + name);
        }
        auto streamed = read_frame_lines(dir / name);
        if (!streamed) {
            return std::unexpected(streamed.error());
        }
        (*doc)["frames"] = std::move(*streamed);
        doc->erase("frames_file");
    }
    if (!doc->contains("frames") || !(*doc)["frames"].is_array()) {
        (*doc)["frames"] = json::array();
    }
    r.doc = std::move(*doc);
    return r;
}

const json& record_scene(const ShardRecord& record) {
    return record.doc["scene"];
}

json record_view(const ShardRecord& record) {
    return record.doc.contains("view") ? record.doc["view"] : json();
}

std::string record_version(const ShardRecord& record) {
    const json& v = record.doc.contains("vkshade_version") ? record.doc["vkshade_version"] : json();
    return v.is_string() ? v.get<std::string>() : "";
}

const json& record_frames(const ShardRecord& record) {
    return record.doc["frames"];
}

std::vector<ShardDevices> shard_devices(const std::vector<ShardRecord>& shards) {
    std::vector<ShardDevices> devices;
    for (const ShardRecord& s : shards) {
        const json device = s.doc.value("device", json::object());
        auto it = std::ranges::find_if(devices,
                                       [&](const ShardDevices& d) { return d.device == device; });
        if (it == devices.end()) {
            devices.push_back({device, {}, 0});
            it = devices.end() - 1;
        }
        it->shards.push_back(s.shard.index);
        it->frames += s.block.size();
    }
    return devices;
}

std::string describe_device(const json& device) {
    const auto text = [&](const char* key) {
        const json v = device.is_object() ? device.value(key, json()) : json();
        return v.is_string() ? v.get<std::string>() : v.is_null() ? std::string("?") : v.dump();
    };
    return text("name") + " (driver " + text("driver") + " " + text("driver_info") + ", version " +
           text("driver_version") + ")";
}

/// Every shard's pipelines, each once, in the order of the shards' frames: what a single run over
/// all the frames creates (a pipeline is created at its first use), though a shard whose frames
/// leave out the lamp or the depth test creates fewer.
json pipelines_over(const std::vector<ShardRecord>& shards) {
    std::vector<const ShardRecord*> by_frame;
    for (const ShardRecord& s : shards) {
        by_frame.push_back(&s);
    }
    std::stable_sort(
        by_frame.begin(), by_frame.end(),
        [](const ShardRecord* a, const ShardRecord* b) { return a->block.begin < b->block.begin; });
    json pipelines = json::array();
    for (const ShardRecord* s : by_frame) {
        for (const json& p : s->doc.value("pipelines", json::array())) {
            if (std::find(pipelines.begin(), pipelines.end(), p) == pipelines.end()) {
                pipelines.push_back(p);
            }
        }
    }
    return pipelines;
}

json merged_capture_json(const std::vector<ShardRecord>& shards) {
    const ShardRecord& first = shards.front();
    json frames = json::array();
    json entries = json::array();
    for (const ShardRecord& s : shards) {
        for (const json& f : record_frames(s)) {
            frames.push_back(f);
        }
        entries.push_back(shard_entry(s));
    }
    std::stable_sort(frames.begin(), frames.end(), [](const json& a, const json& b) {
        return a["frame"].get<int64_t>() < b["frame"].get<int64_t>();
    });
    json doc = {{"vkshade_version", first.doc["vkshade_version"]},
                {"scene", record_scene(first)},
                {"device", first.doc.value("device", json::object())},
                {"frame_name_digits", first.digits},
                {"pipelines", pipelines_over(shards)},
                {"engine", first.doc.value("engine", json::object())},
                {"summary", summary_over(shards)},
                {"frames", std::move(frames)},
                {"partial", false},
                {"frames_completed", first.frames},
                {"frames_requested", first.frames},
                {"shards", std::move(entries)}};
    if (first.doc.contains("view")) {
        doc["view"] = first.doc["view"];
    }
    if (first.doc.contains("inputs")) {
        doc["inputs"] = first.doc["inputs"];  // the same in every shard (merge_plan.h checks)
    }
    return doc;
}

}  // namespace app

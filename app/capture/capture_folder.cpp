// app/capture/capture_folder.cpp — one capture per folder (app/capture/capture_folder.h).
#include "app/capture/capture_folder.h"

#include <algorithm>
#include <charconv>
#include <optional>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/capture/capture_record.h"
#include "app/capture/frame_name.h"
#include "app/capture/input_identity.h"
#include "app/capture/shard.h"
#include "app/common/untrusted_file.h"
#include "app/scene_io/scene_json.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr size_t kMaxRecordBytes = size_t{2} << 30;

/// A frame file's name taken apart: "frame_0042.png" is 42, 4 digits, "png".
struct FrameName {
    int frame = 0;
    int digits = 0;
    std::string extension;
};

std::optional<FrameName> parse_frame_name(const std::string& name) {
    const size_t dot = name.rfind('.');
    if (!name.starts_with("frame_") || dot == std::string::npos || dot <= 6) {
        return std::nullopt;
    }
    FrameName parsed;
    parsed.extension = name.substr(dot + 1);
    if (parsed.extension != "png" && parsed.extension != "ppm") {
        return std::nullopt;
    }
    const char* first = name.data() + 6;
    const char* last = name.data() + dot;
    const auto [end, ec] = std::from_chars(first, last, parsed.frame);
    if (ec != std::errc() || end != last || parsed.frame < 0) {
        return std::nullopt;
    }
    parsed.digits = static_cast<int>(last - first);
    return parsed;
}

const char* format_name(ImageFormat format) {
    return format == ImageFormat::kNone ? "none" : format_extension(format);
}

/// The view a record names, as the capture compares it: a single view ignores its settings.
json comparable_view(const json& view) {
    const json& mode = view.is_object() ? view.value("mode", json()) : view;
    return mode == "single" ? json("single") : view;
}

/// What differs between the record `doc` and the capture `options` asks for ("" when nothing).
std::string difference(const json& doc, const Options& options, bool shard_record) {
    if (!doc.is_object()) {
        return "a record that is not a capture's";
    }
    // Compared as identity_scene does: where a record identifies its mesh files by content, their
    // paths are no part of the capture (check_same_inputs compares the contents once they are
    // read).
    json ours = {{"scene", scene_to_json(options.scene)}};
    if (doc.contains("inputs")) {
        ours["inputs"] = json::array();
    }
    if (identity_scene(doc) != identity_scene(ours)) {
        return "another scene";
    }
    const json& shard = doc.value("shard", json::object());
    const json frames =
        shard_record ? shard.value("frames", json()) : doc.value("frames_requested", json());
    if (frames != options.frames) {
        return "--frames " + (frames.is_number() ? frames.dump() : std::string("unknown")) +
               ", not " + std::to_string(options.frames);
    }
    const json& summary = doc.value("summary", json::object());
    const json format = summary.is_object() ? summary.value("format", json()) : json();
    if (format != format_name(options.format)) {
        return "format " + (format.is_string() ? format.get<std::string>() : "unknown") + ", not " +
               format_name(options.format);
    }
    const json view = comparable_view(doc.value("view", json("single")));
    if (view != comparable_view(view_json(options.view))) {
        return "another --view, --split or --diff-scale";
    }
    if (shard_record && options.shard && shard.value("count", json()) != options.shard->count) {
        return "another shard count";
    }
    return "";
}

/// Whether `name` is a record's: capture.json or shard-I-of-N.json.
bool is_record_name(const std::string& name) {
    return name == "capture.json" || parse_shard_record_name(name).has_value();
}

/// The record at `path` as JSON (discarded when it is not JSON); nullopt when it is gone.
engine::Result<std::optional<json>> read_record(const fs::path& path) {
    auto text = read_untrusted_file(path, kMaxRecordBytes, "--out: ");
    if (!text) {
        return std::unexpected(text.error());
    }
    if (!*text) {
        return std::optional<json>();  // gone since the folder was listed
    }
    return std::optional<json>(json::parse(**text, nullptr, /*allow_exceptions=*/false));
}

/// The difference a record file in --out makes; "" when it is this capture's or no record.
engine::Result<std::string> record_difference(const fs::path& path, const Options& options) {
    const std::string name = path.filename().string();
    if (!is_record_name(name)) {
        return std::string();
    }
    auto doc = read_record(path);
    if (!doc || !*doc) {
        return doc ? std::string() : engine::Result<std::string>(std::unexpected(doc.error()));
    }
    const std::string why = difference(**doc, options, parse_shard_record_name(name).has_value());
    return why.empty() ? why : name + ": " + why;
}

/// The names in `dir`, sorted (none when it is not a folder).
std::vector<std::string> sorted_names(const fs::path& dir) {
    std::error_code ec;
    std::vector<std::string> names;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        names.push_back(it->path().filename().string());
    }
    std::ranges::sort(names);
    return names;
}

/// The difference a frame file in --out makes; "" when a frame of this capture is so named.
std::string frame_difference(const std::string& name, const Options& options, int digits) {
    const auto parsed = parse_frame_name(name);
    if (!parsed || options.format == ImageFormat::kNone) {
        return "";  // not a frame; or a capture that writes none (its record says which)
    }
    if (parsed->extension != format_extension(options.format)) {
        return name + ": " + parsed->extension + " frames, this capture writes " +
               format_extension(options.format);
    }
    if (parsed->frame >= options.frames) {
        return name + ": no frame of a capture of --frames " + std::to_string(options.frames);
    }
    if (parsed->digits != digits) {
        return name + ": frame names of " + std::to_string(parsed->digits) +
               " digits, this capture's have " + std::to_string(digits);
    }
    return "";
}

}  // namespace

bool is_capture_file(const std::string& name) {
    // merge-move.json: an interrupted `merge --move`'s journal (app/merge/move_journal.h).
    if (name == "capture.json" || name == "frames.jsonl" || name == "merge-move.json" ||
        parse_frame_name(name)) {
        return true;
    }
    if (parse_shard_record_name(name)) {
        return true;
    }
    constexpr std::string_view kStream = ".frames.jsonl";
    return name.ends_with(kStream) &&
           parse_shard_record_name(name.substr(0, name.size() - kStream.size()) + ".json");
}

engine::Result<void> check_one_capture(const Options& options, int digits) {
    std::error_code ec;
    if (options.overwrite || !fs::is_directory(options.out_dir, ec)) {
        return {};
    }
    const std::vector<std::string> names = sorted_names(options.out_dir);
    // The records first (they say the most about what differs), then the frames, lowest first.
    std::string why;
    for (const std::string& name : names) {
        auto record = record_difference(options.out_dir / name, options);
        if (!record) {
            return std::unexpected(record.error());
        }
        if (!record->empty()) {
            why = *record;
            break;
        }
    }
    for (size_t i = 0; why.empty() && i < names.size(); ++i) {
        why = frame_difference(names[i], options, digits);
    }
    if (!why.empty()) {
        return engine::invalid_input("--out " + options.out_dir.string() +
                                     " holds another capture (" + why +
                                     "); use another folder, or --overwrite to replace it");
    }
    return {};
}

engine::Result<void> check_same_inputs(const Options& options, const json& inputs, bool obj_only) {
    if (options.overwrite) {
        return {};
    }
    for (const std::string& name : sorted_names(options.out_dir)) {
        if (!is_record_name(name)) {
            continue;
        }
        auto doc = read_record(options.out_dir / name);
        if (!doc) {
            return std::unexpected(doc.error());
        }
        if (!*doc || !(*doc)->is_object() || !(*doc)->contains("inputs")) {
            continue;  // gone, or refused by check_one_capture already
        }
        json theirs = (**doc)["inputs"];
        if (obj_only && theirs.is_array() && !theirs.empty()) {
            theirs = json::array({theirs[0]});
        }
        if (const std::string why = inputs_difference(inputs, theirs); !why.empty()) {
            return engine::invalid_input("--out " + options.out_dir.string() +
                                         " holds another capture (" + name + ": " + why +
                                         "); use another folder, or --overwrite to replace it");
        }
    }
    return {};
}

engine::Result<int> remove_capture_files(const fs::path& dir) {
    std::error_code ec;
    int removed = 0;
    std::vector<fs::path> doomed;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        if (is_capture_file(it->path().filename().string())) {
            doomed.push_back(it->path());
        }
    }
    for (const fs::path& path : doomed) {
        if (!fs::remove(path, ec) && ec) {
            return engine::fail(
                engine::Error::Kind::kIo,
                "--overwrite: cannot remove " + path.string() + " (" + ec.message() + ")");
        }
        ++removed;
    }
    return removed;
}

}  // namespace app

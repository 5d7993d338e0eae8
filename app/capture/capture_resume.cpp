// app/capture/capture_resume.cpp — reading an earlier capture.json and the frames on disk for
// --resume.
#include "app/capture/capture_resume.h"

#include <algorithm>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>

#include "app/capture/capture_record.h"
#include "app/capture/frame_check.h"
#include "app/capture/frame_name.h"
#include "app/capture/input_identity.h"
#include "app/capture/shard.h"
#include "app/common/json_text.h"
#include "app/common/untrusted_file.h"
#include "app/scene_io/scene_json.h"

namespace app {
namespace {

namespace fs = std::filesystem;

const char* format_name(ImageFormat format) {
    return format == ImageFormat::kNone ? "none" : format_extension(format);
}

/// The name padding of the capture being resumed: capture.json's, or 4 (what captures wrote
/// before it was recorded). Names must not get wider mid-capture, or they would stop sorting.
engine::Result<int> resumed_digits(const nlohmann::json& doc, const fs::path& json_path,
                                   int frames) {
    int digits = kMinFrameDigits;
    if (doc.contains("frame_name_digits") && doc["frame_name_digits"].is_number_integer()) {
        digits = std::clamp(doc["frame_name_digits"].get<int>(), kMinFrameDigits, 10);
    }
    if (frame_name_digits(frames) > digits) {
        return engine::invalid_input("--resume: " + json_path.string() + " names frames with " +
                                     std::to_string(digits) + " digits, too few for --frames " +
                                     std::to_string(frames) +
                                     "; start a new capture in another folder");
    }
    return digits;
}

/// The most bytes a record or its frames.jsonl may have: about 200 bytes a frame, for ten million.
constexpr size_t kMaxRecordBytes = size_t{2} << 30;

engine::Result<nlohmann::json> read_capture_json(const fs::path& path) {
    auto text = read_untrusted_file(path, kMaxRecordBytes, "--resume: ");
    if (!text) {
        return std::unexpected(text.error());
    }
    if (!*text) {
        return engine::invalid_input("--resume: " + path.string() +
                                     " not found: there is no capture to resume");
    }
    nlohmann::json doc = nlohmann::json::parse(**text, nullptr, /*allow_exceptions=*/false);
    if (!doc.is_object() || !doc.contains("scene")) {
        return engine::invalid_input("--resume: " + path.string() + " is not a capture.json");
    }
    return doc;
}

/// The frame number of a per-frame record, if it is one.
std::optional<int> record_frame(const nlohmann::json& f) {
    if (!f.is_object() || !f.contains("frame") || !f["frame"].is_number_integer()) {
        return std::nullopt;
    }
    const auto k = f["frame"].get<int64_t>();
    return k >= 0 && k <= int64_t{1} << 30 ? std::optional<int>(static_cast<int>(k)) : std::nullopt;
}

/// The earlier run's per-frame records by frame number: capture.json's, then (for a capture that
/// streamed them) the lines of its frames.jsonl. A line cut short by a crash is no record.
engine::Result<std::map<int, nlohmann::json>> earlier_records(const nlohmann::json& doc,
                                                              const Options& options) {
    std::map<int, nlohmann::json> records;
    const nlohmann::json& frames = doc.value("frames", nlohmann::json::array());
    for (const nlohmann::json& f : frames.is_array() ? frames : nlohmann::json::array()) {
        if (const auto k = record_frame(f)) {
            records.emplace(*k, f);
        }
    }
    if (!doc.contains("frames_file")) {
        return records;
    }
    auto text = read_untrusted_file(capture_stream_path(options), kMaxRecordBytes, "--resume: ");
    if (!text) {
        return std::unexpected(text.error());
    }
    std::istringstream in(text->value_or(""));
    std::string line;
    while (std::getline(in, line)) {
        auto f = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
        if (const auto k = record_frame(f)) {
            records.emplace(*k, std::move(f));
        }
    }
    return records;
}

/// Checks the frame files from the block's first: the first frame that is missing or damaged.
engine::Result<int> first_frame_to_render(const Options& options, const Block& block, int digits) {
    std::string name;
    int k = block.begin;
    for (; options.format != ImageFormat::kNone && k < block.end; ++k) {
        format_frame_name(name, k, digits, options.format);
        auto check = check_frame_file(options.out_dir / name, options.format, options.scene.width,
                                      options.scene.height, "--resume: ");
        if (!check) {
            return std::unexpected(check.error());
        }
        if (check->state != FrameCheck::State::kWhole) {
            break;
        }
    }
    return k;
}

/// Whether the capture.json at `json_path` (read into `doc`) was made with the same scene, view
/// and format as `options` ask for: --resume only continues the same capture. (Not const: a
/// record without "scene" reads as null there, as operator[] makes it.)
engine::Result<void> check_same_capture(nlohmann::json& doc, const fs::path& json_path,
                                        const Options& options) {
    // The mesh files' contents are compared once read (check_same_inputs), not their paths.
    nlohmann::json ours = {{"scene", scene_to_json(options.scene)}};
    if (doc.contains("inputs")) {
        ours["inputs"] = nlohmann::json::array();
    }
    if (identity_scene(doc) != identity_scene(ours)) {
        return engine::invalid_input(
            "--resume: " + json_path.string() +
            " was captured with other scene parameters; resume with the same flags");
    }
    // A record from before views were recorded was a single view.
    const nlohmann::json single = view_json(engine::view::ViewSettings{});
    const nlohmann::json& view = doc.contains("view") ? doc["view"] : single;
    const nlohmann::json mode = view.is_object() ? view.value("mode", nlohmann::json()) : view;
    // The single view ignores --split and --diff-scale.
    const bool both_single =
        mode == "single" && options.view.mode == engine::view::ViewMode::kSingle;
    if (view != view_json(options.view) && !both_single) {
        return engine::invalid_input(
            "--resume: " + json_path.string() + " was captured in the " + json_text(mode) +
            " view or with other view settings; resume with the same --view, --split "
            "and --diff-scale");
    }
    const nlohmann::json& summary = doc.value("summary", nlohmann::json::object());
    if (summary.is_object() && summary.contains("format") &&
        summary["format"] != format_name(options.format)) {
        return engine::invalid_input("--resume: " + json_path.string() + " was captured as " +
                                     json_text(summary["format"]) + ", not " +
                                     format_name(options.format));
    }
    return {};
}

}  // namespace

void remove_own_temporaries(const Options& options) {
    std::error_code ec;
    for (const fs::directory_entry& entry : fs::directory_iterator(options.out_dir, ec)) {
        const std::string name = entry.path().filename().string();
        const size_t tmp = name.find(".tmp-");
        if (tmp != std::string::npos && capture_owns_file(options, name.substr(0, tmp))) {
            fs::remove(entry.path(), ec);
        }
    }
}

nlohmann::json unrecorded_frame(int frame, int digits, ImageFormat format, double fps) {
    const nlohmann::json file = format == ImageFormat::kNone
                                    ? nlohmann::json()
                                    : nlohmann::json(frame_file_name(frame, digits, format));
    return {{"frame", frame},      {"file", file},      {"t", double(frame) / fps},
            {"frame_ms", nullptr}, {"gpu_ms", nullptr}, {"latency_ms", nullptr}};
}

engine::Result<ResumePoint> find_resume_point(const Options& options) {
    const Block block = capture_frames(options);  // [0, frames), or a --shard's frames
    ResumePoint point;
    point.first_frame = block.begin;
    point.name_digits = frame_name_digits(options.frames);
    if (!options.resume) {
        return point;
    }
    const fs::path json_path = capture_record_path(options);
    // A scheduler reruns a failed task with the same command line, --resume included, and the
    // first try may have died before it wrote anything: a shard with no record starts afresh.
    if (std::error_code ec; options.shard && !fs::exists(json_path, ec)) {
        return point;
    }
    auto doc = read_capture_json(json_path);
    if (!doc) {
        return std::unexpected(doc.error());
    }
    if (auto same = check_same_capture(*doc, json_path, options); !same) {
        return std::unexpected(same.error());
    }
    auto digits = resumed_digits(*doc, json_path, options.frames);
    if (!digits) {
        return std::unexpected(digits.error());
    }
    point.name_digits = *digits;
    point.earlier_streamed = doc->contains("frames_file");
    auto first = first_frame_to_render(options, block, point.name_digits);
    if (!first) {
        return std::unexpected(first.error());
    }
    point.first_frame = *first;
    auto records = earlier_records(*doc, options);
    if (!records) {
        return std::unexpected(records.error());
    }
    // One record a frame on disk, named by its number: never a name an earlier record gave.
    bool all_recorded = true;
    for (int k = block.begin; k < point.first_frame; ++k) {
        const auto found = records->find(k);
        nlohmann::json f = found != records->end() ? found->second : nlohmann::json();
        all_recorded = all_recorded && f.is_object();
        const nlohmann::json fresh =
            unrecorded_frame(k, point.name_digits, options.format, options.scene.fps);
        if (!f.is_object()) {
            f = fresh;
        }
        f["file"] = fresh["file"];
        f["t"] = fresh["t"];
        point.earlier_frames.push_back(std::move(f));
    }
    point.finished = point.first_frame == block.end && all_recorded &&
                     doc->value("partial", true) == false &&
                     doc->value("frames_completed", -1) == block.end;
    return point;
}

}  // namespace app

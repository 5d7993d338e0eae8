// app/merge/merge_plan.cpp — finding and checking the shards of a capture (app/merge/merge_plan.h).
#include "app/merge/merge_plan.h"

#include <algorithm>
#include <optional>
#include <set>
#include <string>
#include <system_error>

#include "app/capture/frame_check.h"
#include "app/capture/input_identity.h"
#include "app/capture/shard.h"
#include "app/common/json_text.h"
#include "app/common/record_folders.h"
#include "app/common/sha256.h"
#include "app/common/text.h"

namespace app {

std::unexpected<engine::Error> merge_invalid(const std::string& message) {
    return engine::invalid_input("merge: " + message);
}

namespace {

namespace fs = std::filesystem;
using engine::Result;

/// "frames 3..5", "frame 3": the frames of `block`, as messages name them.
std::string frame_span(const Block& block) {
    if (block.size() == 1) {
        return "frame " + std::to_string(block.begin);
    }
    return "frames " + std::to_string(block.begin) + ".." + std::to_string(block.end - 1);
}

/// "a, b, c and 4 more": at most `shown` of `items`.
std::string listing(const std::vector<std::string>& items, size_t shown = 5) {
    std::string out;
    for (size_t i = 0; i < items.size() && i < shown; ++i) {
        out += (i == 0 ? "" : ", ") + items[i];
    }
    if (items.size() > shown) {
        out += " and " + std::to_string(items.size() - shown) + " more";
    }
    return out;
}

/// What a capture shard's record is called, and how merge words its errors.
RecordKind capture_shard_records() {
    return {"merge: ",
            [](const std::string& name) { return parse_shard_record_name(name).has_value(); },
            " holds no shard record (shard-I-of-N.json): is it the --out of a vkshade --shard run?",
            "no shard folders given (see vkshade merge --help)"};
}

/// Whether `r` is a shard of the capture `ref` is a shard of.
Result<void> check_same_capture(const ShardRecord& ref, const ShardRecord& r) {
    const std::string p = r.path.string(), q = ref.path.string();
    if (parse_shard_record_name(r.path.filename().string()) != r.shard) {
        return merge_invalid(p + " says it is shard " + to_string(r.shard) +
                             ", not the one its name says");
    }
    if (r.shard.count != ref.shard.count) {
        return merge_invalid(p + " is one of " + std::to_string(r.shard.count) + " shards, but " +
                             q + " one of " + std::to_string(ref.shard.count) +
                             ": they are not shards of one capture");
    }
    if (r.frames != ref.frames) {
        return merge_invalid(p + " is a shard of --frames " + std::to_string(r.frames) + ", but " +
                             q + " of --frames " + std::to_string(ref.frames));
    }
    // Mesh and material files are compared by content, not by path (app/capture/input_identity.h).
    if (identity_scene(r.doc) != identity_scene(ref.doc)) {
        return merge_invalid(p + " was rendered from another scene than " + q);
    }
    if (r.doc.contains("inputs") || ref.doc.contains("inputs")) {
        const nlohmann::json none;
        const std::string why =
            inputs_difference(r.doc.value("inputs", none), ref.doc.value("inputs", none));
        if (!why.empty()) {
            return merge_invalid(p + " was rendered from other files than " + q + ": " + why);
        }
    }
    if (record_view(r) != record_view(ref)) {
        return merge_invalid(p + " and " + q +
                             " show different views (--view, --split, --diff-scale)");
    }
    if (r.digits != ref.digits) {
        return merge_invalid(p + " pads its frame names to " + std::to_string(r.digits) +
                             " digits, " + q + " to " + std::to_string(ref.digits));
    }
    if (r.format != ref.format) {
        return merge_invalid(p + " and " + q + " wrote their frames in different formats");
    }
    if (record_version(r) != record_version(ref)) {
        return merge_invalid(p + " was written by vkshade " + record_version(r) + ", " + q +
                             " by " + record_version(ref));
    }
    return {};
}

/// Whether `r` covers its block, finished it, and lists only frames of it.
Result<void> check_block(const ShardRecord& r) {
    const std::string p = r.path.string();
    const Block expected = shard_block(r.shard, r.frames);
    if (r.block != expected) {
        return merge_invalid(p + " covers " + frame_span(r.block) + ", but shard " +
                             to_string(r.shard) + " of " + std::to_string(r.frames) +
                             " frames is " + frame_span(expected));
    }
    if (r.partial || r.frames_completed < r.block.end) {
        const int done = std::max(0, r.frames_completed - r.block.begin);
        return merge_invalid(p + " is half-written: its task did not finish (the record counts " +
                             std::to_string(done) + " of its " + std::to_string(r.block.size()) +
                             " frames" +
                             (r.stopped_by.empty() ? "" : "; stopped by " + r.stopped_by) +
                             "); rerun that task, --resume continues it");
    }
    // Exactly one record for each frame of the block, under the name its number gives: the
    // merged capture.json lists what the shards rendered, and nothing a record made up.
    std::set<int64_t> seen;
    for (const nlohmann::json& f : record_frames(r)) {
        const bool numbered =
            f.is_object() && f.contains("frame") && f["frame"].is_number_integer();
        const int64_t k = numbered ? f["frame"].get<int64_t>() : -1;
        if (k < r.block.begin || k >= r.block.end || !seen.insert(k).second) {
            return merge_invalid(p + " lists a frame record outside its " + frame_span(r.block) +
                                 " or twice: " + one_line(json_text(f)));
        }
        const std::string name = capture_frame_file(static_cast<int>(k), r.digits, r.format);
        if (!f.contains("file") || f["file"] != name) {
            return merge_invalid(p + " names frame " + std::to_string(k) + "'s file " +
                                 one_line(json_text(f.value("file", nlohmann::json()))) + ", not " +
                                 name);
        }
    }
    if (seen.size() != static_cast<size_t>(r.block.size())) {
        return merge_invalid(p + " lists " + std::to_string(seen.size()) +
                             " frame records for its " + std::to_string(r.block.size()) +
                             " frames (" + frame_span(r.block) +
                             "); rerun that task with --resume to rebuild it");
    }
    return {};
}

/// The records in index order; a missing or doubled index is an error.
Result<std::vector<ShardRecord>> by_index(std::vector<ShardRecord> all) {
    const int count = all.front().shard.count;
    std::vector<std::optional<ShardRecord>> slots(static_cast<size_t>(count));
    for (ShardRecord& r : all) {
        auto& slot = slots[static_cast<size_t>(r.shard.index)];
        if (slot) {
            return merge_invalid("shard " + to_string(r.shard) + " is in both " +
                                 slot->path.string() + " and " + r.path.string() +
                                 " (overlapping shards: " + frame_span(r.block) + " twice)");
        }
        slot = std::move(r);
    }
    std::vector<std::string> missing;
    for (int i = 0; i < count; ++i) {
        if (!slots[static_cast<size_t>(i)]) {
            const Block b = shard_block(Shard{i, count}, all.front().frames);
            missing.push_back(std::to_string(i) + " (" + frame_span(b) + ")");
        }
    }
    if (!missing.empty()) {
        return merge_invalid(std::string(missing.size() == 1 ? "shard " : "shards ") +
                             listing(missing, 8) + " of " + std::to_string(count) +
                             " missing: no folder given holds its record");
    }
    std::vector<ShardRecord> ordered;
    for (auto& slot : slots) {
        ordered.push_back(std::move(*slot));
    }
    return ordered;
}

/// Whether frame `k`, gone from its shard folder, is in `move->out` whole with the journal's hash:
/// moved there by the interrupted merge --move that wrote the journal.
Result<bool> moved_already(MergePlan& plan, const MoveContext* move, int k) {
    if (move == nullptr || move->journal == nullptr) {
        return false;
    }
    const fs::path file = move->out / capture_frame_file(k, plan.digits, plan.format);
    auto check = check_frame_file(file, plan.format, plan.width, plan.height, "merge: ");
    if (!check) {
        return std::unexpected(check.error());
    }
    const std::string& expected = move->journal->frame_sha256[static_cast<size_t>(k)];
    if (check->state != FrameCheck::State::kWhole || sha256_hex(check->bytes) != expected) {
        return false;
    }
    plan.moved[static_cast<size_t>(k)] = true;
    plan.frame_sha256[static_cast<size_t>(k)] = expected;
    return true;
}

/// Every frame file of every shard, checked as a frame of the capture: a symbolic link or other
/// non-file is an error naming it; missing or damaged frames are listed. With `move`, each is
/// hashed, and one an interrupted move took to --out is found there.
Result<void> check_frame_files(MergePlan& plan, const MoveContext* move) {
    std::vector<std::string> missing;
    std::vector<std::string> damaged;
    if (move != nullptr) {
        plan.frame_sha256.assign(static_cast<size_t>(plan.frames), std::string());
        plan.moved.assign(static_cast<size_t>(plan.frames), false);
    }
    for (const ShardRecord& s : plan.shards) {
        for (int k = s.block.begin; k < s.block.end; ++k) {
            const fs::path file = frame_source(plan, s, k);
            auto check = check_frame_file(file, plan.format, plan.width, plan.height, "merge: ");
            if (!check) {
                return std::unexpected(check.error());
            }
            if (check->state == FrameCheck::State::kMissing) {
                auto moved = moved_already(plan, move, k);
                if (!moved) {
                    return std::unexpected(moved.error());
                }
                if (!*moved) {
                    missing.push_back(file.string());
                }
            } else if (check->state == FrameCheck::State::kDamaged) {
                damaged.push_back(file.string() + " (" + check->why + ")");
            } else if (move != nullptr) {
                plan.frame_sha256[static_cast<size_t>(k)] = sha256_hex(check->bytes);
            }
        }
    }
    if (!damaged.empty()) {
        return merge_invalid(
            std::to_string(damaged.size()) + (damaged.size() == 1 ? " frame is" : " frames are") +
            " damaged: " + listing(damaged) + "; rerun its task with --resume to redo it");
    }
    if (!missing.empty()) {
        return merge_invalid(std::to_string(missing.size()) +
                             (missing.size() == 1 ? " frame is" : " frames are") +
                             " missing: " + listing(missing));
    }
    return {};
}

/// Whether an interrupted move's journal in --out is of the capture `plan` merges.
Result<void> check_journal(const MergePlan& plan, const MoveContext* move) {
    if (move == nullptr || move->journal == nullptr) {
        return {};
    }
    if (move->journal->capture != move_identity(plan) ||
        move->journal->frame_sha256.size() != static_cast<size_t>(plan.frames)) {
        return merge_invalid("--out " + move->out.string() + " holds " +
                             move_journal_path(move->out).filename().string() +
                             ", the journal of an unfinished merge --move of another capture "
                             "or other shard folders: rerun that merge as it was, or remove it");
    }
    return {};
}

}  // namespace

fs::path frame_source(const MergePlan& plan, const ShardRecord& shard, int frame) {
    return shard.dir / capture_frame_file(frame, plan.digits, plan.format);
}

Result<MergePlan> plan_merge(const std::vector<fs::path>& dirs, const MoveContext* move) {
    auto read = read_record_folders<ShardRecord>(dirs, capture_shard_records(), read_shard_record);
    if (!read) {
        return std::unexpected(read.error());
    }
    std::vector<ShardRecord> all = std::move(*read);
    for (const ShardRecord& r : all) {
        if (auto same = check_same_capture(all.front(), r); !same) {
            return std::unexpected(same.error());
        }
        if (auto block = check_block(r); !block) {
            return std::unexpected(block.error());
        }
    }
    MergePlan plan;
    plan.frames = all.front().frames;
    plan.format = all.front().format;
    plan.digits = all.front().digits;
    plan.width = all.front().width;
    plan.height = all.front().height;
    auto ordered = by_index(std::move(all));
    if (!ordered) {
        return std::unexpected(ordered.error());
    }
    plan.shards = std::move(*ordered);
    if (auto journal = check_journal(plan, move); !journal) {
        return std::unexpected(journal.error());
    }
    if (auto files = check_frame_files(plan, move); !files) {
        return std::unexpected(files.error());
    }
    return plan;
}

}  // namespace app

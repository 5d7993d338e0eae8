// app/merge/merge.cpp — `vkshade merge --out DIR [--move] SHARD_DIR...`: checks the shards of a
// capture, copies or moves their frames into DIR and writes the capture.json a single run would.
//
// Everything is checked first (app/merge/merge_plan.h): bad input is one line, exit 2, and nothing
// is written to --out, which is not even created. A frame is copied from the bytes that were read
// and checked (app/capture/frame_check.h; a symbolic link is never followed), through a temporary
// name, fsync and a rename; the folder is fsync'd and capture.json is written last, so a folder
// with a capture.json is a whole capture, after a crash too. --move keeps a journal in DIR first
// (app/merge/move_journal.h), so a move stopped at any moment is finished by rerunning it.
#include <unistd.h>

// GCC 12's false -Wnull-dereference in libstdc++'s string code when CLI11's parser is inlined
// (app/cli/options.cpp says more).
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "app/capture/frame_check.h"
#include "app/capture/frame_log.h"
#include "app/cli/commands.h"
#include "app/common/command.h"
#include "app/common/folder_lock.h"
#include "app/common/json_text.h"
#include "app/common/stop_signal.h"
#include "app/common/text.h"
#include "app/merge/merge_plan.h"
#include "engine/core/atomic_file.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using engine::Result;

std::unexpected<engine::Error> io_error(const std::string& message) {
    return engine::fail(engine::Error::Kind::kIo, "merge: " + message);
}

struct MergeOptions {
    fs::path out;
    std::vector<fs::path> dirs;
    bool move = false;
    bool help = false;
    std::string help_text;
};

Result<MergeOptions> parse_merge_options(int argc, const char* const* argv) {
    MergeOptions o;
    CLI::App cli{
        "vkshade merge: put the shards of a capture (vkshade --frames N --shard I/N) "
        "back together into one capture.",
        "vkshade merge"};
    cli.set_help_flag("-h,--help", "print this help and exit");
    cli.add_option("--out", o.out, "the merged capture's folder: new, empty or a shard folder")
        ->type_name("DIR")
        ->required();
    cli.add_flag("--move", o.move, "move the frames instead of copying them");
    cli.add_option("SHARD_DIR", o.dirs, "the shards' --out folders (one, if they shared it)")
        ->required();
    cli.footer(
        "Checks that the shards are every shard of one capture (scene, --frames, format), each\n"
        "finished, no frame missing or twice, before it writes anything.\n"
        "Exit codes: 0 merged, 2 bad input (nothing written), 1 an I/O failure.");
    try {
        cli.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        o.help = true;
        o.help_text = cli.help();
        return o;
    } catch (const CLI::ParseError& e) {
        return merge_invalid(one_line(e.what()) + " (see vkshade merge --help)");
    }
    if (o.out.empty()) {
        return merge_invalid("--out: the output folder must not be empty");
    }
    return o;
}

bool same_folder(const fs::path& a, const fs::path& b) {
    std::error_code ec1, ec2;
    return fs::weakly_canonical(a, ec1) == fs::weakly_canonical(b, ec2) && !ec1 && !ec2;
}

/// Whether the capture can be written to `out`: a folder that is one of the shard folders, or
/// one that holds no capture yet (or only the one an interrupted move of it was finishing, when
/// `resuming_move`) and that this process may write.
Result<void> check_out(const fs::path& out, const MergePlan& plan, bool resuming_move) {
    std::error_code ec;
    const fs::file_status status = fs::status(out, ec);
    if (fs::exists(status) && !fs::is_directory(status)) {
        return merge_invalid("--out " + out.string() + " is not a folder");
    }
    const bool is_shard_folder = std::ranges::any_of(
        plan.shards, [&](const ShardRecord& s) { return same_folder(s.dir, out); });
    if (!is_shard_folder && !resuming_move && fs::exists(out / capture_record_file(), ec)) {
        return merge_invalid("--out " + out.string() + " already holds a capture (" +
                             capture_record_file() +
                             "); merge into a new folder or into the folder the shards shared");
    }
    fs::path existing = fs::absolute(out, ec);
    while (!fs::exists(existing, ec) && existing.has_parent_path() &&
           existing != existing.parent_path()) {
        existing = existing.parent_path();
    }
    if (::access(existing.c_str(), W_OK) != 0) {
        return merge_invalid("--out " + out.string() + ": " + existing.string() +
                             " is not writable");
    }
    return {};
}

/// Copies the frame `from` to `to`: read once without following a link, checked, and written
/// from those bytes through a temporary name, fsync and a rename (the folder is synced later).
Result<void> copy_whole(const MergePlan& plan, const fs::path& from, const fs::path& to) {
    auto check = check_frame_file(from, plan.format, plan.width, plan.height, "merge: ");
    if (!check) {
        return std::unexpected(check.error());
    }
    if (check->state != FrameCheck::State::kWhole) {  // changed since the plan checked it
        return merge_invalid(from.string() + " changed while merging (" +
                             (check->state == FrameCheck::State::kMissing ? "gone" : check->why) +
                             ")");
    }
    return engine::write_bytes_atomic(to, check->bytes, engine::SyncFolder::kNo);
}

Result<void> transfer(const MergePlan& plan, const fs::path& from, const fs::path& to, bool move) {
    if (!move) {
        return copy_whole(plan, from, to);
    }
    std::error_code ec;
    fs::rename(from, to, ec);  // renames a link itself, were one put there since the check
    if (ec == std::errc::cross_device_link) {  // another file system: copy, then remove
        if (auto copied = copy_whole(plan, from, to); !copied) {
            return copied;
        }
        fs::remove(from, ec);
    }
    if (ec) {
        return io_error("cannot move " + from.string() + " to " + to.string() + " (" +
                        ec.message() + ")");
    }
    return {};
}

/// The tests' fault injection point: with VKSHADE_TEST_MERGE_KILL_AT equal to `point`, the merge
/// kills itself with SIGKILL there, as the OOM killer or a lost node would. Points: "journal"
/// (written, nothing moved), "K" (K frames moved), "record" (capture.json written, the merge not
/// yet exited).
void kill_at_test_point(const std::string& point) {
    const char* at = std::getenv("VKSHADE_TEST_MERGE_KILL_AT");
    if (at != nullptr && point == at) {
        std::raise(SIGKILL);
    }
}

/// Brings every frame into `out`; returns how many were copied or moved.
Result<int> gather_frames(const MergePlan& plan, const fs::path& out, bool move) {
    int moved = 0;
    for (const ShardRecord& s : plan.shards) {
        if (same_folder(s.dir, out)) {
            continue;  // a shared folder merged in place: its frames are where they belong
        }
        for (int k = s.block.begin; k < s.block.end; ++k) {
            if (!plan.moved.empty() && plan.moved[static_cast<size_t>(k)]) {
                ++moved;  // in `out` already: moved by the interrupted run the journal is of
                continue;
            }
            if (const int signal_number = stop_signal(); signal_number != 0) {
                return io_error(std::string("stopped by ") + stop_signal_name(signal_number) +
                                " after " + std::to_string(moved) + " frames, each whole; " +
                                "no capture.json written: rerun the same merge to finish it");
            }
            const fs::path from = frame_source(plan, s, k);
            if (auto done = transfer(plan, from, out / from.filename(), move); !done) {
                return std::unexpected(done.error());
            }
            ++moved;
            kill_at_test_point(std::to_string(moved));
        }
    }
    return moved;
}

/// A single run of more than FrameLogSettings::frames_in_json frames keeps its per-frame records
/// in frames.jsonl, not in capture.json; so does the merge of one.
Result<void> stream_long_frames(nlohmann::json& merged, const fs::path& out) {
    nlohmann::json& frames = merged["frames"];
    if (static_cast<long long>(frames.size()) <= FrameLogSettings{}.frames_in_json) {
        return {};
    }
    std::string text;
    for (const nlohmann::json& f : frames) {
        text += json_text(f) + "\n";
    }
    const fs::path path = out / "frames.jsonl";
    if (auto w = engine::write_bytes_atomic(path, text); !w) {
        return std::unexpected(w.error());
    }
    merged.erase("frames");
    merged["frames_file"] = path.filename().string();
    return {};
}

/// One warning line when the shards ran on more than one device or driver: a driver may round a
/// last bit differently, so the merged frames may not be one device's capture.
void warn_mixed_devices(const MergePlan& plan) {
    const std::vector<ShardDevices> devices = shard_devices(plan.shards);
    if (devices.size() < 2) {
        return;
    }
    std::string which;
    for (const ShardDevices& d : devices) {
        std::string indices;
        for (const int i : d.shards) {
            indices += (indices.empty() ? "" : ", ") + std::to_string(i);
        }
        which += (which.empty() ? "" : "; ") +
                 std::string(d.shards.size() == 1 ? "shard " : "shards ") + indices + " on " +
                 describe_device(d.device);
    }
    std::fprintf(stderr,
                 "vkshade: warning: merge: the shards ran on %zu devices or drivers: %s (their "
                 "frames may differ in the last bit; capture.json's summary.frames_per_device "
                 "lists them)\n",
                 devices.size(), one_line(which).c_str());
}

/// Whether `name` is a file a merge of `plan` writes in `out`: a frame of the capture (under the
/// name its number gives), capture.json, frames.jsonl or the journal.
bool is_merge_file(const MergePlan& plan, const std::string& name, const fs::path& out) {
    if (name == capture_record_file() || name == "frames.jsonl" ||
        name == move_journal_path(out).filename().string()) {
        return true;
    }
    constexpr std::string_view kPrefix = "frame_";
    if (!name.starts_with(kPrefix)) {
        return false;
    }
    int k = -1;
    const char* first = name.data() + kPrefix.size();
    const auto [end, ec] = std::from_chars(first, name.data() + name.size(), k);
    return ec == std::errc() && end != first && k >= 0 && k < plan.frames &&
           name == capture_frame_file(k, plan.digits, plan.format);
}

/// Removes the temporaries ("NAME.tmp-PID") of the files this merge writes in `out` (its frames,
/// capture.json, frames.jsonl, the journal) that a killed merge left: never complete, never
/// needed. Called under the lock of `out`'s record, so never a live merge's; not in a shard folder
/// merged in place, where the frames' temporaries are its shards' (each under its own lock).
void remove_merge_temporaries(const MergePlan& plan, const fs::path& out) {
    const bool shard_folder = std::ranges::any_of(
        plan.shards, [&](const ShardRecord& s) { return same_folder(s.dir, out); });
    std::error_code ec;
    std::vector<fs::path> doomed;
    for (const fs::directory_entry& entry : fs::directory_iterator(out, ec)) {
        const std::string name = entry.path().filename().string();
        const size_t tmp = name.find(".tmp-");
        if (tmp == std::string::npos) {
            continue;
        }
        const std::string base = name.substr(0, tmp);
        if (is_merge_file(plan, base, out) && !(shard_folder && base.starts_with("frame_"))) {
            doomed.push_back(entry.path());
        }
    }
    for (const fs::path& path : doomed) {
        fs::remove(path, ec);
    }
}

/// Whether a merge of `plan` into `out` moves any frame (a shard folder that is `out` keeps its
/// frames where they are).
bool moves_frames(const MergePlan& plan, const fs::path& out) {
    return std::ranges::any_of(plan.shards,
                               [&](const ShardRecord& s) { return !same_folder(s.dir, out); });
}

Result<std::string> run_merge(const MergeOptions& o) {
    // --move: the journal of an interrupted move (app/merge/move_journal.h) lets the plan find
    // the frames it moved.
    std::optional<MoveJournal> journal;
    if (o.move) {
        auto read = read_move_journal(o.out);
        if (!read) {
            return std::unexpected(read.error());
        }
        journal = std::move(*read);
    }
    const MoveContext move{o.out, journal ? &*journal : nullptr};
    auto plan = plan_merge(o.dirs, o.move ? &move : nullptr);
    if (!plan) {
        return std::unexpected(plan.error());
    }
    if (auto out = check_out(o.out, *plan, journal.has_value()); !out) {
        return std::unexpected(out.error());
    }
    warn_mixed_devices(*plan);
    // From here a signal stops the merge between two frames (stop_signal() arms it): every
    // file written is whole, and the temporary of a frame being written is never left.
    (void)stop_signal();
    std::error_code ec;
    fs::create_directories(o.out, ec);
    if (ec || !fs::is_directory(o.out, ec)) {  // bad input, as for a capture's --out: exit 2
        return merge_invalid("--out " + o.out.string() + ": cannot create the folder (" +
                             (ec ? ec.message() : std::string("not a folder")) + ")");
    }
    // One writer of the merged record at a time (a capture into the same folder takes it too).
    auto lock =
        FolderLock::take(lock_path_for(o.out / capture_record_file()), "merge: --out ", stderr);
    if (!lock) {
        return std::unexpected(lock.error());
    }
    remove_merge_temporaries(*plan, o.out);
    const bool journaled = o.move && moves_frames(*plan, o.out);
    if (journaled && !journal) {  // before the first frame leaves its shard folder
        if (auto w = write_move_journal(o.out, *plan); !w) {
            return std::unexpected(w.error());
        }
        kill_at_test_point("journal");
    }
    auto moved = gather_frames(*plan, o.out, o.move);
    if (!moved) {
        return std::unexpected(moved.error());
    }
    // The frames' names are durable before the record that lists them is written.
    if (auto synced = engine::sync_folder(o.out); !synced) {
        return std::unexpected(synced.error());
    }
    nlohmann::json merged = merged_capture_json(plan->shards);
    if (auto streamed = stream_long_frames(merged, o.out); !streamed) {
        return std::unexpected(streamed.error());
    }
    const std::string text = json_text(merged, 2) + "\n";
    const fs::path record = o.out / capture_record_file();
    if (auto w = engine::write_bytes_atomic(record, text); !w) {
        return std::unexpected(w.error());
    }
    if (journaled) {
        kill_at_test_point("record");
    }
    return "vkshade merge: " + std::to_string(plan->frames) + " frames from " +
           std::to_string(plan->shards.size()) + " shards (" + std::to_string(*moved) +
           (o.move ? " moved" : " copied") + ") -> " + record.string();
}

}  // namespace

int run_merge_command(int argc, const char* const* argv) {
    const auto options = parse_merge_options(argc, argv);
    if (const auto done = exit_before_running(options, [](const MergeOptions& o) {
            return o.help ? o.help_text.c_str() : nullptr;
        })) {
        return *done;
    }
    const StopOnSignals stop_on_signals;  // SIGINT, SIGTERM, SIGHUP: stop between frames
    auto line = run_merge(*options);
    if (const int signal_number = stop_signal(); !line && signal_number != 0) {
        (void)report_error(line.error());
        return 128 + signal_number;
    }
    if (!line) {
        return report_error(line.error());
    }
    std::printf("%s\n", line->c_str());
    return 0;
}

}  // namespace app

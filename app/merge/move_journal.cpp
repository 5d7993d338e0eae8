// app/merge/move_journal.cpp — the journal of `vkshade merge --move` (app/merge/move_journal.h).
#include "app/merge/move_journal.h"

#include <system_error>

#include "app/capture/input_identity.h"
#include "app/common/json_text.h"
#include "app/common/untrusted_file.h"
#include "app/merge/merge_plan.h"
#include "engine/core/atomic_file.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// 100 bytes a frame leaves room for a 10-million-frame capture.
constexpr size_t kMaxJournalBytes = size_t{1} << 30;

bool is_sha256(const json& v) {
    if (!v.is_string() || v.get<std::string>().size() != 64) {
        return false;
    }
    for (const char c : v.get<std::string>()) {
        if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) {
            return false;
        }
    }
    return true;
}

}  // namespace

fs::path move_journal_path(const fs::path& out) {
    return out / "merge-move.json";
}

json move_identity(const MergePlan& plan) {
    const ShardRecord& first = plan.shards.front();
    json shards = json::array();
    for (const ShardRecord& s : plan.shards) {
        shards.push_back({{"folder", s.dir.string()}, {"record", s.path.filename().string()}});
    }
    return {{"scene", identity_scene(first.doc)},
            {"view", record_view(first)},
            {"inputs", first.doc.value("inputs", json())},
            {"frames", plan.frames},
            {"format", first.doc["summary"]["format"]},
            {"frame_name_digits", plan.digits},
            {"shards", std::move(shards)}};
}

engine::Result<std::optional<MoveJournal>> read_move_journal(const fs::path& out) {
    const fs::path path = move_journal_path(out);
    auto text = read_untrusted_file(path, kMaxJournalBytes, "merge: ");
    if (!text) {
        return std::unexpected(text.error());
    }
    if (!*text) {
        return std::optional<MoveJournal>();
    }
    const json doc = json::parse(**text, nullptr, /*allow_exceptions=*/false);
    MoveJournal journal;
    const json frames = doc.is_object() ? doc.value("frame_sha256", json()) : json();
    bool ok = doc.is_object() && doc.contains("capture") && frames.is_array();
    for (size_t k = 0; ok && k < frames.size(); ++k) {
        ok = is_sha256(frames[k]);
        if (ok) {
            journal.frame_sha256.push_back(frames[k].get<std::string>());
        }
    }
    if (!ok) {
        return engine::invalid_input("merge: " + path.string() +
                                     " is not the journal of a merge --move (remove it if no "
                                     "merge --move into this folder was interrupted)");
    }
    journal.capture = doc["capture"];
    return std::optional<MoveJournal>(std::move(journal));
}

engine::Result<void> write_move_journal(const fs::path& out, const MergePlan& plan) {
    const json doc = {{"vkshade_merge_move", 1},
                      {"capture", move_identity(plan)},
                      {"frame_sha256", plan.frame_sha256}};
    return engine::write_bytes_atomic(move_journal_path(out), json_text(doc) + "\n");
}

}  // namespace app

// app/common/record_folders.h — reading the records that shards leave in their folders: the one
// loop `vkshade merge` (capture shards) and `vkshade report --merge` (report shards) share.
#pragma once

#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/error.h"

namespace app {

/// What a kind of shard record looks like, and how its errors read.
struct RecordKind {
    std::string error_prefix;                           ///< "merge: "
    std::function<bool(const std::string&)> is_record;  ///< takes a file name
    std::string none_found;  ///< ends the error for a folder with none: " holds no ..."
    std::string no_folders;  ///< the error when `dirs` is empty: "no shard folders given"
};

/// The records in `dir` (by name); a missing, unreadable or record-less folder is an error.
engine::Result<std::vector<std::filesystem::path>> record_files(const std::filesystem::path& dir,
                                                                const RecordKind& kind);

/// Every record in `dirs`, read by `read(dir, path)` (a folder given twice is read once).
template <typename Record, typename Read>
engine::Result<std::vector<Record>> read_record_folders(
    const std::vector<std::filesystem::path>& dirs, const RecordKind& kind, Read read) {
    std::vector<Record> all;
    std::set<std::filesystem::path> seen;
    for (const std::filesystem::path& dir : dirs) {
        std::error_code ec;
        if (!seen.insert(std::filesystem::weakly_canonical(dir, ec)).second) {
            continue;
        }
        auto records = record_files(dir, kind);
        if (!records) {
            return std::unexpected(records.error());
        }
        for (const std::filesystem::path& path : *records) {
            auto record = read(dir, path);
            if (!record) {
                return std::unexpected(record.error());
            }
            all.push_back(std::move(*record));
        }
    }
    if (all.empty()) {
        return engine::invalid_input(kind.error_prefix + kind.no_folders);
    }
    return all;
}

}  // namespace app

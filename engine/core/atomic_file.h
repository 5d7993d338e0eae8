// engine/core/atomic_file.h — whole-file writes that a reader never sees half done, and that a
// crash never leaves half done.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

#include "engine/core/error.h"

namespace engine {

/// Whether a write also makes its folder's entry durable (fsync of the folder).
enum class SyncFolder { kYes, kNo };

/// Writes `bytes` to `path` through a temporary file in the same folder ("<path>.tmp-<pid>",
/// opened without following a symbolic link), fsync'd before the rename, so a reader never sees a
/// half-written file and a crash (power loss, SIGKILL) leaves the old file or the new one; then the
/// folder is fsync'd (unless SyncFolder::kNo: a caller writing many files syncs it once, with
/// sync_folder). The error names the file and keeps errno's text.
Result<void> write_bytes_atomic(const std::filesystem::path& path, std::string_view bytes,
                                SyncFolder sync = SyncFolder::kYes);
/// write_bytes_atomic of `bytes`, the folder synced.
Result<void> write_file_atomic(const std::filesystem::path& path,
                               const std::vector<uint8_t>& bytes);

/// fsync of the folder `dir`, so the renames into it survive a crash. The error names the folder.
Result<void> sync_folder(const std::filesystem::path& dir);

}  // namespace engine

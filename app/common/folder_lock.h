// app/common/folder_lock.h — a lock file that refuses a second writer of the same capture record
// in a folder (a capture, a shard's rerun, a merge), on this host or another that shares the
// folder.
//
// The lock is "<record>.lock" beside the record it guards (capture.json.lock,
// shard-1-of-4.json.lock): shards that share a folder each lock their own record and run side by
// side, while a second run of the same shard or capture is refused. It is taken with flock(2),
// which the kernel (and NFSv4, as a byte-range lock) releases when the holder dies, SIGKILL
// included, so a crashed run never blocks its rerun; the file holds the holder's host and pid for
// the message. A lock file left by a process that is gone is taken over with a note line.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

#include "engine/core/error.h"

namespace app {

class FolderLock {
  public:
    /// Takes the lock at `path`. Held by a live process: kInvalidInput, "<prefix><dir> is in use:
    /// <what> is being written by pid N on HOST (<path>)". A lock file of a dead holder is taken
    /// over, with one "vkshade: note: ..." line on `notes` (none when null).
    static engine::Result<FolderLock> take(const std::filesystem::path& path,
                                           const std::string& prefix, std::FILE* notes);
    FolderLock(FolderLock&& other) noexcept;
    FolderLock& operator=(FolderLock&&) = delete;
    FolderLock(const FolderLock&) = delete;
    ~FolderLock();

  private:
    FolderLock(int fd, std::filesystem::path path) : fd_(fd), path_(std::move(path)) {}
    int fd_ = -1;
    std::filesystem::path path_;
};

/// "<record>.lock": the lock file that guards the record at `record`.
std::filesystem::path lock_path_for(const std::filesystem::path& record);

}  // namespace app

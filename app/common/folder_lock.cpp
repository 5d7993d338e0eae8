// app/common/folder_lock.cpp — see folder_lock.h.
#include "app/common/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace app {
namespace {

namespace fs = std::filesystem;

std::string host_name() {
    char name[256] = {};
    if (::gethostname(name, sizeof(name) - 1) != 0) {
        return "unknown-host";
    }
    return name;
}

/// The "host pid" a lock file holds ("" when empty or unreadable).
std::string holder_of(int fd) {
    char text[320] = {};
    const ssize_t n = ::pread(fd, text, sizeof(text) - 1, 0);
    std::string holder(text, n > 0 ? static_cast<size_t>(n) : 0);
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == '\0')) {
        holder.pop_back();
    }
    return holder;
}

/// "pid 123 on node7" from "node7 123".
std::string describe(const std::string& holder) {
    const size_t space = holder.rfind(' ');
    if (holder.empty() || space == std::string::npos) {
        return "another process";
    }
    return "pid " + holder.substr(space + 1) + " on " + holder.substr(0, space);
}

std::unexpected<engine::Error> io_fail(const fs::path& path, const char* what, int error_number) {
    return engine::fail(
        engine::Error::Kind::kIo,
        path.string() + ": cannot " + what + " the lock (" + std::strerror(error_number) + ")");
}

}  // namespace

fs::path lock_path_for(const fs::path& record) {
    fs::path lock = record;
    lock += ".lock";
    return lock;
}

engine::Result<FolderLock> FolderLock::take(const fs::path& path, const std::string& prefix,
                                            std::FILE* notes) {
    // A holder that is done unlinks the file while it still holds the lock; whoever had opened
    // the old file then locks an unlinked inode, so the lock counts only once the path still
    // names the file that was locked (the retry loop).
    for (int attempt = 0; attempt < 100; ++attempt) {
        const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
        if (fd < 0) {
            return io_fail(path, "open", errno);
        }
        if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
            const int error_number = errno;
            const std::string holder = holder_of(fd);
            ::close(fd);
            if (error_number == EWOULDBLOCK) {
                return engine::invalid_input(
                    prefix + path.parent_path().string() + " is in use: " + describe(holder) +
                    " is writing the same capture there (" + path.string() + ")");
            }
            return io_fail(path, "take", error_number);
        }
        struct stat locked {};
        struct stat named {};
        if (::fstat(fd, &locked) != 0 || ::lstat(path.c_str(), &named) != 0 ||
            locked.st_ino != named.st_ino || locked.st_dev != named.st_dev) {
            ::close(fd);
            continue;
        }
        const std::string stale = holder_of(fd);
        if (!stale.empty() && notes != nullptr) {
            std::fprintf(notes,
                         "vkshade: note: taking over the lock %s left by %s, which is gone\n",
                         path.c_str(), describe(stale).c_str());
        }
        const std::string mine = host_name() + " " + std::to_string(::getpid()) + "\n";
        if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, mine.data(), mine.size(), 0) < 0) {
            const int error_number = errno;
            ::close(fd);
            return io_fail(path, "write", error_number);
        }
        return FolderLock(fd, path);
    }
    return engine::fail(engine::Error::Kind::kIo,
                        path.string() + ": cannot take the lock (it keeps being replaced)");
}

FolderLock::FolderLock(FolderLock&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), path_(std::move(other.path_)) {}

FolderLock::~FolderLock() {
    if (fd_ >= 0) {
        ::unlink(path_.c_str());  // while still holding it: see take()
        ::close(fd_);
    }
}

}  // namespace app

// engine/core/atomic_file.cpp — whole-file writes through a temporary, fsync and a rename.
#include "engine/core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace engine {
namespace {

std::unexpected<Error> io_fail(const std::filesystem::path& path, int error_number) {
    return fail(Error::Kind::kIo, path.string() + ": " + std::strerror(error_number));
}

/// write() until done; 0 or the errno of the failure (EIO for a write that wrote nothing).
int write_all(int fd, std::string_view bytes) {
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd, bytes.data(), bytes.size());
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            return n < 0 ? errno : EIO;
        }
        bytes.remove_prefix(static_cast<size_t>(n));
    }
    return 0;
}

}  // namespace

Result<void> write_bytes_atomic(const std::filesystem::path& path, std::string_view bytes,
                                SyncFolder sync) {
    // Same folder as the target, so the rename never crosses a file system and stays atomic; the
    // pid keeps two processes writing the same file from sharing a temporary. O_NOFOLLOW: a link
    // planted under the temporary's name is not written through.
    std::filesystem::path temp = path;
    temp += ".tmp-" + std::to_string(::getpid());
    const int fd =
        ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd < 0) {
        return io_fail(path, errno);
    }
    int error_number = write_all(fd, bytes);
    // fsync before the rename: otherwise a crash can leave the new name on an empty file.
    if (error_number == 0 && ::fsync(fd) != 0) {
        error_number = errno;
    }
    // close reports write errors that were delayed (a full disk on some file systems).
    if (::close(fd) != 0 && error_number == 0) {
        error_number = errno;
    }
    if (error_number == 0 && ::rename(temp.c_str(), path.c_str()) != 0) {
        error_number = errno;
    }
    if (error_number != 0) {
        ::unlink(temp.c_str());
        return io_fail(path, error_number);
    }
    if (sync == SyncFolder::kYes) {
        return sync_folder(path.has_parent_path() ? path.parent_path() : ".");
    }
    return {};
}

Result<void> write_file_atomic(const std::filesystem::path& path,
                               const std::vector<uint8_t>& bytes) {
    return write_bytes_atomic(
        path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

Result<void> sync_folder(const std::filesystem::path& dir) {
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) {
        return io_fail(dir, errno);
    }
    // EINVAL: a file system that cannot sync a folder (some FUSE ones); nothing more can be done.
    const int error_number = ::fsync(fd) != 0 && errno != EINVAL ? errno : 0;
    ::close(fd);
    if (error_number != 0) {
        return io_fail(dir, error_number);
    }
    return {};
}

}  // namespace engine

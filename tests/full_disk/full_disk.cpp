// tests/full_disk/full_disk.cpp — libvkshade_full_disk.so, an LD_PRELOAD library for the tests: a
// full disk (ENOSPC) without root, a mount or a file system image.
//
//   LD_PRELOAD=<build>/tests/full_disk/libvkshade_full_disk.so
//   VKSHADE_FULL_DISK_DIR=DIR  VKSHADE_FULL_DISK_BYTES=N
//
// The regular files directly in DIR behave as if DIR were a file system of N bytes: a write that
// would make them hold more together writes what still fits and then fails with ENOSPC, as a full
// file system does, and fsync / fdatasync of a file in DIR fail with ENOSPC while the files hold
// more than N (data that stdio wrote past the limit: glibc's stdio writes through its own internal
// write, which a preloaded write() does not see; so does a file system that allocates late, such
// as NFS or XFS, report a full disk); posix_fallocate past N fails with ENOSPC. Removing a file
// gives its bytes back. Other files, and every
// other call, are untouched. One lock serialises the checked writes, so that threads writing at
// once cannot overfill the folder between a check and its write.
#include <dirent.h>
#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>

namespace {

struct Disk {
    std::string dir;  // realpath of VKSHADE_FULL_DISK_DIR; empty: nothing is full
    off_t capacity = 0;
    std::mutex mutex;
};

Disk& disk() {
    static Disk* d = [] {
        auto* made = new Disk;  // never destroyed: writes may come during exit
        const char* dir = std::getenv("VKSHADE_FULL_DISK_DIR");
        const char* bytes = std::getenv("VKSHADE_FULL_DISK_BYTES");
        char resolved[PATH_MAX];
        if (dir != nullptr && bytes != nullptr && ::realpath(dir, resolved) != nullptr) {
            made->dir = resolved;
            made->capacity = static_cast<off_t>(std::strtoll(bytes, nullptr, 10));
        }
        return made;
    }();
    return *d;
}

template <typename Fn>
Fn next(const char* name) {
    return reinterpret_cast<Fn>(::dlsym(RTLD_NEXT, name));
}

/// Whether `fd` is a regular file directly in the full folder; its size then.
bool in_full_dir(int fd, off_t& size) {
    const Disk& d = disk();
    struct stat st {};
    if (d.dir.empty() || ::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        return false;
    }
    char link[64];
    char path[PATH_MAX];
    std::snprintf(link, sizeof(link), "/proc/self/fd/%d", fd);
    const ssize_t n = ::readlink(link, path, sizeof(path) - 1);
    if (n <= 0) {
        return false;
    }
    path[n] = '\0';
    const char* slash = std::strrchr(path, '/');
    size = st.st_size;
    return slash != nullptr && std::string(path, static_cast<size_t>(slash - path)) == d.dir;
}

/// The bytes the regular files directly in the full folder hold together.
off_t used_bytes() {
    const Disk& d = disk();
    off_t used = 0;
    DIR* folder = ::opendir(d.dir.c_str());
    if (folder == nullptr) {
        return 0;
    }
    while (const dirent* entry = ::readdir(folder)) {
        struct stat st {};
        if (::fstatat(::dirfd(folder), entry->d_name, &st, AT_SYMLINK_NOFOLLOW) == 0 &&
            S_ISREG(st.st_mode)) {
            used += st.st_size;
        }
    }
    ::closedir(folder);
    return used;
}

/// How many of `count` bytes at `offset` of a file of `size` bytes fit: all of them, what fits,
/// or 0 (the write fails with ENOSPC).
size_t fitting(off_t offset, size_t count, off_t size) {
    const off_t free = std::max<off_t>(0, disk().capacity - used_bytes());
    const off_t overwritten = std::max<off_t>(0, size - offset);  // rewriting takes no space
    const off_t room = overwritten + free;
    return static_cast<size_t>(std::min<off_t>(room, static_cast<off_t>(count)));
}

/// Runs `write` (a call writing `count` bytes at `offset`) with what fits; ENOSPC when nothing
/// does.
template <typename Write>
ssize_t checked(int fd, size_t count, off_t offset, Write write_part) {
    off_t size = 0;
    if (count == 0 || !in_full_dir(fd, size)) {
        return write_part(count);
    }
    const std::lock_guard lock(disk().mutex);
    if (offset < 0) {  // the file position, or the end under O_APPEND
        const int flags = ::fcntl(fd, F_GETFL);
        offset = (flags >= 0 && (flags & O_APPEND) != 0) ? size : ::lseek(fd, 0, SEEK_CUR);
    }
    const size_t fits = fitting(offset, count, size);
    if (fits == 0) {
        errno = ENOSPC;
        return -1;
    }
    return write_part(fits);
}

/// fsync and fdatasync: ENOSPC while the folder holds more than it can.
int checked_sync(int fd, const char* name) {
    using Sync = int (*)(int);
    static const Sync real_fsync = next<Sync>("fsync");
    static const Sync real_fdatasync = next<Sync>("fdatasync");
    off_t size = 0;
    if (in_full_dir(fd, size) && used_bytes() > disk().capacity) {
        errno = ENOSPC;
        return -1;
    }
    return std::strcmp(name, "fsync") == 0 ? real_fsync(fd) : real_fdatasync(fd);
}

}  // namespace

extern "C" {

ssize_t write(int fd, const void* data, size_t count) {
    using Write = ssize_t (*)(int, const void*, size_t);
    static const Write real = next<Write>("write");
    return checked(fd, count, -1, [&](size_t n) { return real(fd, data, n); });
}

ssize_t pwrite(int fd, const void* data, size_t count, off_t offset) {
    using Pwrite = ssize_t (*)(int, const void*, size_t, off_t);
    static const Pwrite real = next<Pwrite>("pwrite");
    return checked(fd, count, offset, [&](size_t n) { return real(fd, data, n, offset); });
}

ssize_t pwrite64(int fd, const void* data, size_t count, off_t offset) {
    return pwrite(fd, data, count, offset);
}

ssize_t writev(int fd, const struct iovec* parts, int count) {
    using Writev = ssize_t (*)(int, const struct iovec*, int);
    static const Writev real = next<Writev>("writev");
    size_t total = 0;
    for (int i = 0; i < count; ++i) {
        total += parts[i].iov_len;
    }
    // All or nothing: a short writev is allowed, but no caller here depends on one.
    return checked(fd, total, -1, [&](size_t n) -> ssize_t {
        if (n < total) {
            errno = ENOSPC;
            return -1;
        }
        return real(fd, parts, count);
    });
}

int posix_fallocate(int fd, off_t offset, off_t length) {
    using Fallocate = int (*)(int, off_t, off_t);
    static const Fallocate real = next<Fallocate>("posix_fallocate");
    off_t size = 0;
    if (length > 0 && in_full_dir(fd, size)) {
        const std::lock_guard lock(disk().mutex);
        if (fitting(offset, static_cast<size_t>(length), size) < static_cast<size_t>(length)) {
            return ENOSPC;  // posix_fallocate returns the error; errno is not set
        }
        return real(fd, offset, length);
    }
    return real(fd, offset, length);
}

int posix_fallocate64(int fd, off_t offset, off_t length) {
    return posix_fallocate(fd, offset, length);
}

int fsync(int fd) {
    return checked_sync(fd, "fsync");
}

int fdatasync(int fd) {
    return checked_sync(fd, "fdatasync");
}

}  // extern "C"

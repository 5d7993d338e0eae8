// app/scene_io/input_file.cpp — type and size checks before reading, a non-blocking open, then a
// bounded read.
#include "app/scene_io/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

namespace app {
namespace {

/// "a named pipe (FIFO)", "a folder": what a path that is not a regular file is, for the message.
const char* file_kind(mode_t mode) {
    if (S_ISDIR(mode)) {
        return "a folder";
    }
    if (S_ISFIFO(mode)) {
        return "a named pipe (FIFO)";
    }
    if (S_ISCHR(mode)) {
        return "a character device";
    }
    if (S_ISBLK(mode)) {
        return "a block device";
    }
    if (S_ISSOCK(mode)) {
        return "a socket";
    }
    return "not a regular file";
}

/// Closes the descriptor on every path out of read_input_file.
struct Descriptor {
    int fd = -1;
    ~Descriptor() {
        if (fd >= 0) {
            ::close(fd);
        }
    }
};

}  // namespace

engine::Result<std::string> read_input_file(const std::filesystem::path& path, size_t max_bytes,
                                            const std::string& what) {
    const std::string name = path.string();
    const auto not_regular = [&](mode_t mode) {
        return engine::invalid_input(name + ": " + file_kind(mode) +
                                     ", not a regular file; cannot read it as the " + what);
    };
    struct stat before {};
    if (::stat(path.c_str(), &before) != 0) {
        return engine::invalid_input(name + ": cannot open the " + what + " (" +
                                     std::strerror(errno) + ")");
    }
    if (!S_ISREG(before.st_mode)) {
        return not_regular(before.st_mode);  // refused before open(): a FIFO would block in it
    }
    // O_NONBLOCK: should the path become a FIFO between stat and open, open returns at once
    // instead of waiting for a writer; the fstat below then refuses it.
    Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
    if (file.fd < 0) {
        return engine::invalid_input(name + ": cannot open the " + what + " (" +
                                     std::strerror(errno) + ")");
    }
    struct stat opened {};
    if (::fstat(file.fd, &opened) != 0 || !S_ISREG(opened.st_mode)) {
        return not_regular(opened.st_mode);
    }
    const auto too_large = [&](const std::string& size) {
        return engine::invalid_input(name + ": the " + what + " is too large (" + size +
                                     " bytes; the limit is " + std::to_string(max_bytes) + ")");
    };
    if (static_cast<uintmax_t>(opened.st_size) > max_bytes) {
        return too_large(std::to_string(opened.st_size));
    }
    // Read up to one past the limit: a file that grows while it is read has no size to check.
    // One byte more than the size, so the read that finds the end needs no larger buffer.
    std::string text(static_cast<size_t>(opened.st_size) + 1, '\0');
    size_t have = 0;
    while (have <= max_bytes) {
        if (have == text.size()) {
            text.resize(std::min(max_bytes + 1, std::max<size_t>(text.size() * 2, 1 << 16)));
        }
        const ssize_t n = ::read(file.fd, text.data() + have, text.size() - have);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n < 0) {
            return engine::invalid_input(name + ": cannot read the " + what + " (" +
                                         std::strerror(errno) + ")");
        }
        if (n == 0) {
            break;
        }
        have += static_cast<size_t>(n);
    }
    if (have > max_bytes) {
        return too_large("more than " + std::to_string(max_bytes));
    }
    text.resize(have);
    return text;
}

}  // namespace app

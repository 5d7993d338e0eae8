// app/common/untrusted_file.cpp — see untrusted_file.h.
#include "app/common/untrusted_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace app {
namespace {

/// Closes a descriptor when it goes out of scope.
class Fd {
  public:
    explicit Fd(int fd) : fd_(fd) {}
    ~Fd() {
        if (fd_ >= 0) {
            ::close(fd_);
        }
    }
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;
    int get() const { return fd_; }

  private:
    int fd_;
};

std::string errno_text(int error_number) {
    return std::strerror(error_number);
}

}  // namespace

engine::Result<std::optional<std::string>> read_untrusted_file(const std::filesystem::path& path,
                                                               size_t max_bytes,
                                                               const std::string& prefix) {
    const std::string name = prefix + path.string();
    // O_NONBLOCK: a FIFO planted in the folder must not block the open; it is refused below.
    const Fd fd(::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK));
    if (fd.get() < 0) {
        const int error_number = errno;
        if (error_number == ENOENT) {
            return std::nullopt;
        }
        if (error_number == ELOOP) {
            return engine::invalid_input(name +
                                         " is a symbolic link: vkshade reads only plain files");
        }
        if (error_number == EACCES || error_number == EPERM) {
            return engine::invalid_input(name + ": permission denied (" + errno_text(error_number) +
                                         ")");
        }
        return engine::fail(engine::Error::Kind::kIo,
                            name + ": cannot open (" + errno_text(error_number) + ")");
    }
    struct stat info {};
    if (::fstat(fd.get(), &info) != 0) {
        return engine::fail(engine::Error::Kind::kIo,
                            name + ": cannot stat (" + errno_text(errno) + ")");
    }
    if (!S_ISREG(info.st_mode)) {
        return engine::invalid_input(name + " is not a plain file");
    }
    const auto size = static_cast<size_t>(info.st_size);
    if (size > max_bytes) {
        return engine::invalid_input(name + " is " + std::to_string(size) +
                                     " bytes, more than such a file can be (" +
                                     std::to_string(max_bytes) + ")");
    }
    std::string bytes(size, '\0');
    size_t done = 0;
    while (done < size) {
        const ssize_t n = ::read(fd.get(), bytes.data() + done, size - done);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n < 0) {
            return engine::fail(engine::Error::Kind::kIo,
                                name + ": cannot read (" + errno_text(errno) + ")");
        }
        if (n == 0) {
            break;  // shrank while being read: what was read is what it holds
        }
        done += static_cast<size_t>(n);
    }
    bytes.resize(done);
    return bytes;
}

}  // namespace app

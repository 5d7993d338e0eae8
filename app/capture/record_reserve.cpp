// app/capture/record_reserve.cpp — room on disk kept for the final record (record_reserve.h).
#include "app/capture/record_reserve.h"

#include <fcntl.h>
#include <unistd.h>

#include <string>
#include <system_error>
#include <utility>

namespace app {

namespace fs = std::filesystem;

namespace {

// Generous for one frame's line in capture.json's "frames" (frame, file, t and three timings
// written with their keys: about 130 bytes) and for the summary, run and engine accounts that the
// final record adds to the first one.
constexpr uint64_t kBytesPerFrame = 256;
constexpr uint64_t kBytesAdded = 4 * 1024;

}  // namespace

RecordReserve RecordReserve::make(const fs::path& record, uint64_t bytes) {
    fs::path path = record;
    path += ".tmp-" + std::to_string(::getpid()) + ".reserve";
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (fd < 0) {
        return RecordReserve(fs::path());
    }
    const bool allocated = ::posix_fallocate(fd, 0, static_cast<off_t>(bytes)) == 0;
    ::close(fd);
    if (!allocated) {
        ::unlink(path.c_str());
        return RecordReserve(fs::path());
    }
    return RecordReserve(std::move(path));
}

RecordReserve::RecordReserve(RecordReserve&& other) noexcept : path_(std::move(other.path_)) {
    other.path_.clear();
}

RecordReserve::~RecordReserve() {
    release();
}

void RecordReserve::release() {
    if (!path_.empty()) {
        ::unlink(path_.c_str());
        path_.clear();
    }
}

uint64_t RecordReserve::bytes_for(const fs::path& start_record, uint64_t frames) {
    std::error_code ec;
    const uintmax_t base = fs::file_size(start_record, ec);
    return (ec ? 0 : static_cast<uint64_t>(base)) + kBytesAdded + kBytesPerFrame * frames;
}

}  // namespace app

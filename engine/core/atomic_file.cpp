// engine/core/atomic_file.cpp — whole-file writes through a temporary and a rename.
#include "engine/core/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

namespace engine {
namespace {

// errno of the call that just failed; EIO where the C library left it unset (ISO C lets fwrite
// and fflush fail without setting it).
int last_error() {
    return errno != 0 ? errno : EIO;
}

std::unexpected<Error> io_fail(const std::filesystem::path& path, int error_number) {
    return fail(Error::Kind::kIo, path.string() + ": " + std::strerror(error_number));
}

}  // namespace

Result<void> write_file_atomic(const std::filesystem::path& path,
                               const std::vector<uint8_t>& bytes) {
    // Same folder as the target, so the rename never crosses a file system and stays atomic; the
    // pid keeps two processes writing the same file from sharing a temporary.
    std::filesystem::path temp = path;
    temp += ".tmp-" + std::to_string(getpid());

    errno = 0;
    std::FILE* file = std::fopen(temp.c_str(), "wb");
    if (file == nullptr) {
        return io_fail(path, last_error());
    }
    int error_number = 0;
    if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), file) != bytes.size()) {
        error_number = last_error();
    }
    if (std::fflush(file) != 0 && error_number == 0) {
        error_number = last_error();
    }
    // fclose reports write errors that buffering delayed (a full disk), so it is checked too.
    if (std::fclose(file) != 0 && error_number == 0) {
        error_number = last_error();
    }
    if (error_number == 0 && std::rename(temp.c_str(), path.c_str()) != 0) {
        error_number = last_error();
    }
    if (error_number != 0) {
        std::remove(temp.c_str());
        return io_fail(path, error_number);
    }
    return {};
}

}  // namespace engine

// app/common/out_folder.cpp — the --out check every writing subcommand runs first
// (app/common/out_folder.h).
#include "app/common/out_folder.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

namespace app {

engine::Result<void> check_out_dir(const std::filesystem::path& dir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const auto refuse = [&](const std::string& why) {
        return engine::fail(engine::Error::Kind::kInvalidInput,
                            "--out " + dir.string() + ": " + why);
    };
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
        return refuse("not a folder");
    }
    fs::path existing = fs::absolute(dir, ec);
    while (!fs::exists(existing, ec) && existing.has_relative_path()) {
        existing = existing.parent_path();
    }
    if (!fs::is_directory(existing, ec)) {
        return refuse(existing.string() + " is not a folder");
    }
    const fs::path probe =
        existing / (".vkshade-probe-" + std::to_string(static_cast<long>(::getpid())));
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0) {
        return refuse("cannot create files in " + existing.string() + " (" + std::strerror(errno) +
                      ")");
    }
    ::close(fd);
    fs::remove(probe, ec);
    return {};
}

}  // namespace app

// app/common/child_process.h — starting a program the way a user's shell does: argv and envp built
// before fork, the environment filtered, stdin from /dev/null, stdout and stderr to files, an
// optional file-size limit; waiting with a deadline and the child's resource usage.
//
// The one process-spawning helper: `vkshade bench` runs captures as child processes (what a
// user's process pays, start-up and all) and the tests run the binary through it
// (tests/support/child_process.h).
#pragma once

#include <sys/resource.h>
#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/error.h"

namespace app {

/// This process's environment without the variables named in `drop` and with `set` ("NAME=value")
/// added; an entry of `set` replaces an inherited variable of the same name.
std::vector<std::string> child_environment(const std::vector<std::string>& drop,
                                           const std::vector<std::string>& set);

/// What to start and where its output goes.
struct SpawnRequest {
    std::filesystem::path binary;
    std::vector<std::string> args;  ///< after argv[0] (which is `binary`)
    std::vector<std::string> env;   ///< the whole environment, "NAME=value" (child_environment)
    std::filesystem::path stdout_path = "/dev/null";
    std::filesystem::path stderr_path = "/dev/null";
    /// A descriptor the child reads as stdin (the read end of a pipe) instead of /dev/null, and
    /// one it writes its stderr to instead of stderr_path; -1: unused. Either stays open here.
    int stdin_fd = -1;
    int stderr_fd = -1;
    /// RLIMIT_FSIZE in bytes: a write past it fails with EFBIG, as on a full disk (SIGXFSZ is
    /// ignored in the child so the write returns the error instead of killing the process).
    std::optional<uint64_t> file_size_limit;
};

/// How a child ended.
struct ChildExit {
    int code = -1;        ///< the exit code, 128 + signal if a signal ended it, -1: still running
    double wall_s = 0.0;  ///< seconds from spawn to exit
    rusage usage{};       ///< its resource usage (ru_maxrss in KiB, ru_minflt, CPU times)
};

/// A started child process; destroying one that still runs kills it (SIGKILL) and reaps it.
class ChildProcess {
  public:
    /// Forks and execs `request`. Everything the child needs is built before fork(); after it,
    /// only async-signal-safe calls. A binary that cannot be executed exits with 127.
    static engine::Result<ChildProcess> spawn(const SpawnRequest& request);
    ChildProcess() = default;
    ChildProcess(ChildProcess&& other) noexcept;
    ChildProcess& operator=(ChildProcess&& other) noexcept;
    ~ChildProcess();
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    bool running() const { return pid_ > 0; }
    pid_t pid() const { return pid_; }
    void signal(int signal_number) const;
    /// Waits for the exit, at most `limit` (none: without a limit). On a timeout the child keeps
    /// running and `code` is -1.
    ChildExit wait(std::optional<std::chrono::milliseconds> limit = std::nullopt);

  private:
    pid_t pid_ = -1;
    std::chrono::steady_clock::time_point started_;
};

}  // namespace app

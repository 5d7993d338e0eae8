// tests/support/child_process.h — starting the vkshade binary the way a user's shell does, for the
// tests that run it: in the background (to signal it), with a file-size limit (a full disk), with
// stdout and stderr captured to files. The spawning itself is app/common/child_process.h, which
// `vkshade bench` uses too.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/common/child_process.h"

namespace vkshade_test {

struct ChildOptions {
    /// RLIMIT_FSIZE in bytes: a write past it fails with EFBIG, as on a full disk (SIGXFSZ is
    /// ignored in the child so the write returns the error instead of killing the process).
    std::optional<size_t> file_size_limit;
    std::vector<std::string> extra_env;  ///< "NAME=value", added to the test's environment
};

/// A started vkshade process; its output goes to <log_dir>/stdout.txt and stderr.txt.
class Child {
  public:
    Child(const std::filesystem::path& binary, const std::vector<std::string>& args,
          const std::filesystem::path& log_dir, const ChildOptions& options = {});

    bool started() const { return child_.running(); }
    void send(int signal_number) const;
    /// The exit code (128 + signal if a signal ended it), or -1 if it ran past `limit` (it is
    /// killed then).
    int wait(std::chrono::seconds limit = std::chrono::seconds(240));
    std::string out() const;
    std::string err() const;

  private:
    app::ChildProcess child_;  // killed and reaped on destruction if still running
    std::filesystem::path log_dir_;
};

/// Polls until `path` exists or `limit` passes; returns whether it exists.
bool wait_for_file(const std::filesystem::path& path, std::chrono::seconds limit);

/// Runs to completion: Child(...).wait().
struct RunOutput {
    int exit_code = -1;
    std::string out;
    std::string err;
};
RunOutput run_child(const std::filesystem::path& binary, const std::vector<std::string>& args,
                    const std::filesystem::path& log_dir, const ChildOptions& options = {});

}  // namespace vkshade_test

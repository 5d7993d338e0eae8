// tests/support/child_process.cpp — the tests' view of app/common/child_process.h: output to files
// in a log folder, no display, a bounded wait.
#include "tests/support/child_process.h"

#include <thread>

#include "tests/support/capture_folder.h"

namespace vkshade_test {
namespace {

namespace fs = std::filesystem;

}  // namespace

Child::Child(const fs::path& binary, const std::vector<std::string>& args, const fs::path& log_dir,
             const ChildOptions& options)
    : log_dir_(log_dir) {
    fs::create_directories(log_dir);
    app::SpawnRequest request;
    request.binary = binary;
    request.args = args;
    // Headless runs need no display: the tests prove they never look for one.
    request.env = app::child_environment({"DISPLAY", "WAYLAND_DISPLAY"}, options.extra_env);
    request.stdout_path = log_dir / "stdout.txt";
    request.stderr_path = log_dir / "stderr.txt";
    if (options.file_size_limit) {
        request.file_size_limit = *options.file_size_limit;
    }
    if (auto child = app::ChildProcess::spawn(request)) {
        child_ = std::move(*child);
    }
}

void Child::send(int signal_number) const {
    child_.signal(signal_number);
}

int Child::wait(std::chrono::seconds limit) {
    return child_.wait(limit).code;  // -1 past the limit; the destructor kills it
}

std::string Child::out() const {
    return read_file(log_dir_ / "stdout.txt");
}

std::string Child::err() const {
    return read_file(log_dir_ / "stderr.txt");
}

bool wait_for_file(const fs::path& path, std::chrono::seconds limit) {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (!fs::exists(path)) {
        if (std::chrono::steady_clock::now() > deadline) {
            return false;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return true;
}

RunOutput run_child(const fs::path& binary, const std::vector<std::string>& args,
                    const fs::path& log_dir, const ChildOptions& options) {
    Child child(binary, args, log_dir, options);
    RunOutput result;
    result.exit_code = child.wait();
    result.out = child.out();
    result.err = child.err();
    return result;
}

}  // namespace vkshade_test

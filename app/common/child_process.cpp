// app/common/child_process.cpp — fork/exec with redirected output, a file-size limit and a bounded
// wait (app/common/child_process.h).
#include "app/common/child_process.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <thread>
#include <utility>

extern char** environ;

namespace app {

namespace {

std::string name_of(const std::string& entry) {
    return entry.substr(0, entry.find('='));
}

/// In the forked child: only async-signal-safe calls until execve.
[[noreturn]] void exec_child(const char* binary, char* const* argv, char* const* envp,
                             const char* out_path, const char* err_path, int in_fd, int err_fd,
                             const std::optional<uint64_t>& file_size_limit) {
    const int in = in_fd >= 0 ? in_fd : open("/dev/null", O_RDONLY);
    const int out = open(out_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = err_fd >= 0 ? err_fd : open(err_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0) {
        _exit(127);
    }
    dup2(in, STDIN_FILENO);
    dup2(out, STDOUT_FILENO);
    dup2(err, STDERR_FILENO);
    // An ignored signal stays ignored across execve: the parent may ignore SIGPIPE (a --video
    // capture does), the child gets the default.
    signal(SIGPIPE, SIG_DFL);
    if (file_size_limit) {
        const rlimit limit{*file_size_limit, *file_size_limit};
        setrlimit(RLIMIT_FSIZE, &limit);
        signal(SIGXFSZ, SIG_IGN);
    }
    execve(binary, argv, envp);
    _exit(127);
}

std::vector<char*> pointers_to(std::vector<std::string>& strings) {
    std::vector<char*> pointers;
    pointers.reserve(strings.size() + 1);
    for (std::string& s : strings) {
        pointers.push_back(s.data());
    }
    pointers.push_back(nullptr);
    return pointers;
}

}  // namespace

std::vector<std::string> child_environment(const std::vector<std::string>& drop,
                                           const std::vector<std::string>& set) {
    std::vector<std::string> env;
    for (char** e = environ; *e != nullptr; ++e) {
        const std::string entry = *e;
        const std::string name = name_of(entry);
        bool replaced = false;
        for (const std::string& d : drop) {
            replaced = replaced || d == name;
        }
        for (const std::string& s : set) {
            replaced = replaced || name_of(s) == name;
        }
        if (!replaced) {
            env.push_back(entry);
        }
    }
    env.insert(env.end(), set.begin(), set.end());
    return env;
}

engine::Result<ChildProcess> ChildProcess::spawn(const SpawnRequest& request) {
    std::vector<std::string> argv_s{request.binary.string()};
    argv_s.insert(argv_s.end(), request.args.begin(), request.args.end());
    std::vector<std::string> env_s = request.env;
    const std::vector<char*> argv = pointers_to(argv_s);
    const std::vector<char*> envp = pointers_to(env_s);
    const std::string binary = request.binary.string();
    const std::string out_path = request.stdout_path.string();
    const std::string err_path = request.stderr_path.string();
    ChildProcess child;
    child.started_ = std::chrono::steady_clock::now();
    child.pid_ = fork();
    if (child.pid_ == 0) {
        exec_child(binary.c_str(), argv.data(), envp.data(), out_path.c_str(), err_path.c_str(),
                   request.stdin_fd, request.stderr_fd, request.file_size_limit);
    }
    if (child.pid_ < 0) {
        return engine::fail(engine::Error::Kind::kIo,
                            binary + ": cannot start a process (" + std::strerror(errno) + ")");
    }
    return child;
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(std::exchange(other.pid_, -1)), started_(other.started_) {}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
    if (this != &other) {
        ChildProcess gone(std::move(*this));  // kills and reaps what this held
        pid_ = std::exchange(other.pid_, -1);
        started_ = other.started_;
    }
    return *this;
}

ChildProcess::~ChildProcess() {
    if (pid_ > 0) {
        kill(pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
    }
}

void ChildProcess::signal(int signal_number) const {
    if (pid_ > 0) {
        kill(pid_, signal_number);
    }
}

ChildExit ChildProcess::wait(std::optional<std::chrono::milliseconds> limit) {
    ChildExit result;
    if (pid_ <= 0) {
        return result;
    }
    const auto deadline = limit ? std::chrono::steady_clock::now() + *limit
                                : std::chrono::steady_clock::time_point::max();
    int status = 0;
    for (;;) {
        const pid_t done = wait4(pid_, &status, limit ? WNOHANG : 0, &result.usage);
        if (done == pid_) {
            break;
        }
        if (done < 0 && errno != EINTR) {
            pid_ = -1;  // not our child any more (reaped elsewhere): nothing to wait for
            return result;
        }
        if (std::chrono::steady_clock::now() > deadline) {
            return result;  // still running: the caller decides (the destructor kills it)
        }
        if (done == 0) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    }
    result.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    result.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    pid_ = -1;
    return result;
}

}  // namespace app

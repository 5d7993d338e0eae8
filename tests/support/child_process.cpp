// tests/support/child_process.cpp — fork/exec with a file-size limit, signals and a bounded wait.
#include "tests/support/child_process.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <thread>

#include "tests/support/capture_folder.h"

extern char** environ;

namespace vkshade_test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> child_environment(const std::vector<std::string>& extra) {
    std::vector<std::string> env;
    for (char** e = environ; *e != nullptr; ++e) {
        const std::string entry = *e;
        const std::string name = entry.substr(0, entry.find('='));
        bool replaced = name == "DISPLAY" || name == "WAYLAND_DISPLAY";  // headless needs neither
        for (const std::string& x : extra) {
            replaced = replaced || x.substr(0, x.find('=')) == name;
        }
        if (!replaced) {
            env.push_back(entry);
        }
    }
    env.insert(env.end(), extra.begin(), extra.end());
    return env;
}

/// In the forked child: only async-signal-safe calls until execve.
[[noreturn]] void exec_child(const char* binary, char* const* argv, char* const* envp,
                             const char* out_path, const char* err_path,
                             const ChildOptions& options) {
    const int in = open("/dev/null", O_RDONLY);
    const int out = open(out_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(err_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(in, STDIN_FILENO);
    dup2(out, STDOUT_FILENO);
    dup2(err, STDERR_FILENO);
    if (options.file_size_limit) {
        const rlimit limit{*options.file_size_limit, *options.file_size_limit};
        setrlimit(RLIMIT_FSIZE, &limit);
        signal(SIGXFSZ, SIG_IGN);
    }
    execve(binary, argv, envp);
    _exit(127);
}

}  // namespace

Child::Child(const fs::path& binary, const std::vector<std::string>& args, const fs::path& log_dir,
             const ChildOptions& options)
    : log_dir_(log_dir) {
    fs::create_directories(log_dir);
    std::vector<std::string> argv_s{binary.string()};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<std::string> env = child_environment(options.extra_env);
    std::vector<char*> argv;
    std::vector<char*> envp;
    for (std::string& a : argv_s) {
        argv.push_back(a.data());
    }
    argv.push_back(nullptr);
    for (std::string& e : env) {
        envp.push_back(e.data());
    }
    envp.push_back(nullptr);
    // Everything the child needs is built before fork(): after it, only async-signal-safe calls.
    const std::string path = binary.string();
    const std::string out_path = (log_dir / "stdout.txt").string();
    const std::string err_path = (log_dir / "stderr.txt").string();
    pid_ = fork();
    if (pid_ == 0) {
        exec_child(path.c_str(), argv.data(), envp.data(), out_path.c_str(), err_path.c_str(),
                   options);
    }
}

Child::~Child() {
    if (pid_ > 0) {
        kill(pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
    }
}

void Child::send(int signal_number) const {
    if (pid_ > 0) {
        kill(pid_, signal_number);
    }
}

int Child::wait(std::chrono::seconds limit) {
    if (pid_ <= 0) {
        return -1;
    }
    const auto deadline = std::chrono::steady_clock::now() + limit;
    int status = 0;
    while (waitpid(pid_, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            return -1;  // the destructor kills it
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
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

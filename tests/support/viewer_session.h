// tests/support/viewer_session.h — the viewer tests' harness: an X session (Xvfb + jwm) per test,
// the viewer started in it, input through xdotool and screenshots of the X screen.
//
// Each test starts its own Xvfb (on a free display it picks with -displayfd), a small window
// manager (jwm, so minimise, restore and the close request behave as on a desktop) and
// `vkshade --validation`. Missing Xvfb, jwm or xdotool fail the tests: CI installs them
// (cmake/install-deps.sh). Every wait polls with a timeout. The images and their pixel tests are
// in tests/support/screen_image.h.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/screen_image.h"
#include "tests/support/test_dir.h"

extern char** environ;

namespace vkshade_viewer_test {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

inline std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Polls `done` every 50 ms until it holds or `timeout` passes.
inline bool wait_until(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
    const auto end = Clock::now() + timeout;
    while (Clock::now() < end) {
        if (done()) {
            return true;
        }
        std::this_thread::sleep_for(50ms);
    }
    return done();
}

/// A child process, killed (SIGTERM, then SIGKILL) when it goes out of scope.
class Child {
  public:
    Child() = default;
    Child(const std::vector<std::string>& args, const std::vector<std::string>& env,
          const fs::path& out, const fs::path& err, int keep_fd = -1) {
        std::vector<std::string> a = args, e = env;
        std::vector<char*> argv, envp;
        for (std::string& s : a)
            argv.push_back(s.data());
        argv.push_back(nullptr);
        for (std::string& s : e)
            envp.push_back(s.data());
        envp.push_back(nullptr);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(),
                                         O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(),
                                         O_WRONLY | O_CREAT | O_TRUNC, 0644);
        (void)keep_fd;  // inherited: spawned children keep descriptors without FD_CLOEXEC
        if (posix_spawnp(&pid_, argv[0], &actions, nullptr, argv.data(), envp.data()) != 0) {
            pid_ = -1;
        }
        posix_spawn_file_actions_destroy(&actions);
    }
    Child(Child&& o) noexcept
        : pid_(std::exchange(o.pid_, -1)), status_(o.status_), exited_(o.exited_) {}
    Child& operator=(Child&& o) noexcept {
        std::swap(pid_, o.pid_);
        std::swap(status_, o.status_);
        std::swap(exited_, o.exited_);
        return *this;
    }
    ~Child() {
        if (pid_ > 0 && running()) {
            kill(pid_, SIGTERM);
            if (!wait_until([&] { return !running(); }, 2000ms)) {
                kill(pid_, SIGKILL);
                waitpid(pid_, &status_, 0);
            }
        }
    }
    pid_t pid() const { return pid_; }
    bool running() {
        if (pid_ <= 0 || exited_) {
            return false;
        }
        if (waitpid(pid_, &status_, WNOHANG) == pid_) {
            exited_ = true;
        }
        return !exited_;
    }
    /// The exit code, or 128 + signal; -1 while running.
    int exit_code() {
        if (running()) {
            return -1;
        }
        return WIFEXITED(status_) ? WEXITSTATUS(status_) : 128 + WTERMSIG(status_);
    }

  private:
    pid_t pid_ = -1;
    int status_ = 0;
    bool exited_ = false;
};

/// This process's environment without DISPLAY or WAYLAND_DISPLAY (a headless child's).
inline std::vector<std::string> environment_without_display() {
    std::vector<std::string> env;
    for (char** e = environ; *e != nullptr; ++e) {
        const std::string entry = *e;
        if (entry.rfind("DISPLAY=", 0) != 0 && entry.rfind("WAYLAND_DISPLAY=", 0) != 0) {
            env.push_back(entry);
        }
    }
    return env;
}

/// One X session: Xvfb + jwm, and the viewer started in it.
class ViewerSession : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::path(VKSHADE_TEST_OUTPUT_DIR) / vkshade_test::test_id();
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        start_x();
    }

    /// Tests that never touch the window (the fault sweep) skip jwm: one process fewer to wait for.
    virtual bool wants_window_manager() const { return true; }

    /// Starts the test's X session: Xvfb, and jwm unless the test does without. A session that
    /// does not come up (a jwm that cannot open the display or never manages the screen) is
    /// started again, Xvfb included, up to 3 times; the test fails only if none comes up, with
    /// each attempt's state.
    void start_x() {
        std::string tries;
        for (int attempt = 1; attempt <= 3; ++attempt) {
            const std::string failed = try_x_session(attempt);
            if (failed.empty() || HasFatalFailure()) {
                return;
            }
            tries += " [attempt " + std::to_string(attempt) + ": " + failed + "]";
            wm_ = Child();    // stops it
            xvfb_ = Child();  // and then its server
        }
        FAIL() << "no X session came up" << tries;
    }

    /// One try at the X session: "" when it is up, else what went wrong.
    std::string try_x_session(int attempt) {
        const std::string n = std::to_string(attempt);
        int fds[2];
        if (pipe(fds) != 0) {
            [&] { FAIL() << "pipe: " << std::strerror(errno); }();
            return "no pipe";
        }
        // -displayfd: Xvfb picks a free display number and writes it to the pipe when ready.
        // -noreset: by default an X server resets when its last client leaves, and a client
        // connecting meanwhile fails ("could not open display"): here, jwm right after the
        // xprop below, or after the xprop polls of a session whose jwm is slow to start.
        const fs::path xvfb_err = dir_ / ("xvfb" + n + ".err");
        xvfb_ = Child({"Xvfb", "-displayfd", std::to_string(fds[1]), "-screen", "0", "1280x800x24",
                       "-nolisten", "tcp", "-noreset"},
                      base_env(), dir_ / ("xvfb" + n + ".out"), xvfb_err, fds[1]);
        close(fds[1]);
        if (xvfb_.pid() <= 0) {
            close(fds[0]);
            [] { FAIL() << "cannot start Xvfb (Debian package xvfb)"; }();
            return "no Xvfb";
        }
        std::string number;
        char c = 0;
        while (read(fds[0], &c, 1) == 1 && c != '\n') {
            number += c;
        }
        close(fds[0]);
        if (number.empty()) {
            return "Xvfb did not start: '" + read_file(xvfb_err) + "'";
        }
        display_ = ":" + number;
        const auto state = [&] {
            return "display " + display_ + ", Xvfb " +
                   (xvfb_.running() ? std::string("running")
                                    : "exited " + std::to_string(xvfb_.exit_code()));
        };
        // A client's connection, before anything relies on one.
        const auto wm_check = [&] { return sh("xprop -root _NET_SUPPORTING_WM_CHECK"); };
        if (!wait_until([&] { return !wm_check().empty(); }, 10000ms)) {
            return state() + ", no client could connect to it";
        }
        if (!wants_window_manager()) {
            return "";
        }
        // jwm owns the WM_S0 selection and sets _NET_SUPPORTING_WM_CHECK once it manages the
        // screen.
        const fs::path out = dir_ / ("jwm" + n + ".out"), err = dir_ / ("jwm" + n + ".err");
        wm_ = Child({"jwm", "-f", VKSHADE_JWMRC}, env(), out, err);
        if (wm_.pid() <= 0) {
            [] { FAIL() << "cannot start jwm (Debian package jwm)"; }();
            return "no jwm";
        }
        const auto wm_up = [&] { return wm_check().find("window id") != std::string::npos; };
        // Under ASan on 2 busy cores jwm has taken 10 s.
        if (wait_until([&] { return wm_up() || !wm_.running(); }, 20000ms) && wm_up()) {
            return "";
        }
        return state() + ", jwm " +
               (wm_.running() ? std::string("running")
                              : "exited " + std::to_string(wm_.exit_code())) +
               ", its stdout '" + read_file(out) + "', stderr '" + read_file(err) + "'";
    }

    static std::vector<std::string> base_env() { return environment_without_display(); }
    std::vector<std::string> env() const {
        auto e = base_env();
        e.push_back("DISPLAY=" + display_);
        return e;
    }

    /// Runs a shell command on the test's display and returns its stdout.
    std::string sh(const std::string& command) const {
        const std::string full = "DISPLAY=" + display_ + " " + command + " 2>/dev/null";
        FILE* p = popen(full.c_str(), "r");
        std::string out;
        if (p == nullptr) {
            return out;
        }
        std::array<char, 4096> buf{};
        size_t n = 0;
        while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) {
            out.append(buf.data(), n);
        }
        pclose(p);
        return out;
    }

    void start_viewer(const std::vector<std::string>& extra = {},
                      const std::vector<std::string>& extra_env = {}, bool wait_for_cube = true) {
        std::vector<std::string> args{VKSHADE_BINARY, "--validation", "--out",
                                      (dir_ / "shots").string()};
        args.insert(args.end(), extra.begin(), extra.end());
        auto e = env();
        e.insert(e.end(), extra_env.begin(), extra_env.end());
        e.push_back("VKSHADE_VIEWER_WIDGETS=" + (dir_ / "widgets.json").string());
        viewer_ = Child(args, e, dir_ / "viewer.out", dir_ / "viewer.err");
        ASSERT_GT(viewer_.pid(), 0);
        ASSERT_TRUE(wait_until(
            [&] {
                window_ = sh("xdotool search --name '^vkshade'");
                return !window_.empty() || !viewer_.running();
            },
            40000ms));
        ASSERT_FALSE(window_.empty()) << "no viewer window: " << read_file(dir_ / "viewer.err");
        window_ = window_.substr(0, window_.find('\n'));
        activate();
        ASSERT_TRUE(wait_until([&] { return fs::exists(dir_ / "widgets.json"); }, 40000ms));
        if (wait_for_cube) {
            // Generous: under the full suite on 2 busy cores a start has taken over 20 s.
            ASSERT_TRUE(wait_until([&] { return coral_hue(view_centre()); }, 40000ms))
                << "the cube never appeared at the centre of the 3D view";
        }
    }

    void activate() const { sh("xdotool windowactivate --sync " + window_); }
    void key(const std::string& k) const { sh("xdotool key " + k); }

    struct Geometry {
        int x = 0, y = 0, width = 0, height = 0;
    };
    /// The window's client area in root coordinates. From xwininfo: xdotool's getwindowgeometry
    /// adds a reparenting window manager's frame offset twice.
    Geometry geometry() const {
        std::istringstream out(sh("xwininfo -id " + window_));
        Geometry g;
        std::string line;
        auto value = [&](const char* key, int& v) {
            if (const auto at = line.find(key); at != std::string::npos) {
                v = std::atoi(line.c_str() + at + std::strlen(key));
            }
        };
        while (std::getline(out, line)) {
            value("Absolute upper-left X:", g.x);
            value("Absolute upper-left Y:", g.y);
            value("Width:", g.width);
            value("Height:", g.height);
        }
        return g;
    }
    std::string title() const { return sh("xdotool getwindowname " + window_); }

    /// The viewer window's pixels, from a screenshot of the whole X screen.
    Image window_image() const {
        const std::string ppm = sh("xwd -root -silent | convert xwd:- ppm:-");
        Image screen;
        std::istringstream in(ppm);
        std::string magic;
        int maxval = 0;
        // P6, then width, height and maxval, each possibly after a "#..." comment line.
        auto next_number = [&](int& v) {
            while (in >> std::ws && in.peek() == '#') {
                std::string comment;
                std::getline(in, comment);
            }
            in >> v;
        };
        in >> magic;
        next_number(screen.width);
        next_number(screen.height);
        next_number(maxval);
        in.get();
        if (magic != "P6" || screen.width <= 0) {
            return {};
        }
        screen.rgb.resize(size_t(screen.width) * size_t(screen.height) * 3);
        in.read(reinterpret_cast<char*>(screen.rgb.data()), std::streamsize(screen.rgb.size()));
        const Geometry g = geometry();
        if (g.width <= 0 || g.x + g.width > screen.width || g.y + g.height > screen.height) {
            return {};
        }
        return screen.crop(g.x, g.y, g.width, g.height);
    }
    Rgb centre() const {
        const Image img = window_image();
        return img.width > 0 ? img.at(img.width / 2, img.height / 2) : Rgb{};
    }

    /// The 3D view beside the panel (window pixels), as the viewer last laid it out.
    std::array<int, 4> view_rect() const { return widget("view"); }
    /// The 3D view's pixels; empty while the layout and the window disagree (during a resize).
    Image view_image() const {
        const Image img = window_image();
        const auto v = view_rect();
        if (img.width == 0 || v[0] < 0 || v[2] > img.width || v[3] > img.height || v[2] <= v[0]) {
            return {};
        }
        return img.crop(v[0], v[1], v[2] - v[0], v[3] - v[1]);
    }
    Rgb view_centre() const {
        const Image v = view_image();
        return v.width > 0 ? v.at(v.width / 2, v.height / 2) : Rgb{};
    }
    /// A number the viewer wrote beside the rectangles (widget_rects.h).
    double widget_value(const std::string& name) const {
        const auto doc = nlohmann::json::parse(read_file(dir_ / "widgets.json"));
        return doc.at(name).get<double>();
    }
    std::vector<std::string> clipped_widgets() const {
        const auto doc = nlohmann::json::parse(read_file(dir_ / "widgets.json"));
        return doc.at("clipped").get<std::vector<std::string>>();
    }

    /// The panel's control rectangles (window pixels) the viewer wrote for the test.
    std::array<int, 4> widget(const std::string& name) const {
        const auto doc = nlohmann::json::parse(read_file(dir_ / "widgets.json"));
        return doc.at(name).get<std::array<int, 4>>();
    }
    bool has_widget(const std::string& name) const {
        const auto doc = nlohmann::json::parse(read_file(dir_ / "widgets.json"));
        return doc.contains(name);
    }
    int panel_right() const { return widget("panel")[2] + 2; }
    /// Moves the pointer to window pixel (x, y).
    void move_to(int x, int y) const {
        const Geometry g = geometry();
        sh("xdotool mousemove " + std::to_string(g.x + x) + " " + std::to_string(g.y + y));
    }
    /// Drags the panel's right edge `dx` pixels to the right, in two steps as a hand does (ImGui
    /// starts a resize only once the button is down over the edge and the pointer moves).
    void drag_panel_edge(int dx) const {
        const auto panel = widget("panel");
        const Geometry g = geometry();
        const int x = g.x + panel[2] - 2;
        const std::string y = " " + std::to_string(g.y + (panel[1] + panel[3]) / 2);
        sh("xdotool mousemove " + std::to_string(x) + y + " sleep 0.3 mousedown 1 sleep 0.3 " +
           "mousemove " + std::to_string(x + dx / 2) + y + " sleep 0.3 mousemove " +
           std::to_string(x + dx) + y + " sleep 0.3 mouseup 1");
    }
    /// Clicks the middle of the panel control `name`.
    void click(const std::string& name) const {
        const Geometry g = geometry();
        const auto r = widget(name);
        sh("xdotool mousemove " + std::to_string(g.x + (r[0] + r[2]) / 2) + " " +
           std::to_string(g.y + (r[1] + r[3]) / 2) + " sleep 0.3 click 1");
    }

    /// Waits for the viewer to leave a frame like `before` (an input took effect and settled).
    Image wait_for_change(const Image& before, int x0) const {
        Image now;
        wait_until(
            [&] {
                now = window_image();
                return now.width == before.width &&
                       changed_fraction(now, before, x0, now.width, 8) > 0.001;
            },
            10000ms);
        std::this_thread::sleep_for(300ms);  // the settle frames after the input
        return window_image();
    }

    double cpu_seconds() const {
        std::istringstream stat(read_file("/proc/" + std::to_string(viewer_.pid()) + "/stat"));
        std::string field;
        std::vector<std::string> fields;
        while (stat >> field) {
            fields.push_back(field);
        }
        if (fields.size() < 15) {
            return -1.0;
        }
        // utime and stime (fields 14 and 15) in clock ticks.
        const double ticks = double(std::stoll(fields[13]) + std::stoll(fields[14]));
        return ticks / double(sysconf(_SC_CLK_TCK));
    }

    /// Presses Esc (or Alt+F4 through the window manager) and expects a clean exit.
    void expect_clean_exit(const std::string& close_key) {
        activate();
        key(close_key);
        ASSERT_TRUE(wait_until([&] { return !viewer_.running(); }, 15000ms))
            << "the viewer did not close on " << close_key;
        const std::string err = read_file(dir_ / "viewer.err");
        EXPECT_EQ(viewer_.exit_code(), 0) << err;
        EXPECT_EQ(err.find("validation"), std::string::npos) << err;
    }

    fs::path dir_;
    std::string display_;
    std::string window_;
    Child xvfb_;  // declared first: destroyed last
    Child wm_;
    Child viewer_;
};

}  // namespace vkshade_viewer_test

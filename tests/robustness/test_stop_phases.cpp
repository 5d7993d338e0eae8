// tests/robustness/test_stop_phases.cpp — files that are not files, and SIGINT / SIGTERM in every
// phase of a run (issue 13.2).
//
// A named pipe as --mesh, --scene or a scene's obj_path used to block in open() forever, deaf to
// Ctrl-C: it is refused at once with exit code 2. A signal while vkshade parses a model or
// tessellates a mesh (seconds without a check) ends it within a second with nothing written; a
// signal while it renders stops it cleanly after the frames in flight (tests/robustness/
// test_signals.cpp). The binary is run as a user runs it (tests/support/child_process.h).
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/child_process.h"
#include "tests/support/test_dir.h"

namespace {

namespace fs = std::filesystem;
using std::chrono::seconds;
using vkshade_test::fresh_dir;
using vkshade_test::test_dir;

fs::path make_fifo(const std::string& name) {
    const fs::path path = test_dir() / name;
    fs::remove(path);
    EXPECT_EQ(::mkfifo(path.c_str(), 0600), 0) << path;
    return path;
}

/// Runs `args` and expects the one-line refusal naming `path` as a pipe, exit code 2, at once.
void expect_pipe_refused(const std::vector<std::string>& args, const fs::path& path) {
    const fs::path out = fresh_dir("out");
    std::vector<std::string> all = args;
    all.insert(all.end(), {"--frames", "1", "--size", "32x24", "--out", out.string()});
    vkshade_test::Child child(VKSHADE_BINARY, all, test_dir() / "log");
    ASSERT_TRUE(child.started());
    // A hang would be killed here after 60 s and read as -1.
    EXPECT_EQ(child.wait(seconds(60)), 2) << child.err();
    const std::string err = child.err();
    EXPECT_NE(err.find(path.string() + ": a named pipe (FIFO), not a regular file"),
              std::string::npos)
        << err;
    EXPECT_EQ(err.find('\n'), err.size() - 1) << "one line: " << err;
    EXPECT_FALSE(fs::exists(out)) << "nothing is written";
}

TEST(FilesThatAreNotFiles, ANamedPipeAsTheMeshIsRefusedAtOnce) {
    const fs::path fifo = make_fifo("model.obj");
    expect_pipe_refused({"--mesh", fifo.string()}, fifo);
}

TEST(FilesThatAreNotFiles, ANamedPipeAsTheSceneIsRefusedAtOnce) {
    const fs::path fifo = make_fifo("scene.json");
    expect_pipe_refused({"--scene", fifo.string()}, fifo);
}

TEST(FilesThatAreNotFiles, ANamedPipeAsASceneFilesObjPathIsRefusedAtOnce) {
    const fs::path fifo = make_fifo("piped.obj");
    const fs::path scene = test_dir() / "scene.json";
    std::ofstream(scene) << R"({"mesh": {"kind": "obj", "obj_path": "piped.obj"}})";
    expect_pipe_refused({"--scene", scene.string()}, fifo);
}

TEST(FilesThatAreNotFiles, AFolderAsTheMeshIsRefusedNamingIt) {
    const fs::path folder = test_dir() / "folder.obj";
    fs::create_directories(folder);
    const auto r = vkshade_test::run_child(
        VKSHADE_BINARY, {"--frames", "1", "--mesh", folder.string(), "--out", fresh_dir("out")},
        test_dir() / "log");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(folder.string() + ": a folder, not a regular file"), std::string::npos)
        << r.err;
}

TEST(FilesThatAreNotFiles, AMeshPathThatIsNotUtf8IsRefusedNotWrittenAltered) {
    // capture.json is UTF-8: the path could only be stored altered, and a replay would open
    // another file. (Written as it is, nlohmann's dump threw and the process aborted.)
    const fs::path obj = test_dir() / "caf\xe9.obj";
    std::ofstream(obj) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    const fs::path out = fresh_dir("out");
    const auto r = vkshade_test::run_child(
        VKSHADE_BINARY, {"--frames", "1", "--mesh", obj.string(), "--out", out.string()},
        test_dir() / "log");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("caf\\xE9.obj' is not valid UTF-8"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_FALSE(fs::exists(out));
}

/// Starts `args`, sends `signal_number` after `delay`, and expects the process gone within a
/// second of it with 128 + the signal, and nothing in `out`.
void expect_stopped_within_a_second(std::vector<std::string> args, int signal_number,
                                    std::chrono::milliseconds delay) {
    const fs::path out = fresh_dir("out");
    args.insert(args.end(), {"--frames", "2", "--size", "32x24", "--quiet", "--out", out.string()});
    vkshade_test::Child child(VKSHADE_BINARY, args, test_dir() / "log");
    ASSERT_TRUE(child.started());
    std::this_thread::sleep_for(delay);
    ASSERT_FALSE(fs::exists(out)) << "still loading when signalled: the run is too short";
    const auto sent = std::chrono::steady_clock::now();
    child.send(signal_number);
    const int code = child.wait(seconds(60));
    const double waited =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
    EXPECT_EQ(code, 128 + signal_number) << child.err();
    EXPECT_LT(waited, 1.0) << "seconds from the signal to the end of the process";
    EXPECT_FALSE(fs::exists(out)) << "nothing is written by a run stopped while loading";
}

TEST(StopPhases, SigintWhileParsingAModelStopsWithinASecond) {
    // ~75 MB: several seconds of parsing, checked line by line and by tinyobjloader.
    const fs::path obj = test_dir() / "large.obj";
    if (!fs::exists(obj) || fs::file_size(obj) < (size_t{70} << 20)) {
        std::ofstream text(obj);
        for (int i = 0; i < 2000000; ++i) {
            text << "v " << i % 997 << ".25 " << i % 991 << ".5 " << i % 983 << ".75\n";
        }
        for (int i = 1; i + 2 <= 2000000; i += 1) {
            text << "f " << i << ' ' << i + 1 << ' ' << i + 2 << '\n';
        }
    }
    expect_stopped_within_a_second({"--mesh", obj.string()}, SIGINT,
                                   std::chrono::milliseconds(1500));
}

TEST(StopPhases, SigtermWhileTessellatingAHugeMeshStopsWithinASecond) {
    // 32 · 512² quads: about 40 s of tessellation, welding and normals on the 2-core machine.
    expect_stopped_within_a_second({"--mesh", "teapot", "--teapot-segments", "512"}, SIGTERM,
                                   std::chrono::milliseconds(1500));
}

}  // namespace

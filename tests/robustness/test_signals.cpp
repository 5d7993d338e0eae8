// tests/robustness/test_signals.cpp — no lost output: Ctrl-C and SIGTERM stop a capture cleanly,
// --resume continues it, and a full disk is reported with the file's name.
//
// These run the binary as a user does (tests/support/child_process.h). A capture far longer than
// the test is started, signalled once a few frames are on disk, and the folder is then checked file
// by file.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/capture_folder.h"
#include "tests/support/child_process.h"
#include "tests/support/test_dir.h"

namespace {

namespace fs = std::filesystem;
using std::chrono::seconds;
using vkshade_test::ChildOptions;
using vkshade_test::is_complete_png;
using vkshade_test::leftover_temporaries;
using vkshade_test::read_file;
using vkshade_test::read_json;
using vkshade_test::run_child;

using vkshade_test::fresh_dir;

fs::path log_dir(const std::string& name) {
    return vkshade_test::test_dir() / ("log_" + name);
}

std::string frame(int k) {
    return vkshade_test::frame_name(k);
}

// Small frames keep each one cheap; a capture this long never ends before the signal. Its frame
// names have 5 digits (frame_00002.png).
const std::vector<std::string> kLongCapture = {"--frames", "100000", "--size", "64x48", "--quiet"};
std::string long_frame(int k) {
    return vkshade_test::frame_name(k, 100000);
}

/// Starts a long capture into `out`, sends `signal_number` once frame 2 is on disk, and checks
/// what a user expects after it: the exit code, a partial capture.json that counts exactly the
/// frames on disk, every one of them complete, and no temporary file left.
void expect_clean_stop(int signal_number, int expected_exit, const char* name) {
    const fs::path out = fresh_dir("out");
    std::vector<std::string> args = kLongCapture;
    args.insert(args.end(), {"--out", out.string()});
    vkshade_test::Child child(VKSHADE_BINARY, args, log_dir("run"));
    ASSERT_TRUE(child.started());
    ASSERT_TRUE(vkshade_test::wait_for_file(out / long_frame(2), seconds(120))) << child.err();
    child.send(signal_number);
    EXPECT_EQ(child.wait(seconds(120)), expected_exit) << child.err();
    EXPECT_NE(child.err().find(std::string("stopped by ") + name), std::string::npos)
        << child.err();

    const nlohmann::json doc = read_json(out / "capture.json");
    ASSERT_TRUE(doc.is_object()) << "capture.json is missing or not JSON";
    EXPECT_EQ(doc["partial"], true);
    EXPECT_EQ(doc["stopped_by"], name);
    const int completed = doc["frames_completed"].get<int>();
    EXPECT_GE(completed, 3);
    EXPECT_LT(completed, 100000);
    // 100,000 frames stream their records to frames.jsonl (README "What a capture writes").
    EXPECT_EQ(vkshade_test::frame_records(out).size(), size_t(completed));
    for (int k = 0; k < completed; ++k) {
        EXPECT_TRUE(is_complete_png(out / long_frame(k))) << long_frame(k);
    }
    EXPECT_FALSE(fs::exists(out / long_frame(completed))) << "a frame past frames_completed";
    EXPECT_TRUE(leftover_temporaries(out).empty());
}

TEST(StopSignal, SigintFinishesTheFramesInFlightMarksCapturePartialAndExits130) {
    expect_clean_stop(SIGINT, 130, "SIGINT");
}

TEST(StopSignal, SigtermFinishesTheFramesInFlightMarksCapturePartialAndExits143) {
    expect_clean_stop(SIGTERM, 143, "SIGTERM");
}

TEST(StopSignal, SighupFinishesTheFramesInFlightMarksCapturePartialAndExits129) {
    // A closed terminal or a scheduler's hang-up stops the capture like SIGTERM.
    expect_clean_stop(SIGHUP, 129, "SIGHUP");
}

TEST(Resume, ContinuesFromTheFirstMissingFrameWithTheSameImages) {
    const fs::path out = fresh_dir("out");
    const std::vector<std::string> args = {"--frames",     "5",       "--size", "64x48",
                                           "--move-light", "--quiet", "--out",  out.string()};
    ASSERT_EQ(run_child(VKSHADE_BINARY, args, log_dir("first")).exit_code, 0);
    // As a killed run leaves it: the last frames missing (a stale temporary too).
    const std::string frame3 = read_file(out / frame(3));
    fs::remove(out / frame(3));
    fs::remove(out / frame(4));
    std::ofstream(out / "frame_0003.png.tmp-99999") << "half";

    std::vector<std::string> resume = args;
    resume.push_back("--resume");
    const auto run = run_child(VKSHADE_BINARY, resume, log_dir("resume"));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("vkshade: 2 frames"), std::string::npos) << run.out;
    // Frame k is at t = k / fps on every run, so the re-rendered frame is the same file.
    EXPECT_EQ(read_file(out / frame(3)), frame3);
    EXPECT_TRUE(is_complete_png(out / frame(4)));
    const nlohmann::json doc = read_json(out / "capture.json");
    EXPECT_EQ(doc["partial"], false);
    EXPECT_EQ(doc["resumed_from"], 3);
    EXPECT_EQ(doc["frames_completed"], 5);
    ASSERT_EQ(doc["frames"].size(), 5u);
    for (int k = 0; k < 5; ++k) {
        EXPECT_EQ(doc["frames"][size_t(k)]["frame"], k);
    }
    EXPECT_TRUE(leftover_temporaries(out).empty());
}

TEST(Resume, RefusesACaptureOfOtherSceneParametersAndChangesNothing) {
    const fs::path out = fresh_dir("out");
    const std::vector<std::string> args = {"--frames", "2",     "--size",    "64x48",
                                           "--quiet",  "--out", out.string()};
    ASSERT_EQ(run_child(VKSHADE_BINARY, args, log_dir("first")).exit_code, 0);
    fs::remove(out / frame(1));
    const std::string before = read_file(out / "capture.json");
    std::vector<std::string> other = args;
    other.insert(other.end(), {"--shininess", "8", "--resume"});
    const auto run = run_child(VKSHADE_BINARY, other, log_dir("resume"));
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("capture.json was captured with other scene parameters"),
              std::string::npos)
        << run.err;
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "one line: " << run.err;
    EXPECT_EQ(read_file(out / "capture.json"), before);
    EXPECT_FALSE(fs::exists(out / frame(1)));
}

TEST(Resume, WithoutACaptureJsonIsBadInputAndWritesNothing) {
    const fs::path out = fresh_dir("out");
    const auto run = run_child(
        VKSHADE_BINARY, {"--frames", "2", "--size", "64x48", "--out", out.string(), "--resume"},
        log_dir("resume"));
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("there is no capture to resume"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(out));
}

TEST(Resume, WithoutFramesIsBadInput) {
    const auto run = run_child(VKSHADE_BINARY, {"--resume"}, log_dir("resume"));
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("--resume: needs --frames N"), std::string::npos) << run.err;
}

// RLIMIT_FSIZE makes every write past the limit fail (EFBIG) as a full disk fails (ENOSPC), without
// root or a mounted file system. 6000 bytes hold the partial capture.json (about 1.5 KB) but not a
// 256x192 frame, so the first frames' writes fail.
TEST(FullDisk, IsReportedWithTheFileNameExit1AndLeavesNoTruncatedFrame) {
    const fs::path out = fresh_dir("out");
    ChildOptions options;
    options.file_size_limit = 6000;
    vkshade_test::Child child(
        VKSHADE_BINARY, {"--frames", "50", "--size", "256x192", "--quiet", "--out", out.string()},
        log_dir("run"), options);
    const int code = child.wait();
    const std::string err = child.err();
    EXPECT_EQ(code, 1) << err;
    // Encoder threads write frames in parallel: whichever write failed first is named.
    EXPECT_NE(err.find(out.string() + "/frame_000"), std::string::npos) << err;
    EXPECT_NE(err.find(".png: File too large"), std::string::npos) << err;
    EXPECT_EQ(err.find('\n'), err.size() - 1) << "one line: " << err;
    EXPECT_FALSE(fs::exists(out / frame(0)));
    EXPECT_TRUE(leftover_temporaries(out).empty());
    // The capture stops at the failure instead of rendering the other 49 frames for nothing.
    const nlohmann::json doc = read_json(out / "capture.json");
    EXPECT_EQ(doc["partial"], true);
}

// `ulimit -f` as a user or a scheduler sets it: SIGXFSZ keeps its default action (kill) in the
// shell, so only vkshade's own handling turns the write past the limit into an error line.
TEST(FullDisk, AFileSizeLimitIsReportedAsFileTooLargeNotKilledBySigxfsz) {
    const fs::path out = fresh_dir("out");
    const auto run =
        run_child("/bin/bash",
                  {"-c", "ulimit -f 6 && exec \"$0\" \"$@\"", VKSHADE_BINARY, "--frames", "50",
                   "--size", "256x192", "--quiet", "--out", out.string()},
                  log_dir("run"));
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_NE(run.err.find(": File too large"), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find("(Success)"), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "one line: " << run.err;
    EXPECT_TRUE(leftover_temporaries(out).empty());
    EXPECT_EQ(read_json(out / "capture.json")["partial"], true);
}

}  // namespace

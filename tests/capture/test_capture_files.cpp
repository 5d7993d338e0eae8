// tests/capture/test_capture_files.cpp — what a capture writes, as a user runs it: --format none,
// frame names past 9,999, the summary's timings, an unwritable --out, a full disk, and memory that
// does not depend on the frame count asked for.
//
// Runs the binary (tests/support/child_process.h) with the validation layer on where it renders.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/common/child_process.h"
#include "tests/support/capture_folder.h"
#include "tests/support/child_process.h"
#include "tests/support/test_dir.h"

namespace {

namespace fs = std::filesystem;
using vkshade_test::read_json;
using vkshade_test::RunOutput;

RunOutput run_vkshade(const std::vector<std::string>& args,
                      const vkshade_test::ChildOptions& options = {}) {
    vkshade_test::ChildOptions o = options;
    o.extra_env.push_back("XDG_CACHE_HOME=" + (vkshade_test::test_dir() / "cache").string());
    return vkshade_test::run_child(VKSHADE_BINARY, args, vkshade_test::test_dir() / "io", o);
}

std::vector<std::string> files_in(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) {
        names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

TEST(FormatNone, RendersAndTimesFramesButWritesOnlyCaptureJson) {
    const fs::path out = vkshade_test::fresh_dir("none");
    const RunOutput r =
        run_vkshade({"--frames", "5", "--size", "160x120", "--format", "none", "--gpu-time-every",
                     "1", "--validation", "--verbose", "--out", out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(files_in(out), std::vector<std::string>{"capture.json"});
    EXPECT_NE(r.out.find("5 frames (phong, 160x120) -> no images"), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("frame slots (command buffers, fence, timestamps) and 0 none encoder"),
              std::string::npos)
        << "no read-back buffers: " << r.err;
    const nlohmann::json doc = read_json(out / "capture.json");
    EXPECT_EQ(doc["summary"]["format"], "none");
    ASSERT_EQ(doc["frames"].size(), 5u);
    for (const auto& f : doc["frames"]) {
        EXPECT_TRUE(f["file"].is_null());
        EXPECT_GT(f["gpu_ms"].get<double>(), 0.0);
    }
    EXPECT_FALSE(doc["summary"].contains("copy_ms_median")) << "nothing was read back";
}

// The summary line and capture.json name each timing for what it is: the frame interval (wall
// time between frames handed over), the GPU time of the render pass, the submit-to-fence latency.
TEST(CaptureTimings, NameTheFrameIntervalGpuTimeAndLatencySeparately) {
    const fs::path out = vkshade_test::fresh_dir("timings");
    const RunOutput r = run_vkshade({"--frames", "12", "--size", "160x120", "--gpu-time-every", "1",
                                     "--validation", "--quiet", "--out", out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* part : {"| frame ms median ", ", p95 ", "| GPU ms median ",
                             "| latency ms median ", " frames/s"}) {
        EXPECT_NE(r.out.find(part), std::string::npos) << part << " in " << r.out;
    }
    const nlohmann::json doc = read_json(out / "capture.json");
    double interval_sum_ms = 0.0;
    for (const auto& f : doc["frames"]) {
        EXPECT_GT(f["frame_ms"].get<double>(), 0.0);
        EXPECT_GT(f["latency_ms"].get<double>(), 0.0);
        EXPECT_GT(f["gpu_ms"].get<double>(), 0.0);
        interval_sum_ms += f["frame_ms"].get<double>();
    }
    // The intervals tile the render loop, which the capture's wall clock contains.
    EXPECT_LE(interval_sum_ms, doc["summary"]["wall_s"].get<double>() * 1000.0 + 0.001);
    for (const char* key : {"frame_ms_median", "frame_ms_p95", "gpu_ms_median", "latency_ms_median",
                            "copy_ms_median", "peak_rss_mib"}) {
        EXPECT_TRUE(doc["summary"].contains(key)) << key;
    }
}

// Names are padded to the width of the last frame number: frame_00000 … frame_10000 for 10,001
// frames, so a listing sorted by name is in frame order.
TEST(FrameNames, PastFrame9999KeepSortingInFrameOrder) {
    const fs::path out = vkshade_test::fresh_dir("names");
    const RunOutput r = run_vkshade({"--frames", "10001", "--size", "1x1", "--format", "ppm",
                                     "--quiet", "--out", out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::vector<std::string> frames = files_in(out);
    std::erase_if(frames, [](const std::string& n) { return !n.ends_with(".ppm"); });
    ASSERT_EQ(frames.size(), 10001u);
    EXPECT_EQ(frames.front(), "frame_00000.ppm");
    EXPECT_EQ(frames[9999], "frame_09999.ppm");
    EXPECT_EQ(frames.back(), "frame_10000.ppm");
    const nlohmann::json doc = read_json(out / "capture.json");
    EXPECT_EQ(doc["frame_name_digits"], 5);
    EXPECT_EQ(doc["frames_file"], "frames.jsonl") << "10,001 records stream";
    EXPECT_EQ(vkshade_test::frame_records(out).size(), 10001u);
}

TEST(FrameNames, ResumeRefusesAFrameCountItsNamesAreTooNarrowFor) {
    const fs::path out = vkshade_test::fresh_dir("narrow");
    ASSERT_EQ(
        run_vkshade({"--frames", "3", "--size", "8x8", "--quiet", "--out", out.string()}).exit_code,
        0);
    const RunOutput r = run_vkshade(
        {"--frames", "10001", "--size", "8x8", "--quiet", "--out", out.string(), "--resume"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("names frames with 4 digits, too few for --frames 10001"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out / "frame_0003.png"));
}

// access(W_OK) says yes to root on read-only file systems; the capture must still refuse before
// writing anything, as bad input.
TEST(OutDir, AnUnwritableFolderIsBadInputInEveryCase) {
    for (const std::string dir : {"/sys/kernel", "/proc/self", "/proc/self/new-folder"}) {
        const RunOutput r = run_vkshade({"--frames", "1", "--size", "8x8", "--out", dir});
        EXPECT_EQ(r.exit_code, 2) << dir << ": " << r.err;
        EXPECT_NE(r.err.find("--out " + dir + ": "), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
}

// RLIMIT_FSIZE fails every write past 6000 bytes (EFBIG), as a full disk fails: the partial
// capture.json fits, no 256x192 frame does.
TEST(FullDisk, CaptureJsonSaysWhatStoppedTheCapture) {
    const fs::path out = vkshade_test::fresh_dir("full");
    vkshade_test::ChildOptions options;
    options.file_size_limit = 6000;
    const RunOutput r = run_vkshade(
        {"--frames", "50", "--size", "256x192", "--quiet", "--out", out.string()}, options);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    const nlohmann::json doc = read_json(out / "capture.json");
    ASSERT_TRUE(doc.is_object());
    EXPECT_EQ(doc["partial"], true);
    EXPECT_EQ(doc["frames_completed"], 0);
    ASSERT_TRUE(doc["stopped_by"].is_string());
    EXPECT_NE(doc["stopped_by"].get<std::string>().find(".png: File too large"), std::string::npos)
        << doc["stopped_by"];
}

/// Starts a capture of `frames` 8x8 frames without images, stops it with SIGINT once it has
/// rendered for a moment, and returns its exit and resource usage.
app::ChildExit interrupted_capture(const std::string& frames, const fs::path& out) {
    app::SpawnRequest request;
    request.binary = VKSHADE_BINARY;
    request.args = {"--frames", frames,    "--size", "8x8",       "--format",
                    "none",     "--quiet", "--out",  out.string()};
    request.env = app::child_environment({"DISPLAY", "WAYLAND_DISPLAY"}, {});
    auto child = app::ChildProcess::spawn(request);
    EXPECT_TRUE(child.has_value());
    if (!child) {
        return {};
    }
    EXPECT_TRUE(vkshade_test::wait_for_file(out / "capture.json", std::chrono::seconds(60)));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    child->signal(SIGINT);
    return child->wait(std::chrono::seconds(60));
}

// ~32 bytes per requested frame used to be allocated before the first frame (3 GB for
// 99,999,999; std::bad_alloc for 2^31 - 1). Memory may grow only with frames rendered.
TEST(FrameCount, MemoryDoesNotDependOnTheNumberOfFramesAskedFor) {
    const app::ChildExit small = interrupted_capture("1000000", vkshade_test::fresh_dir("small"));
    const app::ChildExit huge = interrupted_capture("2147483647", vkshade_test::fresh_dir("huge"));
    EXPECT_EQ(small.code, 130);
    EXPECT_EQ(huge.code, 130) << "stopped by SIGINT, not by std::bad_alloc";
    // ru_maxrss is in KiB: the two peaks differ by far less than one frame record per frame.
    EXPECT_LE(huge.usage.ru_maxrss, small.usage.ru_maxrss + 8 * 1024);
    const nlohmann::json doc = read_json(vkshade_test::test_dir() / "huge" / "capture.json");
    EXPECT_EQ(doc["stopped_by"], "SIGINT");
    EXPECT_EQ(doc["frame_name_digits"], 10);
    // The capture's own account of its peak (VmHWM) agrees.
    const nlohmann::json small_doc = read_json(vkshade_test::test_dir() / "small" / "capture.json");
    EXPECT_LE(doc["summary"]["peak_rss_mib"].get<double>(),
              small_doc["summary"]["peak_rss_mib"].get<double>() + 8.0);
}

}  // namespace

// tests/robustness/test_full_disk.cpp — a full disk (ENOSPC), made by the LD_PRELOAD library
// tests/full_disk/ (no root, no mount): a capture stops with one line naming the file and the
// error, its record never lists a frame that is not on disk, and --resume completes it to the
// uninterrupted capture once there is room again; a merge onto a full disk says ENOSPC.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/capture_folder.h"
#include "tests/support/child_process.h"
#include "tests/support/test_dir.h"

namespace {

namespace fs = std::filesystem;
using vkshade_test::frame_name;
using vkshade_test::fresh_dir;
using vkshade_test::read_file;
using vkshade_test::read_json;
using vkshade_test::RunOutput;

constexpr int kFrames = 40;

std::vector<std::string> scene(const fs::path& out) {
    return {
        "--frames",  std::to_string(kFrames), "--size", "64x48", "--move-light", "--quiet", "--out",
        out.string()};
}

RunOutput vkshade(const std::vector<std::string>& args, const std::string& name,
                  const vkshade_test::ChildOptions& options = {}) {
    return vkshade_test::run_child(VKSHADE_BINARY, args, vkshade_test::test_dir() / ("log_" + name),
                                   options);
}

/// The environment that makes `dir` a file system of `bytes` bytes. ASan (the asan preset) wants
/// its runtime first in the list of loaded libraries; the preloaded one comes before it. Leak
/// checking is off in these children: with the preloaded library first, ASan's fast unwinder
/// loses the stack of the Vulkan loader's own 128-byte leak ("<unknown module>"), which
/// tests/lsan.supp then cannot name (the slow unwinder attributes it to libvulkan.so.1, but makes
/// a capture minutes long). The same code paths run leak-checked in the other asan tests.
vkshade_test::ChildOptions full_disk(const fs::path& dir, long long bytes) {
    const char* asan = std::getenv("ASAN_OPTIONS");
    vkshade_test::ChildOptions options;
    options.extra_env = {std::string("LD_PRELOAD=") + VKSHADE_FULL_DISK_LIBRARY,
                         "VKSHADE_FULL_DISK_DIR=" + dir.string(),
                         "VKSHADE_FULL_DISK_BYTES=" + std::to_string(bytes),
                         std::string("ASAN_OPTIONS=") + (asan != nullptr ? asan : "") +
                             ":verify_asan_link_order=0:detect_leaks=0"};
    return options;
}

/// The frame numbers whose files are in `dir`.
std::set<int> frames_on_disk(const fs::path& dir) {
    std::set<int> found;
    for (int k = 0; k < kFrames; ++k) {
        if (fs::exists(dir / frame_name(k))) {
            found.insert(k);
        }
    }
    return found;
}

/// Expects `err` to be one line that names a file in `dir` and ENOSPC's message.
void expect_enospc_line(const std::string& err, const fs::path& dir) {
    EXPECT_NE(err.find(dir.string() + "/"), std::string::npos) << err;
    EXPECT_NE(err.find("No space left on device"), std::string::npos) << err;
    EXPECT_EQ(err.find("(Success)"), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << "one line: " << err;
}

// Room for the first record, the room the capture keeps for its final one (about 14 KB for 40
// frames) and a dozen 64x48 frames (under 400 bytes each): the disk fills a dozen frames in.
TEST(FullDisk, ENospcStopsTheCaptureWithARecordOfTheFramesOnDiskAndResumeCompletesIt) {
    const fs::path single = fresh_dir("single");
    ASSERT_EQ(vkshade(scene(single), "single").exit_code, 0);
    const fs::path out = fresh_dir("full");
    fs::create_directories(out);
    const RunOutput r = vkshade(scene(out), "full", full_disk(out, 24000));
    EXPECT_EQ(r.exit_code, 1) << r.err;
    expect_enospc_line(r.err, out);
    EXPECT_TRUE(vkshade_test::leftover_temporaries(out).empty());

    // Every frame on disk is whole (the single run's bytes); the record lists only such frames.
    const std::set<int> on_disk = frames_on_disk(out);
    EXPECT_LT(on_disk.size(), static_cast<size_t>(kFrames)) << "the disk never filled";
    for (const int k : on_disk) {
        EXPECT_EQ(read_file(out / frame_name(k)), read_file(single / frame_name(k))) << k;
    }
    EXPECT_FALSE(on_disk.empty()) << "the disk filled before the first frame";
    // The final record was written (the reserve gave its room back), listing exactly those
    // frames: not the frames handed to the encoders after the one that failed.
    const nlohmann::json record = read_json(out / "capture.json");
    ASSERT_TRUE(record.is_object());
    EXPECT_EQ(record["partial"], true);
    ASSERT_TRUE(record["stopped_by"].is_string()) << record.dump();
    EXPECT_NE(record["stopped_by"].get<std::string>().find("No space left on device"),
              std::string::npos);
    std::set<int> listed;
    for (const nlohmann::json& f : record["frames"]) {
        listed.insert(f["frame"].get<int>());
    }
    EXPECT_EQ(listed, on_disk);
    EXPECT_EQ(record["frames_completed"], on_disk.size());

    // Room again: --resume completes the capture to the uninterrupted one.
    std::vector<std::string> again = scene(out);
    again.push_back("--resume");
    const RunOutput resumed = vkshade(again, "resume");
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    for (int k = 0; k < kFrames; ++k) {
        ASSERT_EQ(read_file(out / frame_name(k)), read_file(single / frame_name(k))) << k;
    }
    const nlohmann::json done = read_json(out / "capture.json");
    EXPECT_EQ(done["partial"], false);
    EXPECT_EQ(done["frames_completed"], kFrames);
    EXPECT_EQ(done["frames"].size(), static_cast<size_t>(kFrames));
}

// A disk with no room even for the record a capture writes first (about 2 KB): one line naming
// it, nothing else written.
TEST(FullDisk, ENospcBeforeTheFirstFrameIsOneLineNamingTheRecord) {
    const fs::path out = fresh_dir("tiny");
    fs::create_directories(out);
    const RunOutput r = vkshade(scene(out), "tiny", full_disk(out, 1000));
    EXPECT_EQ(r.exit_code, 1) << r.err;
    expect_enospc_line(r.err, out);
    EXPECT_NE(r.err.find("capture.json"), std::string::npos) << r.err;
    EXPECT_TRUE(frames_on_disk(out).empty());
    EXPECT_FALSE(fs::exists(out / "capture.json"));
    EXPECT_TRUE(vkshade_test::leftover_temporaries(out).empty());
}

// A merge copies the frames into --out: a full --out is ENOSPC with the file's name, nothing
// half-written, and the merge is rerun once there is room.
TEST(FullDisk, AMergeOntoAFullDiskSaysNoSpaceAndIsRerun) {
    const fs::path shards = fresh_dir("shards");
    std::vector<std::string> args = scene(shards);
    args.insert(args.end(), {"--shard", "0/1"});
    ASSERT_EQ(vkshade(args, "shard").exit_code, 0);
    const fs::path merged = fresh_dir("merged");
    fs::create_directories(merged);
    const std::vector<std::string> merge{"merge", "--out", merged.string(), shards.string()};
    const RunOutput r = vkshade(merge, "merge_full", full_disk(merged, 16000));
    EXPECT_NE(r.exit_code, 0);
    expect_enospc_line(r.err, merged);
    EXPECT_FALSE(fs::exists(merged / "capture.json"));
    EXPECT_TRUE(vkshade_test::leftover_temporaries(merged).empty());
    const RunOutput again = vkshade(merge, "merge_again");
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_EQ(read_json(merged / "capture.json")["frames"].size(), static_cast<size_t>(kFrames));
}

}  // namespace

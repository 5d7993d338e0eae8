// tests/scale_out/test_one_capture.cpp — a folder holds one capture (issue 25, item 1): a capture
// into a folder holding another capture's record or frames is refused with one line naming what
// differs, unless --overwrite, which removes that capture's files and only them; the same capture
// rerun into its own folder rewrites it; a lock refuses a concurrent writer of the same record,
// and the lock of a killed run is taken over with a note.
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <fcntl.h>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/scale_out/shard_runs.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using vkshade_test::frame_name;
using vkshade_test::fresh_dir;
using vkshade_test::read_file;
using vkshade_test::read_json;
using vkshade_test::render;
using vkshade_test::RunOutput;
using vkshade_test::scene_args;
using vkshade_test::test_dir;
using vkshade_test::vkshade;

/// Runs a capture of `frames` frames (and `more` flags) into `dir`.
RunOutput capture(const fs::path& dir, int frames, const std::vector<std::string>& more = {},
                  const std::string& name = "capture") {
    std::vector<std::string> args = scene_args(frames);
    args.insert(args.end(), {"--out", dir.string()});
    args.insert(args.end(), more.begin(), more.end());
    return vkshade(args, name);
}

/// Expects `r` refused as bad input: exit 2, one line holding `needle`.
void expect_refused(const RunOutput& r, const std::string& needle) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

TEST(OneCapture, AnotherSceneIsRefusedNamingWhatDiffersAndNothingChanges) {
    const fs::path dir = fresh_dir("frames");
    ASSERT_EQ(capture(dir, 8).exit_code, 0);
    const std::string record = read_file(dir / "capture.json");
    const std::string frame = read_file(dir / frame_name(0));
    expect_refused(
        capture(dir, 8, {"--shininess", "64"}),
        "--out " + dir.string() + " holds another capture (capture.json: another scene)");
    expect_refused(capture(dir, 1), "(capture.json: --frames 8, not 1)");
    expect_refused(capture(dir, 8, {"--format", "ppm"}), "(capture.json: format png, not ppm)");
    expect_refused(capture(dir, 8, {"--view", "split"}),
                   "(capture.json: another --view, --split or --diff-scale)");
    EXPECT_EQ(read_file(dir / "capture.json"), record);
    EXPECT_EQ(read_file(dir / frame_name(0)), frame);
}

TEST(OneCapture, StaleFramesWithoutTheirRecordAreRefused) {
    const fs::path dir = fresh_dir("frames");
    ASSERT_EQ(capture(dir, 8).exit_code, 0);
    fs::remove(dir / "capture.json");
    expect_refused(capture(dir, 3), "(" + frame_name(3) + ": no frame of a capture of --frames 3)");
    expect_refused(capture(dir, 8, {"--format", "ppm"}),
                   "(" + frame_name(0) + ": png frames, this capture writes ppm)");
    fs::rename(dir / frame_name(0), dir / "frame_00000.png");
    expect_refused(capture(dir, 8),
                   "(frame_00000.png: frame names of 5 digits, this capture's have 4)");
}

TEST(OneCapture, TheSameCaptureRerunIntoItsFolderRewritesIt) {
    const fs::path dir = fresh_dir("frames");
    ASSERT_EQ(capture(dir, 4).exit_code, 0);
    const std::string frame = read_file(dir / frame_name(3));
    const RunOutput again = capture(dir, 4, {}, "again");
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_EQ(read_file(dir / frame_name(3)), frame);
    EXPECT_EQ(read_json(dir / "capture.json")["frames_completed"], 4);
}

TEST(OneCapture, OverwriteRemovesTheOtherCapturesFilesAndOnlyThem) {
    const fs::path dir = fresh_dir("frames");
    ASSERT_EQ(capture(dir, 8).exit_code, 0);
    render(scene_args(8), dir, "1/2");  // a shard record and its frames beside it
    for (const std::string name : {"notes.txt", "frame_notes.txt", "capture.json.bak"}) {
        std::ofstream(dir / name) << "mine";
    }
    fs::create_directories(dir / "frame_0009.png.d");
    const RunOutput r = capture(dir, 3, {"--overwrite", "--sphere-rings", "8", "--mesh", "sphere"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (int k = 3; k < 8; ++k) {
        EXPECT_FALSE(fs::exists(dir / frame_name(k))) << k;
    }
    EXPECT_FALSE(fs::exists(dir / "shard-1-of-2.json"));
    for (const std::string name : {"notes.txt", "frame_notes.txt", "capture.json.bak"}) {
        EXPECT_EQ(read_file(dir / name), "mine") << name;
    }
    EXPECT_TRUE(fs::is_directory(dir / "frame_0009.png.d"));
    const json doc = read_json(dir / "capture.json");
    EXPECT_EQ(doc["frames_completed"], 3);
    EXPECT_EQ(doc["scene"]["mesh"]["kind"], "sphere");
    expect_refused(capture(dir, 3, {"--overwrite", "--resume"}), "--overwrite: not with --resume");
}

TEST(OneCapture, AShardOfAnotherSceneInASharedFolderIsRefused) {
    const fs::path dir = fresh_dir("shared");
    render(scene_args(6), dir, "0/2");
    std::vector<std::string> args = scene_args(6);
    args.insert(args.end(), {"--out", dir.string(), "--shard", "1/2", "--mesh", "torus"});
    expect_refused(vkshade(args, "torus"), "(shard-0-of-2.json: another scene)");
    // Its sibling shard of the same capture shares the folder.
    render(scene_args(6), dir, "1/2");
}

TEST(CaptureLock, ASecondWriterOfTheSameRecordIsRefusedWhileOtherShardsRunBeside) {
    const fs::path dir = fresh_dir("shared");
    auto shard = [&](const std::string& which) {
        return std::vector<std::string>{"--frames", "100000",     "--size",  "8x8", "--quiet",
                                        "--out",    dir.string(), "--shard", which, "--resume"};
    };
    vkshade_test::Child first(VKSHADE_BINARY, shard("1/2"), test_dir() / "log_first");
    ASSERT_TRUE(
        vkshade_test::wait_for_file(dir / frame_name(50005, 100000), std::chrono::seconds(120)))
        << first.err();
    const std::string holder = read_file(dir / "shard-1-of-2.json.lock");  // "HOST PID\n"
    const size_t space = holder.rfind(' ');
    ASSERT_NE(space, std::string::npos) << holder;
    const RunOutput twin = vkshade(shard("1/2"), "twin");
    expect_refused(twin, "--out: " + dir.string() + " is in use: pid " +
                             holder.substr(space + 1, holder.size() - space - 2) + " on " +
                             holder.substr(0, space) + " is writing the same capture there (" +
                             (dir / "shard-1-of-2.json.lock").string() + ")");
    // Shard 0 locks its own record and runs beside shard 1.
    vkshade_test::Child other(VKSHADE_BINARY, shard("0/2"), test_dir() / "log_other");
    EXPECT_TRUE(vkshade_test::wait_for_file(dir / frame_name(5, 100000), std::chrono::seconds(120)))
        << other.err();
    for (vkshade_test::Child* c : {&first, &other}) {
        c->send(SIGTERM);
        EXPECT_EQ(c->wait(), 128 + SIGTERM) << c->err();
    }
    EXPECT_FALSE(fs::exists(dir / "shard-1-of-2.json.lock"));
    EXPECT_FALSE(fs::exists(dir / "shard-0-of-2.json.lock"));
}

TEST(CaptureLock, AMergeIntoAFolderInUseIsRefused) {
    const fs::path shards = fresh_dir("shards");
    render(scene_args(4), shards, "0/1");
    const fs::path out = fresh_dir("merged");
    fs::create_directories(out);
    const int fd = ::open((out / "capture.json.lock").c_str(), O_RDWR | O_CREAT, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
    ASSERT_EQ(::write(fd, "testhost 4242\n", 14), 14);
    const RunOutput r = vkshade({"merge", "--out", out.string(), shards.string()}, "merge");
    expect_refused(r, "merge: --out " + out.string() + " is in use: pid 4242 on testhost");
    EXPECT_FALSE(fs::exists(out / "capture.json"));
    ::close(fd);
}

TEST(CaptureLock, TheLockOfAKilledRunIsTakenOverWithANote) {
    const fs::path dir = fresh_dir("frames");
    std::vector<std::string> args{"--frames", "100000", "--size",    "8x8",
                                  "--quiet",  "--out",  dir.string()};
    vkshade_test::Child killed(VKSHADE_BINARY, args, test_dir() / "log_killed");
    ASSERT_TRUE(vkshade_test::wait_for_file(dir / frame_name(5, 100000), std::chrono::seconds(120)))
        << killed.err();
    killed.send(SIGKILL);
    EXPECT_EQ(killed.wait(), 128 + SIGKILL);
    const std::string holder = read_file(dir / "capture.json.lock");  // "HOST PID\n"
    const size_t space = holder.rfind(' ');
    ASSERT_NE(space, std::string::npos) << holder;
    // The rerun: a short capture of the same folder is another capture, so it resumes the
    // killed one and is stopped once it has taken the lock.
    args.push_back("--resume");
    vkshade_test::Child rerun(VKSHADE_BINARY, args, test_dir() / "log_rerun");
    ASSERT_TRUE(
        vkshade_test::wait_for_file(dir / frame_name(99, 100000), std::chrono::seconds(120)))
        << rerun.err();
    rerun.send(SIGINT);
    EXPECT_EQ(rerun.wait(), 128 + SIGINT);
    EXPECT_NE(rerun.err().find("vkshade: note: taking over the lock " +
                               (dir / "capture.json.lock").string() + " left by pid " +
                               holder.substr(space + 1, holder.size() - space - 2) + " on " +
                               holder.substr(0, space) + ", which is gone"),
              std::string::npos)
        << rerun.err();
    EXPECT_FALSE(fs::exists(dir / "capture.json.lock"));
}

}  // namespace

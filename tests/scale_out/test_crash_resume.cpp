// tests/scale_out/test_crash_resume.cpp — crash consistency (issue 25, item 2): a capture or a
// shard killed outright (SIGKILL: the OOM killer, a lost node, a scheduler's KillWait) at a random
// moment, then rerun with --resume, is the uninterrupted capture: the same frame files byte for
// byte and a complete record (frames_completed == N, partial false, every frame listed once).
// The moments are seeded, so a failure reruns the same way.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "tests/scale_out/shard_runs.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using vkshade_test::frame_name;
using vkshade_test::fresh_dir;
using vkshade_test::read_json;
using vkshade_test::RunOutput;
using vkshade_test::test_dir;
using vkshade_test::vkshade;

// Long enough that a kill lands mid-capture on a fast machine (lavapipe renders a 32x24 frame in
// well under a millisecond), short enough to keep each run about a second.
constexpr int kFrames = 600;
// The ten seeded kills of one small capture: a few dozen 64x48 frames, each written with an
// fdatasync, take tens of milliseconds, so a kill after one of its first three quarters lands
// mid-capture and each run takes a fraction of a second.
constexpr int kSmallFrames = 48;

std::vector<std::string> scene(const fs::path& out, const std::string& shard = "",
                               int frames = kFrames, const std::string& size = "32x24") {
    std::vector<std::string> args{
        "--frames",  std::to_string(frames), "--size", size, "--move-light", "--quiet", "--out",
        out.string()};
    if (!shard.empty()) {
        args.insert(args.end(), {"--shard", shard});
    }
    return args;
}

/// Starts `args`, waits for frame `frame`'s file in `out` and `delay` more, then kills it with
/// SIGKILL. Returns false when the run had finished first (the kill then tested nothing).
bool kill_at(const std::vector<std::string>& args, const fs::path& out, int frame,
             std::chrono::microseconds delay, const std::string& name) {
    vkshade_test::Child run(VKSHADE_BINARY, args, test_dir() / ("log_" + name));
    EXPECT_TRUE(vkshade_test::wait_for_file(out / frame_name(frame), std::chrono::seconds(120)))
        << run.err();
    std::this_thread::sleep_for(delay);
    run.send(SIGKILL);
    return run.wait() == 128 + SIGKILL;
}

/// Expects `dir` to hold the capture of `frames` frames in `single`: every frame byte for byte,
/// nothing past them, the same record but for timings and where the resumed run started.
void expect_uninterrupted(const fs::path& single, const fs::path& dir, const std::string& record,
                          int frames = kFrames) {
    EXPECT_FALSE(fs::exists(dir / frame_name(frames, frames)));
    for (int k = 0; k < frames; ++k) {
        ASSERT_EQ(vkshade_test::read_file(single / frame_name(k)),
                  vkshade_test::read_file(dir / frame_name(k)))
            << frame_name(k) << " differs";
    }
    EXPECT_TRUE(vkshade_test::leftover_temporaries(dir).empty());
    json a = vkshade_test::comparable(read_json(single / "capture.json"));
    json b = vkshade_test::comparable(read_json(dir / record));
    EXPECT_EQ(b["partial"], false);
    EXPECT_EQ(b["frames_completed"], frames);
    EXPECT_EQ(b["frames"].size(), static_cast<size_t>(frames));
    // Where the resumed run started is no part of the capture, nor are the pipelines: the record
    // lists those its last run created, which its frames decide (a 64x48 capture resumed after
    // frame 20 never draws the lamp again). Each must be one the uninterrupted run created.
    for (const json& p : b["pipelines"]) {
        EXPECT_NE(std::find(a["pipelines"].begin(), a["pipelines"].end(), p), a["pipelines"].end())
            << p << " was not created by the uninterrupted run";
    }
    EXPECT_FALSE(b["pipelines"].empty());
    for (json* doc : {&a, &b}) {
        doc->erase("resumed_from");
        doc->erase("pipelines");
    }
    EXPECT_TRUE(a == b) << json::diff(a, b).dump();
}

/// A random moment in a run: the frame whose file appears, and a few hundred microseconds more.
struct Moment {
    int frame;
    std::chrono::microseconds delay;
};
Moment random_moment(unsigned seed, int first, int last) {
    std::mt19937 random(seed);
    return {std::uniform_int_distribution<int>(first, last)(random),
            std::chrono::microseconds(std::uniform_int_distribution<int>(0, 900)(random))};
}

/// For each seed in [1, seeds]: a capture of `frames` frames (made by `make(out)`) killed at a
/// seeded moment after frame `first`, then resumed, must equal `single`. Returns how many kills
/// landed mid-capture.
int kill_and_resume_seeds(const std::function<std::vector<std::string>(const fs::path&)>& make,
                          const fs::path& single, unsigned seeds, int first, int frames) {
    int killed = 0;
    for (unsigned seed = 1; seed <= seeds; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const std::string n = std::to_string(seed);
        const fs::path dir = fresh_dir("run" + n);
        const Moment m = random_moment(seed, first, frames * 3 / 4);
        killed += kill_at(make(dir), dir, m.frame, m.delay, "run" + n) ? 1 : 0;
        std::vector<std::string> again = make(dir);
        again.push_back("--resume");
        const RunOutput r = vkshade(again, "resume" + n);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        expect_uninterrupted(single, dir, "capture.json", frames);
    }
    return killed;
}

// Ten fixed seeds, each a kill at another frame and moment of a small capture.
TEST(CrashResume, SigkillAtTenSeededMomentsThenResumeIsTheUninterruptedCapture) {
    const auto small = [](const fs::path& out) { return scene(out, "", kSmallFrames, "64x48"); };
    const fs::path single = fresh_dir("single");
    ASSERT_EQ(vkshade(small(single), "single").exit_code, 0);
    const int killed = kill_and_resume_seeds(small, single, 10, 0, kSmallFrames);
    EXPECT_GE(killed, 7) << "most runs finished before their kill: the test tested little";
}

// The same with the 600 smaller frames: kills further into a longer capture.
TEST(CrashResume, SigkillAtRandomMomentsThenResumeIsTheUninterruptedCapture) {
    const auto big = [](const fs::path& out) { return scene(out); };
    const fs::path single = fresh_dir("single");
    ASSERT_EQ(vkshade(big(single), "single").exit_code, 0);
    const int killed = kill_and_resume_seeds(big, single, 3, 1, kFrames);
    EXPECT_GE(killed, 2) << "most runs finished before their kill: the test tested little";
}

TEST(CrashResume, AKilledShardResumedMergesToTheUninterruptedCapture) {
    const fs::path single = fresh_dir("single");
    ASSERT_EQ(vkshade(scene(single), "single").exit_code, 0);
    for (unsigned seed = 7; seed <= 8; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const fs::path dir = fresh_dir("shared" + std::to_string(seed));
        ASSERT_EQ(vkshade(scene(dir, "0/2"), "shard0").exit_code, 0);
        const Moment m = random_moment(seed, kFrames / 2 + 1, kFrames * 7 / 8);
        EXPECT_TRUE(kill_at(scene(dir, "1/2"), dir, m.frame, m.delay, "shard1"));
        std::vector<std::string> again = scene(dir, "1/2");
        again.push_back("--resume");
        const RunOutput r = vkshade(again, "resume" + std::to_string(seed));
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const json record = read_json(dir / "shard-1-of-2.json");
        EXPECT_EQ(record["frames_completed"], kFrames);
        EXPECT_EQ(record["frames"].size(), static_cast<size_t>(kFrames / 2));
        const fs::path merged = fresh_dir("merged" + std::to_string(seed));
        const RunOutput m2 = vkshade({"merge", "--out", merged.string(), dir.string()}, "merge");
        ASSERT_EQ(m2.exit_code, 0) << m2.err;
        expect_uninterrupted(single, merged, "capture.json");
    }
}

TEST(CrashResume, AKilledShardThatStreamsItsRecordsIsRebuiltFromItsFramesAndLines) {
    // A block of more than 10,000 frames streams its per-frame records to
    // shard-1-of-2.frames.jsonl (README "What a capture writes"); killed late in the block.
    constexpr int kTotal = 20020;
    constexpr int kBegin = kTotal / 2;  // shard 1 of 2: frames 10010..20019
    const fs::path dir = fresh_dir("shared");
    const std::vector<std::string> args{
        "--frames", std::to_string(kTotal), "--size",  "8x8", "--quiet",
        "--out",    dir.string(),           "--shard", "1/2"};
    const Moment m = random_moment(9, kTotal - 1500, kTotal - 500);
    ASSERT_TRUE(kill_at(args, dir, m.frame, m.delay, "streaming"));
    std::vector<std::string> again = args;
    again.push_back("--resume");
    const RunOutput r = vkshade(again, "resume");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json record = read_json(dir / "shard-1-of-2.json");
    EXPECT_EQ(record["partial"], false);
    EXPECT_EQ(record["frames_completed"], kTotal);
    std::ifstream lines(dir / "shard-1-of-2.frames.jsonl");
    std::string line;
    int next = kBegin;
    while (std::getline(lines, line)) {
        const json f = json::parse(line, nullptr, false);
        ASSERT_TRUE(f.is_object()) << line;
        ASSERT_EQ(f["frame"], next) << "records out of order, missing or twice";
        EXPECT_EQ(f["file"], frame_name(next, kTotal));
        ++next;
    }
    EXPECT_EQ(next, kTotal);
    EXPECT_TRUE(vkshade_test::leftover_temporaries(dir).empty());
}

TEST(CrashResume, AnInterruptedMergeLeavesWholeFilesAndIsRerun) {
    const fs::path shards = fresh_dir("shards");
    ASSERT_EQ(vkshade(scene(shards, "0/1"), "shard").exit_code, 0);
    const fs::path merged = fresh_dir("merged");
    vkshade_test::Child merge(VKSHADE_BINARY, {"merge", "--out", merged.string(), shards.string()},
                              test_dir() / "log_merge");
    ASSERT_TRUE(vkshade_test::wait_for_file(merged / frame_name(100), std::chrono::seconds(120)))
        << merge.err();
    merge.send(SIGINT);
    // 600 frames, each written with an fsync: the merge is far from done at frame 100.
    EXPECT_EQ(merge.wait(), 128 + SIGINT) << merge.err();
    EXPECT_NE(merge.err().find("merge: stopped by SIGINT after "), std::string::npos)
        << merge.err();
    EXPECT_FALSE(fs::exists(merged / "capture.json"));
    EXPECT_TRUE(vkshade_test::leftover_temporaries(merged).empty());
    EXPECT_FALSE(fs::exists(merged / "capture.json.lock"));
    const RunOutput again =
        vkshade({"merge", "--out", merged.string(), shards.string()}, "merge_again");
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_EQ(read_json(merged / "capture.json")["frames"].size(), static_cast<size_t>(kFrames));
}

}  // namespace

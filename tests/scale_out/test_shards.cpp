// tests/scale_out/test_shards.cpp — a capture split with --shard and put back with vkshade merge
// equals a single run: the frames byte for byte, capture.json but for the device and timings.
//
// Each test renders a 10-frame 64x48 capture with a moving light (every frame differs) once whole
// and once in shards, through the binary as a user runs it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/scale_out/shard_runs.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using vkshade_test::ChildOptions;
using vkshade_test::expect_same_capture;
using vkshade_test::frame_name;
using vkshade_test::fresh_dir;
using vkshade_test::read_json;
using vkshade_test::render;
using vkshade_test::RunOutput;
using vkshade_test::scene_args;
using vkshade_test::vkshade;

constexpr int kFrames = 10;

TEST(Shard, WritesOnlyItsBlockUnderGlobalNumbersAndItsOwnRecord) {
    const fs::path out = fresh_dir("out");
    render(scene_args(kFrames), out, "1/4");  // frames 2, 3, 4
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(out)) {
        names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{frame_name(2), frame_name(3), frame_name(4),
                                               "shard-1-of-4.json"}));
    const json record = read_json(out / "shard-1-of-4.json");
    ASSERT_TRUE(record.is_object());
    EXPECT_EQ(record["shard"], (json{{"index", 1},
                                     {"count", 4},
                                     {"first_frame", 2},
                                     {"end_frame", 5},
                                     {"frames", kFrames}}));
    EXPECT_EQ(record["partial"], false);
    EXPECT_EQ(record["frames_completed"], 5);
    EXPECT_EQ(record["frames_requested"], kFrames);
    EXPECT_TRUE(record["device"].contains("name"));
    EXPECT_TRUE(record["summary"]["wall_s"].is_number());
    ASSERT_EQ(record["frames"].size(), 3u);
    for (int i = 0; i < 3; ++i) {
        const json& f = record["frames"][static_cast<size_t>(i)];
        EXPECT_EQ(f["frame"], 2 + i);
        EXPECT_EQ(f["file"], frame_name(2 + i));
        EXPECT_EQ(f["t"], double(2 + i) / 60.0);
        EXPECT_TRUE(f["frame_ms"].is_number());
    }
}

TEST(Shard, AutoIndexFromTheEnvironmentPicksTheBlock) {
    const fs::path out = fresh_dir("out");
    ChildOptions slurm;
    slurm.extra_env = {"SLURM_ARRAY_TASK_ID=7", "SLURM_ARRAY_TASK_MIN=4",
                       "SLURM_ARRAY_TASK_COUNT=4"};
    std::vector<std::string> args = scene_args(kFrames);
    args.insert(args.end(), {"--out", out.string(), "--shard", "auto/auto"});
    const RunOutput r = vkshade(args, "slurm", slurm);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(out / "shard-3-of-4.json"));
    EXPECT_TRUE(fs::exists(out / frame_name(9)));
    EXPECT_FALSE(fs::exists(out / frame_name(6)));
    ChildOptions k8s;
    k8s.extra_env = {"JOB_COMPLETION_INDEX=0"};
    args.back() = "auto/4";
    ASSERT_EQ(vkshade(args, "k8s", k8s).exit_code, 0);
    EXPECT_TRUE(fs::exists(out / "shard-0-of-4.json"));
    EXPECT_TRUE(fs::exists(out / frame_name(1)));
}

TEST(Shard, AnExplicitShardBeatsTheSchedulerAndTheInnermostSchedulerWins) {
    // Rerunning task 1 of 4 by hand as a one-task Slurm array: its variables say 0 of 1.
    const fs::path out = fresh_dir("out");
    ChildOptions rerun;
    rerun.extra_env = {"SLURM_ARRAY_TASK_ID=1", "SLURM_ARRAY_TASK_MIN=1",
                       "SLURM_ARRAY_TASK_COUNT=1", "PARALLEL_SEQ=", "JOB_COMPLETION_INDEX="};
    std::vector<std::string> args = scene_args(kFrames);
    args.insert(args.end(), {"--out", out.string(), "--shard", "1/4"});
    ASSERT_EQ(vkshade(args, "rerun", rerun).exit_code, 0);
    EXPECT_TRUE(fs::exists(out / "shard-1-of-4.json"));
    EXPECT_FALSE(fs::exists(out / "shard-0-of-1.json"));
    // GNU parallel inside a Slurm task: parallel's job number picks the block.
    ChildOptions nested;
    nested.extra_env = {"SLURM_ARRAY_TASK_ID=0", "SLURM_ARRAY_TASK_MIN=0",
                        "SLURM_ARRAY_TASK_COUNT=1", "PARALLEL_SEQ=3", "JOB_COMPLETION_INDEX="};
    args.back() = "auto/4";
    ASSERT_EQ(vkshade(args, "nested", nested).exit_code, 0);
    EXPECT_TRUE(fs::exists(out / "shard-2-of-4.json"));
}

TEST(Shard, AnAutoIndexWithNoSchedulerIsOneLineNamingTheVariablesAndWritesNothing) {
    const fs::path out = fresh_dir("out");
    std::vector<std::string> args = scene_args(kFrames);
    args.insert(args.end(), {"--out", out.string(), "--shard", "auto/auto"});
    ChildOptions no_scheduler;  // ctest itself may run under a scheduler: clear its variables
    no_scheduler.extra_env = {"SLURM_ARRAY_TASK_ID=", "SLURM_ARRAY_TASK_COUNT=",
                              "JOB_COMPLETION_INDEX=", "PARALLEL_SEQ="};
    const RunOutput r = vkshade(args, "none", no_scheduler);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("SLURM_ARRAY_TASK_COUNT"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out));
}

TEST(Shard, ResumeInASharedFolderRemovesOnlyItsOwnTemporaries) {
    const fs::path shared = fresh_dir("shared");
    render(scene_args(kFrames), shared, "0/2");
    // Leftovers of a killed shard 0 and files shard 1 may be writing at this moment.
    const std::vector<std::string> own = {frame_name(1) + ".tmp-999999",
                                          "shard-0-of-2.json.tmp-999999"};
    const std::vector<std::string> others = {frame_name(7) + ".tmp-999998",
                                             "shard-1-of-2.json.tmp-999998"};
    for (const std::string& name : own) {
        std::ofstream(shared / name) << "half";
    }
    for (const std::string& name : others) {
        std::ofstream(shared / name) << "being written";
    }
    render(scene_args(kFrames), shared, "0/2", {"--resume"});
    for (const std::string& name : own) {
        EXPECT_FALSE(fs::exists(shared / name)) << name;
    }
    for (const std::string& name : others) {
        EXPECT_TRUE(fs::exists(shared / name)) << name;
    }
}

TEST(Merge, ShardsInTheirOwnFoldersMergeToTheSingleRunByteForByte) {
    const fs::path single = fresh_dir("single");
    render(scene_args(kFrames), single);
    std::vector<std::string> merge = {"merge", "--out", fresh_dir("merged").string()};
    for (int i = 0; i < 4; ++i) {
        const fs::path dir = fresh_dir("shard" + std::to_string(i));
        render(scene_args(kFrames), dir, std::to_string(i) + "/4");
        merge.push_back(dir.string());
    }
    const RunOutput r = vkshade(merge, "merge");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("10 frames from 4 shards (10 copied)"), std::string::npos) << r.out;
    expect_same_capture(single, merge[2], kFrames);
    const json doc = read_json(fs::path(merge[2]) / "capture.json");
    EXPECT_EQ(doc["summary"]["frames"], kFrames);
    EXPECT_EQ(doc["summary"]["shards"], 4);
    EXPECT_GT(doc["summary"]["frames_per_s_per_shard"].get<double>(), 0.0);
    EXPECT_GE(doc["summary"]["wall_s_sum"].get<double>(), doc["summary"]["wall_s_max"]);
    ASSERT_EQ(doc["shards"].size(), 4u);
    EXPECT_EQ(doc["shards"][2]["first_frame"], 5);
    EXPECT_EQ(doc["shards"][2]["end_frame"], 7);
    EXPECT_TRUE(doc["shards"][2]["device"].contains("name"));
    EXPECT_TRUE(doc["shards"][2]["summary"]["wall_s"].is_number());
    // The shard folders keep their frames: merge copied them.
    EXPECT_TRUE(fs::exists(fs::path(merge[3]) / frame_name(0)));
}

TEST(Merge, ShardsSharingOneFolderMergeInPlace) {
    const fs::path single = fresh_dir("single");
    render(scene_args(kFrames), single);
    const fs::path shared = fresh_dir("shared");
    for (int i = 0; i < 3; ++i) {
        render(scene_args(kFrames), shared, std::to_string(i) + "/3");
    }
    const RunOutput r = vkshade({"merge", "--out", shared.string(), shared.string()}, "merge");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("(0 copied)"), std::string::npos) << r.out;
    expect_same_capture(single, shared, kFrames);
}

// Over 40 frames the moving light leaves the view: the last shards draw no lamp and so create
// neither its pipeline nor the depth-tested object's, and the first shards never need the object
// without the depth test. The merged record lists what the single run created, in its order.
TEST(Merge, TheMergedRecordListsEveryShardsPipelinesAsTheSingleRunDoes) {
    constexpr int kLong = 40;
    const fs::path single = fresh_dir("single");
    render(scene_args(kLong), single);
    const fs::path shared = fresh_dir("shared");
    for (int i = 0; i < 4; ++i) {
        render(scene_args(kLong), shared, std::to_string(i) + "/4");
    }
    const json first = read_json(shared / "shard-0-of-4.json")["pipelines"];
    const json last = read_json(shared / "shard-3-of-4.json")["pipelines"];
    ASSERT_NE(first, last) << "the shards no longer differ in their pipelines: pick another scene";
    const RunOutput r = vkshade({"merge", "--out", shared.string(), shared.string()}, "merge");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json want = read_json(single / "capture.json")["pipelines"];
    EXPECT_EQ(read_json(shared / "capture.json")["pipelines"], want);
    EXPECT_GT(want.size(), first.size());
    expect_same_capture(single, shared, kLong);
}

TEST(Merge, MoveTakesTheFramesOutOfTheShardFolders) {
    const fs::path single = fresh_dir("single");
    render(scene_args(kFrames), single);
    const fs::path a = fresh_dir("a"), b = fresh_dir("b"), merged = fresh_dir("merged");
    render(scene_args(kFrames), a, "0/2");
    render(scene_args(kFrames), b, "1/2");
    const RunOutput r =
        vkshade({"merge", "--move", "--out", merged.string(), a.string(), b.string()}, "merge");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("(10 moved)"), std::string::npos) << r.out;
    expect_same_capture(single, merged, kFrames);
    EXPECT_FALSE(fs::exists(a / frame_name(0)));
    EXPECT_FALSE(fs::exists(b / frame_name(9)));
    EXPECT_TRUE(fs::exists(b / "shard-1-of-2.json"));
}

TEST(Merge, AFailedShardRerunWithResumeCompletesTheCapture) {
    const fs::path single = fresh_dir("single");
    render(scene_args(kFrames), single);
    const fs::path shared = fresh_dir("shared");
    render(scene_args(kFrames), shared, "0/2");
    // Shard 1 (frames 5..9) loses its device a few frames in (the first submits upload the mesh).
    ChildOptions fault;
    fault.extra_env = {"XDG_DATA_HOME=" VKSHADE_FAULT_LAYER_HOME, "VKSHADE_FAULT_LAYER=1",
                       "VKSHADE_FAULT=vkQueueSubmit@8=VK_ERROR_DEVICE_LOST"};
    std::vector<std::string> task = scene_args(kFrames);
    task.insert(task.end(), {"--out", shared.string(), "--shard", "1/2", "--resume"});
    const RunOutput failed = vkshade(task, "failed", fault);
    ASSERT_EQ(failed.exit_code, 1) << failed.err;
    EXPECT_NE(failed.err.find("shard-1-of-2.json is marked partial"), std::string::npos)
        << failed.err;
    const int kept = read_json(shared / "shard-1-of-2.json")["frames_completed"].get<int>();
    ASSERT_GT(kept, 5);
    ASSERT_LT(kept, kFrames);
    const fs::path merged = fresh_dir("merged");
    const RunOutput refused =
        vkshade({"merge", "--out", merged.string(), shared.string()}, "refused");
    EXPECT_EQ(refused.exit_code, 2);
    EXPECT_NE(refused.err.find("half-written"), std::string::npos) << refused.err;
    EXPECT_FALSE(fs::exists(merged));
    // The scheduler reruns the same command line.
    const RunOutput rerun = vkshade(task, "rerun");
    ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
    const json record = read_json(shared / "shard-1-of-2.json");
    EXPECT_EQ(record["resumed_from"], kept);
    const RunOutput r = vkshade({"merge", "--out", merged.string(), shared.string()}, "merge");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    expect_same_capture(single, merged, kFrames);
}

}  // namespace

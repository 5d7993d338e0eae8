// tests/scale_out/test_run_record.cpp — records for clusters (issue 25, item 5): a capture's
// record names the host, the scheduler's job and task ids that are set, its start time and the
// CPUs it may use; the encoder threads follow the affinity mask (taskset, --cpus-per-task); a
// shard's summary line names the shard.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/scale_out/shard_runs.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using vkshade_test::ChildOptions;
using vkshade_test::fresh_dir;
using vkshade_test::read_json;
using vkshade_test::RunOutput;
using vkshade_test::scene_args;
using vkshade_test::test_dir;
using vkshade_test::vkshade;

TEST(RunRecord, NamesTheHostTheSchedulerIdsTheStartTimeAndTheCpus) {
    const fs::path out = fresh_dir("out");
    ChildOptions slurm;
    slurm.extra_env = {"SLURM_JOB_ID=4242", "SLURM_PROCID=0", "PARALLEL_SEQ="};
    std::vector<std::string> args = scene_args(3);
    args.insert(args.end(), {"--out", out.string()});
    const RunOutput r = vkshade(args, "run", slurm);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json run = read_json(out / "capture.json")["run"];
    char host[256] = {};
    ASSERT_EQ(::gethostname(host, sizeof(host) - 1), 0);
    EXPECT_EQ(run["host"], host);
    EXPECT_TRUE(run["pid"].is_number_integer());
    EXPECT_EQ(run["scheduler"]["SLURM_JOB_ID"], "4242");
    EXPECT_EQ(run["scheduler"]["SLURM_PROCID"], "0");
    EXPECT_FALSE(run["scheduler"].contains("PARALLEL_SEQ"));  // set but empty: not set
    const std::string started = run["started_at"].get<std::string>();
    EXPECT_EQ(started.size(), 20u) << started;  // 2026-12-24T15:04:38Z
    EXPECT_EQ(started[10], 'T');
    EXPECT_EQ(started.back(), 'Z');
    EXPECT_GE(run["usable_cpus"].get<int>(), 1);
}

TEST(RunRecord, EncoderThreadsFollowTheAffinityMask) {
    // taskset -c 0: one CPU allowed, however many the machine has.
    const fs::path out = fresh_dir("out");
    std::vector<std::string> args{"-c", "0", VKSHADE_BINARY};
    const std::vector<std::string> scene = scene_args(3);
    args.insert(args.end(), scene.begin(), scene.end());
    args.insert(args.end(), {"--out", out.string()});
    const RunOutput r = vkshade_test::run_child("/usr/bin/taskset", args, test_dir() / "log_one");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json doc = read_json(out / "capture.json");
    EXPECT_EQ(doc["run"]["usable_cpus"], 1);
    EXPECT_EQ(doc["summary"]["encoder_threads"], 1);
}

TEST(RunRecord, AShardsSummaryLineNamesTheShard) {
    const fs::path out = fresh_dir("out");
    std::vector<std::string> args = scene_args(4);
    args.insert(args.end(), {"--out", out.string(), "--shard", "1/2"});
    const RunOutput r = vkshade(args, "shard");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("vkshade: shard 1/2: 2 frames ("), std::string::npos) << r.out;
    // The merged record keeps each shard's run.
    const fs::path zero = fresh_dir("zero");
    vkshade_test::render(scene_args(4), zero, "0/2");
    const fs::path merged = fresh_dir("merged");
    ASSERT_EQ(vkshade({"merge", "--out", merged.string(), zero.string(), out.string()}, "merge")
                  .exit_code,
              0);
    const json doc = read_json(merged / "capture.json");
    EXPECT_TRUE(doc["shards"][1]["run"].contains("host"));
}

}  // namespace

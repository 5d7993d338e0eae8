// tests/unit/test_shard.cpp — `--shard I/N`: the blocks it splits work into, its `auto` values from
// Slurm, Kubernetes and GNU parallel, and a shard record's name.
#include <gtest/gtest.h>

#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "app/capture/shard.h"
#include "app/cli/options.h"
#include "app/cli/shard_option.h"

namespace {

using app::Block;
using app::Shard;

/// An environment holding exactly `vars`.
app::EnvLookup env_of(std::map<std::string, std::string> vars) {
    return [vars = std::move(vars)](const char* name) -> const char* {
        const auto it = vars.find(name);
        return it == vars.end() ? nullptr : it->second.c_str();
    };
}

Shard parse_ok(const std::string& text, const std::map<std::string, std::string>& vars = {}) {
    auto shard = app::parse_shard("--shard", text, env_of(vars));
    EXPECT_TRUE(shard.has_value()) << text << ": " << shard.error().message;
    return shard.value_or(Shard{-1, -1});
}

/// Expects `text` refused with one line, kInvalidInput, containing `needle` (the variable).
void expect_refused(const std::string& text, const std::map<std::string, std::string>& vars,
                    const std::string& needle) {
    auto shard = app::parse_shard("--shard", text, env_of(vars));
    ASSERT_FALSE(shard.has_value()) << text << " accepted as " << shard->index;
    EXPECT_EQ(shard.error().kind, engine::Error::Kind::kInvalidInput);
    EXPECT_NE(shard.error().message.find(needle), std::string::npos) << shard.error().message;
    EXPECT_NE(shard.error().message.find("--shard"), std::string::npos) << shard.error().message;
    EXPECT_EQ(shard.error().message.find('\n'), std::string::npos);
}

TEST(ShardBlocks, CoverEveryItemOnceInOrderAndDifferByAtMostOne) {
    for (int total : {1, 2, 3, 7, 10, 100, 1001}) {
        for (int count = 1; count <= std::min(total, 13); ++count) {
            int next = 0, smallest = total, largest = 0;
            for (int i = 0; i < count; ++i) {
                const Block b = app::shard_block(Shard{i, count}, total);
                EXPECT_EQ(b.begin, next) << total << " items, shard " << i << "/" << count;
                next = b.end;
                smallest = std::min(smallest, b.size());
                largest = std::max(largest, b.size());
            }
            EXPECT_EQ(next, total);
            EXPECT_LE(largest - smallest, 1);
            EXPECT_GE(smallest, 1);
        }
    }
}

TEST(ShardBlocks, AreTheIssuesFloorFormula) {
    // Block I of F frames in N is floor(I*F/N) .. floor((I+1)*F/N)-1.
    EXPECT_EQ(app::shard_block(Shard{0, 4}, 10), (Block{0, 2}));
    EXPECT_EQ(app::shard_block(Shard{1, 4}, 10), (Block{2, 5}));
    EXPECT_EQ(app::shard_block(Shard{2, 4}, 10), (Block{5, 7}));
    EXPECT_EQ(app::shard_block(Shard{3, 4}, 10), (Block{7, 10}));
    // I*F overflows int: the product is taken in 64 bits.
    EXPECT_EQ(app::shard_block(Shard{99999, 100000}, 2000000000).end, 2000000000);
}

TEST(ShardOption, TakesExplicitIndexAndCount) {
    EXPECT_EQ(parse_ok("0/1"), (Shard{0, 1}));
    EXPECT_EQ(parse_ok("3/4"), (Shard{3, 4}));
    // Explicit values win over the environment.
    EXPECT_EQ(parse_ok("1/4", {{"PARALLEL_SEQ", "3"}}), (Shard{1, 4}));
}

TEST(ShardOption, AutoIndexComesFromTheInnermostScheduler) {
    EXPECT_EQ(parse_ok("auto/4", {{"SLURM_ARRAY_TASK_ID", "12"}, {"SLURM_ARRAY_TASK_MIN", "10"}}),
              (Shard{2, 4}));
    EXPECT_EQ(parse_ok("auto/4", {{"JOB_COMPLETION_INDEX", "3"}}), (Shard{3, 4}));
    EXPECT_EQ(parse_ok("auto/4", {{"PARALLEL_SEQ", "1"}}), (Shard{0, 4}));
    EXPECT_EQ(parse_ok("AUTO/4", {{"PARALLEL_SEQ", "4"}}), (Shard{3, 4}));
    // GNU parallel inside a Slurm task or a pod: parallel's job is this process.
    EXPECT_EQ(parse_ok("auto/4", {{"SLURM_ARRAY_TASK_ID", "1"},
                                  {"SLURM_ARRAY_TASK_MIN", "0"},
                                  {"JOB_COMPLETION_INDEX", "2"},
                                  {"PARALLEL_SEQ", "4"}}),
              (Shard{3, 4}));
    EXPECT_EQ(parse_ok("auto/4", {{"JOB_COMPLETION_INDEX", "2"}, {"PARALLEL_SEQ", "4"}}),
              (Shard{3, 4}));
    // A pod's index beats a Slurm array's variables.
    EXPECT_EQ(parse_ok("auto/4", {{"SLURM_ARRAY_TASK_ID", "1"},
                                  {"SLURM_ARRAY_TASK_MIN", "0"},
                                  {"JOB_COMPLETION_INDEX", "2"}}),
              (Shard{2, 4}));
    // An explicit I/N beats every variable (rerunning one task by hand).
    EXPECT_EQ(parse_ok("1/4", {{"SLURM_ARRAY_TASK_ID", "0"},
                               {"SLURM_ARRAY_TASK_MIN", "0"},
                               {"SLURM_ARRAY_TASK_COUNT", "1"},
                               {"PARALLEL_SEQ", "3"}}),
              (Shard{1, 4}));
}

TEST(ShardOption, AutoCountComesFromSlurm) {
    EXPECT_EQ(parse_ok("auto/auto", {{"SLURM_ARRAY_TASK_ID", "3"},
                                     {"SLURM_ARRAY_TASK_MIN", "0"},
                                     {"SLURM_ARRAY_TASK_COUNT", "8"}}),
              (Shard{3, 8}));
    EXPECT_EQ(parse_ok("2/auto", {{"SLURM_ARRAY_TASK_COUNT", "3"}}), (Shard{2, 3}));
    // --array=0-6:2 runs tasks 0, 2, 4, 6: the step divides.
    EXPECT_EQ(parse_ok("auto/auto", {{"SLURM_ARRAY_TASK_ID", "4"},
                                     {"SLURM_ARRAY_TASK_MIN", "0"},
                                     {"SLURM_ARRAY_TASK_STEP", "2"},
                                     {"SLURM_ARRAY_TASK_COUNT", "4"}}),
              (Shard{2, 4}));
}

TEST(ShardOption, RefusesMissingOrInconsistentVariablesNamingThem) {
    expect_refused("auto/4", {}, "SLURM_ARRAY_TASK_ID");
    expect_refused("auto/4", {}, "PARALLEL_SEQ");
    expect_refused("auto/4", {{"SLURM_ARRAY_TASK_ID", "1"}}, "SLURM_ARRAY_TASK_MIN");
    expect_refused("auto/4", {{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_MIN", "2"}},
                   "SLURM_ARRAY_TASK_MIN");
    expect_refused("auto/4", {{"SLURM_ARRAY_TASK_ID", "x"}}, "SLURM_ARRAY_TASK_ID");
    expect_refused("auto/4", {{"SLURM_ARRAY_TASK_ID", "9"}, {"SLURM_ARRAY_TASK_MIN", "0"}},
                   "SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN = 9");
    expect_refused("auto/4",
                   {{"SLURM_ARRAY_TASK_ID", "1"},
                    {"SLURM_ARRAY_TASK_MIN", "0"},
                    {"SLURM_ARRAY_TASK_COUNT", "8"}},
                   "SLURM_ARRAY_TASK_COUNT is 8");
    expect_refused("auto/4",
                   {{"SLURM_ARRAY_TASK_ID", "3"},
                    {"SLURM_ARRAY_TASK_MIN", "0"},
                    {"SLURM_ARRAY_TASK_STEP", "2"}},
                   "SLURM_ARRAY_TASK_STEP");
    expect_refused("auto/auto", {{"JOB_COMPLETION_INDEX", "0"}}, "SLURM_ARRAY_TASK_COUNT");
    expect_refused("0/auto", {{"SLURM_ARRAY_TASK_COUNT", "0"}}, "SLURM_ARRAY_TASK_COUNT");
    expect_refused("auto/4", {{"JOB_COMPLETION_INDEX", "-1"}}, "JOB_COMPLETION_INDEX");
    expect_refused("auto/4", {{"JOB_COMPLETION_INDEX", "4"}}, "JOB_COMPLETION_INDEX = 4");
    expect_refused("auto/4", {{"PARALLEL_SEQ", "0"}}, "PARALLEL_SEQ");
    expect_refused("auto/4", {{"PARALLEL_SEQ", "5"}}, "PARALLEL_SEQ - 1 = 4");
    // N from the Slurm array and I from GNU parallel inside it are two different splits.
    expect_refused("auto/auto",
                   {{"SLURM_ARRAY_TASK_ID", "0"},
                    {"SLURM_ARRAY_TASK_MIN", "0"},
                    {"SLURM_ARRAY_TASK_COUNT", "2"},
                    {"PARALLEL_SEQ", "1"}},
                   "I comes from PARALLEL_SEQ - 1, inside the Slurm array N would come from");
}

TEST(ShardOption, RefusesMalformedText) {
    expect_refused("4/4", {}, "below N");
    expect_refused("-1/4", {}, "--shard I");
    expect_refused("0/0", {}, "--shard N");
    expect_refused("1", {}, "I/N");
    expect_refused("1/2/3", {}, "I/N");
    expect_refused("a/4", {}, "--shard I");
    expect_refused("", {}, "I/N");
}

engine::Result<app::Options> parse(std::initializer_list<const char*> args) {
    std::vector<const char*> argv = {"vkshade"};
    argv.insert(argv.end(), args.begin(), args.end());
    return app::parse_options(static_cast<int>(argv.size()), argv.data());
}

TEST(ShardOption, NeedsFramesAndNoMoreShardsThanFrames) {
    auto o = parse({"--frames", "10", "--shard", "2/4"});
    ASSERT_TRUE(o.has_value()) << o.error().message;
    EXPECT_EQ(o->shard, (Shard{2, 4}));
    EXPECT_EQ(app::capture_frames(*o), (Block{5, 7}));
    auto viewer = parse({"--shard", "0/2"});
    ASSERT_FALSE(viewer.has_value());
    EXPECT_NE(viewer.error().message.find("--frames"), std::string::npos);
    auto too_many = parse({"--frames", "3", "--shard", "0/4"});
    ASSERT_FALSE(too_many.has_value());
    EXPECT_NE(too_many.error().message.find("at most 3 shards"), std::string::npos)
        << too_many.error().message;
}

TEST(ShardRecordName, SortsInShardOrderAndReadsBack) {
    EXPECT_EQ(app::shard_record_name(Shard{2, 4}), "shard-2-of-4.json");
    EXPECT_EQ(app::shard_record_name(Shard{2, 16}), "shard-02-of-16.json");
    EXPECT_EQ(app::shard_record_name(Shard{15, 16}), "shard-15-of-16.json");
    for (const Shard s : {Shard{0, 1}, Shard{7, 12}, Shard{99, 1000}}) {
        EXPECT_EQ(app::parse_shard_record_name(app::shard_record_name(s)), s);
    }
    EXPECT_FALSE(app::parse_shard_record_name("capture.json"));
    EXPECT_FALSE(app::parse_shard_record_name("shard-4-of-4.json"));
    EXPECT_FALSE(app::parse_shard_record_name("shard-1-of-4.json.tmp-77"));
    EXPECT_FALSE(app::parse_shard_record_name("shard-x-of-4.json"));
}

TEST(ShardRecordName, ACaptureWritesCaptureJsonAndAShardItsRecord) {
    auto whole = parse({"--frames", "10", "--out", "d"});
    auto shard = parse({"--frames", "10", "--out", "d", "--shard", "1/4"});
    ASSERT_TRUE(whole && shard);
    EXPECT_EQ(app::capture_record_path(*whole), std::filesystem::path("d/capture.json"));
    EXPECT_EQ(app::capture_record_path(*shard), std::filesystem::path("d/shard-1-of-4.json"));
    // --resume in a shared folder removes only its own temporaries.
    EXPECT_TRUE(app::capture_owns_file(*shard, "frame_0004.png"));
    EXPECT_TRUE(app::capture_owns_file(*shard, "shard-1-of-4.json"));
    EXPECT_FALSE(app::capture_owns_file(*shard, "frame_0005.png"));
    EXPECT_FALSE(app::capture_owns_file(*shard, "shard-2-of-4.json"));
    EXPECT_TRUE(app::capture_owns_file(*whole, "frame_0009.png"));
}

}  // namespace

// tests/scale_out/test_merge_move.cpp — `merge --move` can be rerun after an interruption (issue
// 25, item 4): a merge killed with SIGKILL at each point of its protocol (the journal written,
// some frames moved, every frame moved, capture.json written) and then rerun completes, and its
// --out is byte for byte an uninterrupted merge's (its journal, merge-move.json, included); the
// shard folders keep their records at every moment and hold no frames at the end. The kill points
// are the merge's fault injection points (VKSHADE_TEST_MERGE_KILL_AT, app/merge/merge.cpp); a
// SIGKILL sent at a random moment is tried too.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "tests/scale_out/shard_runs.h"

namespace {

namespace fs = std::filesystem;
using vkshade_test::fresh_dir;
using vkshade_test::RunOutput;
using vkshade_test::vkshade;

constexpr int kFrames = 10;

/// Every file in `dir` (by name) and its bytes.
std::map<std::string, std::string> files_of(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
        files[e.path().filename().string()] = vkshade_test::read_file(e.path());
    }
    return files;
}

/// The names in `dir` that are frames.
std::vector<std::string> frames_in(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& [name, bytes] : files_of(dir)) {
        if (name.starts_with("frame_")) {
            names.push_back(name);
        }
    }
    return names;
}

struct Shards {
    fs::path root;
    std::vector<fs::path> dirs;      ///< the shard folders merge reads
    std::vector<fs::path> pristine;  ///< copies of them as rendered
};

/// Renders the capture in 2 shards under `root` and keeps a copy of each folder.
Shards render_shards(const fs::path& root) {
    Shards s{root, {root / "s0", root / "s1"}, {root / "copy0", root / "copy1"}};
    const std::vector<std::string> scene = vkshade_test::scene_args(kFrames);
    vkshade_test::render(scene, s.dirs[0], "0/2");
    vkshade_test::render(scene, s.dirs[1], "1/2");
    for (size_t i = 0; i < s.dirs.size(); ++i) {
        fs::copy(s.dirs[i], s.pristine[i], fs::copy_options::recursive);
    }
    return s;
}

/// Puts the shard folders back as rendered and removes --out.
void restore(const Shards& s, const fs::path& out) {
    fs::remove_all(out);
    for (size_t i = 0; i < s.dirs.size(); ++i) {
        fs::remove_all(s.dirs[i]);
        fs::copy(s.pristine[i], s.dirs[i], fs::copy_options::recursive);
    }
}

RunOutput merge_move(const Shards& s, const fs::path& out, const std::string& kill_at,
                     const std::string& name) {
    vkshade_test::ChildOptions options;
    if (!kill_at.empty()) {
        options.extra_env.push_back("VKSHADE_TEST_MERGE_KILL_AT=" + kill_at);
    }
    return vkshade(
        {"merge", "--move", "--out", out.string(), s.dirs[0].string(), s.dirs[1].string()}, name,
        options);
}

/// Expects the shard folders to hold their records and no frame.
void expect_shards_emptied(const Shards& s) {
    for (size_t i = 0; i < s.dirs.size(); ++i) {
        EXPECT_TRUE(frames_in(s.dirs[i]).empty()) << s.dirs[i];
        EXPECT_TRUE(fs::exists(s.dirs[i] / ("shard-" + std::to_string(i) + "-of-2.json")));
    }
}

TEST(MergeMove, AMergeKilledAtAnyPointIsFinishedByRerunningIt) {
    const fs::path root = fresh_dir("move");
    const Shards s = render_shards(root);
    const fs::path out = root / "merged";
    const RunOutput whole = merge_move(s, out, "", "uninterrupted");
    ASSERT_EQ(whole.exit_code, 0) << whole.err;
    const std::map<std::string, std::string> expected = files_of(out);
    ASSERT_EQ(expected.size(), static_cast<size_t>(kFrames) + 2)
        << "frames, capture.json and merge-move.json";
    expect_shards_emptied(s);
    // A rerun of the finished merge finds every frame moved and changes nothing.
    const RunOutput again = merge_move(s, out, "", "again");
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_TRUE(files_of(out) == expected);

    for (const std::string point : {"journal", "1", "4", "7", "10", "record"}) {
        SCOPED_TRACE("killed at " + point);
        restore(s, out);
        const RunOutput killed = merge_move(s, out, point, "killed_" + point);
        ASSERT_EQ(killed.exit_code, 128 + SIGKILL) << killed.err;
        EXPECT_TRUE(fs::exists(out / "merge-move.json"));
        // The records stay in the shard folders at every moment.
        EXPECT_TRUE(fs::exists(s.dirs[0] / "shard-0-of-2.json"));
        EXPECT_TRUE(fs::exists(s.dirs[1] / "shard-1-of-2.json"));
        if (point != "journal" && point != "record") {
            EXPECT_EQ(frames_in(out).size(), static_cast<size_t>(std::stoi(point)));
            EXPECT_FALSE(fs::exists(out / "capture.json"));
        }
        const RunOutput rerun = merge_move(s, out, "", "rerun_" + point);
        ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
        EXPECT_NE(rerun.out.find("(" + std::to_string(kFrames) + " moved)"), std::string::npos)
            << rerun.out;
        EXPECT_TRUE(files_of(out) == expected) << "--out differs from the uninterrupted merge's";
        expect_shards_emptied(s);
    }
}

// A merge --move killed by a signal sent from outside at some moment, then rerun: the same.
TEST(MergeMove, AMergeKilledFromOutsideIsFinishedByRerunningIt) {
    const fs::path root = fresh_dir("outside");
    const Shards s = render_shards(root);
    const fs::path out = root / "merged";
    ASSERT_EQ(merge_move(s, out, "", "uninterrupted").exit_code, 0);
    const std::map<std::string, std::string> expected = files_of(out);
    for (const int delay_us : {0, 500, 2000, 8000}) {
        SCOPED_TRACE("killed after " + std::to_string(delay_us) + " us");
        restore(s, out);
        {
            vkshade_test::Child run(
                VKSHADE_BINARY,
                {"merge", "--move", "--out", out.string(), s.dirs[0].string(), s.dirs[1].string()},
                vkshade_test::test_dir() / ("log_outside_" + std::to_string(delay_us)));
            std::this_thread::sleep_for(std::chrono::microseconds(delay_us));
            run.send(SIGKILL);
            if (run.wait() == 0) {  // it finished first: nothing was interrupted
                EXPECT_TRUE(files_of(out) == expected);
                continue;
            }
        }
        const RunOutput rerun = merge_move(s, out, "", "rerun_" + std::to_string(delay_us));
        ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
        std::string names;
        for (const auto& [name, bytes] : files_of(out)) {
            names += name + (expected.contains(name) && expected.at(name) == bytes ? " " : "* ");
        }
        EXPECT_TRUE(files_of(out) == expected) << names;
        expect_shards_emptied(s);
    }
}

// The journal of another capture's unfinished move is refused, naming it, and nothing moves.
TEST(MergeMove, AJournalOfAnotherCaptureIsRefused) {
    const fs::path root = fresh_dir("other");
    const Shards s = render_shards(root);
    const fs::path out = root / "merged";
    ASSERT_EQ(merge_move(s, out, "journal", "killed").exit_code, 128 + SIGKILL);
    // The same folders now hold another capture (another --frames): the journal is not its.
    for (const fs::path& d : s.dirs) {
        fs::remove_all(d);
    }
    const std::vector<std::string> scene = vkshade_test::scene_args(kFrames + 2);
    vkshade_test::render(scene, s.dirs[0], "0/2");
    vkshade_test::render(scene, s.dirs[1], "1/2");
    const RunOutput refused = merge_move(s, out, "", "refused");
    EXPECT_EQ(refused.exit_code, 2) << refused.err;
    EXPECT_NE(refused.err.find("merge-move.json, the journal of an unfinished merge --move"),
              std::string::npos)
        << refused.err;
    EXPECT_TRUE(frames_in(out).empty());
    EXPECT_EQ(frames_in(s.dirs[0]).size(), static_cast<size_t>((kFrames + 2) / 2));
}

}  // namespace

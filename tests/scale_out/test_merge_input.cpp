// tests/scale_out/test_merge_input.cpp — bad input to vkshade merge: every case is one line, exit
// 2, and nothing written to --out (the folder is not even created).
//
// The cases of the issue: overlapping or foreign shards, a shard of another scene or frame count,
// a half-written shard (a task killed mid-way), an unreadable folder; and the ones around them (a
// missing shard or frame, a folder with no record, a damaged record, an --out that holds a
// capture).
#include <gtest/gtest.h>
#include <unistd.h>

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
using vkshade_test::read_json;
using vkshade_test::render;
using vkshade_test::RunOutput;
using vkshade_test::scene_args;
using vkshade_test::test_dir;
using vkshade_test::vkshade;

constexpr int kFrames = 10;

/// Shards `indices` of `count` of the 10-frame capture, each in a folder of its own.
std::vector<fs::path> shards(int count, const std::vector<int>& indices,
                             const std::string& prefix = "shard") {
    std::vector<fs::path> dirs;
    for (int i : indices) {
        dirs.push_back(fresh_dir(prefix + std::to_string(i)));
        render(scene_args(kFrames), dirs.back(), std::to_string(i) + "/" + std::to_string(count));
    }
    return dirs;
}

/// Runs `vkshade merge --out <fresh> dirs...` (or `args` as given when not empty) and expects it
/// refused: exit 2, one line that contains `needle`, and --out not created.
void expect_refused(const std::vector<fs::path>& dirs, const std::string& needle,
                    std::vector<std::string> args = {}) {
    const fs::path out = fresh_dir("merged");
    if (args.empty()) {
        args = {"merge", "--out", out.string()};
        for (const fs::path& d : dirs) {
            args.push_back(d.string());
        }
    }
    const RunOutput r = vkshade(args, "merge");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.err.starts_with("vkshade: error: ")) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "merge wrote into --out";
}

void write_text(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

/// A folder that user nobody can reach whatever the test tree's parents are (a clone in a 0700
/// home, a `mktemp -d` folder): made with mkdtemp in /tmp and opened to everyone, removed after.
class ReachableByNobody {
  public:
    ReachableByNobody() {
        std::string name = (fs::temp_directory_path() / "vkshade-merge-XXXXXX").string();
        if (::mkdtemp(name.data()) != nullptr) {
            dir_ = name;
            fs::permissions(dir_, fs::perms::all);
        }
    }
    ~ReachableByNobody() {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    ReachableByNobody(const ReachableByNobody&) = delete;
    ReachableByNobody& operator=(const ReachableByNobody&) = delete;
    const fs::path& dir() const { return dir_; }

  private:
    fs::path dir_;
};

/// Runs `vkshade merge --out <dir>/out dirs...` as user nobody (setpriv, util-linux) and expects
/// it refused with one line holding `needle`, --out not created.
void expect_refused_as_nobody(const fs::path& dir, const std::vector<fs::path>& dirs,
                              const std::string& needle) {
    const fs::path out = dir / "out";
    std::vector<std::string> args{"--reuid=65534", "--regid=65534", "--clear-groups",
                                  VKSHADE_BINARY,  "merge",         "--out",
                                  out.string()};
    for (const fs::path& d : dirs) {
        args.push_back(d.string());
    }
    const RunOutput r =
        vkshade_test::run_child("/usr/bin/setpriv", args, test_dir() / "log_nobody");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out));
}

TEST(MergeInput, AnUnreadableFolderIsNamed) {
    const std::vector<fs::path> good = shards(2, {0, 1});
    expect_refused({good[0], good[1], test_dir() / "nowhere"}, "nowhere: no such folder");
    write_text(test_dir() / "a_file", "x");
    expect_refused({good[0], test_dir() / "a_file"}, "a_file is not a folder");
    if (::getuid() != 0) {
        // A folder this process may not list, and one behind a parent it may not enter.
        const fs::path locked = fresh_dir("locked");
        fs::copy(good[1], locked);
        fs::permissions(locked, fs::perms::none);
        expect_refused({good[0], locked}, "cannot read the folder");
        fs::permissions(locked, fs::perms::owner_all);
        const fs::path parent = fresh_dir("private");
        fs::create_directories(parent / "shard1");
        fs::copy(good[1], parent / "shard1");
        fs::permissions(parent, fs::perms::none);
        expect_refused(
            {good[0], parent / "shard1"},
            "cannot reach the folder " + (parent / "shard1").string() + " (Permission denied)");
        fs::permissions(parent, fs::perms::owner_all);
        return;
    }
    // Root reads every folder, so the merge runs as nobody, on copies of the shards in a folder
    // nobody can reach.
    const ReachableByNobody staging;
    ASSERT_FALSE(staging.dir().empty());
    const fs::path shard0 = staging.dir() / "shard0";
    const fs::path locked = staging.dir() / "locked";
    const fs::path parent = staging.dir() / "private";
    for (const fs::path& d : {shard0, locked, parent / "shard1"}) {
        fs::create_directories(d);
        fs::copy(d == shard0 ? good[0] : good[1], d);
        fs::permissions(d, fs::perms::all);
    }
    fs::permissions(locked, fs::perms::owner_all);  // nobody may not list it
    fs::permissions(parent, fs::perms::owner_all);  // nobody may not enter it
    expect_refused_as_nobody(staging.dir(), {shard0, locked},
                             "cannot read the folder " + locked.string());
    expect_refused_as_nobody(
        staging.dir(), {shard0, parent / "shard1"},
        "cannot reach the folder " + (parent / "shard1").string() + " (Permission denied)");
}

TEST(MergeInput, AFolderWithoutShardRecordsIsRefused) {
    const fs::path empty = fresh_dir("empty");
    fs::create_directories(empty);
    expect_refused({empty}, "holds no shard record");
    const fs::path single = fresh_dir("single");
    render(scene_args(kFrames), single);  // a whole capture is not a shard
    expect_refused({single}, "holds no shard record");
}

TEST(MergeInput, ADamagedRecordIsNamed) {
    const std::vector<fs::path> dirs = shards(2, {0, 1});
    const fs::path record = dirs[1] / "shard-1-of-2.json";
    const std::string text = vkshade_test::read_file(record);
    write_text(record, text.substr(0, text.size() / 2));  // cut short by a full disk or a copy
    expect_refused(dirs, "shard-1-of-2.json is not a shard record");
    json doc = json::parse(text);
    doc.erase("shard");
    write_text(record, doc.dump());
    expect_refused(dirs, "shard-1-of-2.json is not a shard record");
}

TEST(MergeInput, ForeignShardsOfAnotherShardCountAreRefused) {
    std::vector<fs::path> dirs = shards(2, {0});
    dirs.push_back(shards(3, {1}, "other")[0]);
    expect_refused(dirs, "not shards of one capture");
}

TEST(MergeInput, AShardOfAnotherSceneIsRefused) {
    std::vector<fs::path> dirs = shards(2, {0});
    dirs.push_back(fresh_dir("other_scene"));
    std::vector<std::string> scene = scene_args(kFrames);
    scene.insert(scene.end(), {"--shininess", "64"});
    render(scene, dirs.back(), "1/2");
    expect_refused(dirs, "another scene");
}

TEST(MergeInput, AShardOfAnotherFrameCountIsRefused) {
    std::vector<fs::path> dirs = shards(2, {0});
    dirs.push_back(fresh_dir("other_count"));
    render(scene_args(12), dirs.back(), "1/2");
    expect_refused(dirs, "--frames 12");
}

TEST(MergeInput, OverlappingShardsAreRefused) {
    std::vector<fs::path> dirs = shards(4, {0, 1, 2, 3});
    dirs.push_back(shards(4, {2}, "again")[0]);
    expect_refused(dirs, "shard 2/4 is in both");
    // A record whose frames are not its block (edited, or from another tool) overlaps another.
    dirs.pop_back();
    const fs::path record = dirs[1] / "shard-1-of-4.json";
    json doc = read_json(record);
    doc["shard"]["end_frame"] = 6;
    write_text(record, doc.dump());
    expect_refused(dirs, "covers frames 2..5, but shard 1/4 of 10 frames is frames 2..4");
}

TEST(MergeInput, AMissingShardIsNamedWithItsFrames) {
    expect_refused(shards(4, {0, 1, 3}), "shard 2 (frames 5..6) of 4 missing");
}

TEST(MergeInput, AMissingFrameIsNamed) {
    const std::vector<fs::path> dirs = shards(2, {0, 1});
    fs::remove(dirs[0] / frame_name(3));
    expect_refused(dirs, "1 frame is missing: " + (dirs[0] / frame_name(3)).string());
}

TEST(MergeInput, AShardWhoseTaskWasKilledMidwayIsHalfWritten) {
    // Shard 1 of a capture far longer than the test, killed outright once it has frames on disk:
    // its record is the one written before its first frame, marked partial.
    const fs::path dir = fresh_dir("killed");
    std::vector<std::string> args = scene_args(100000);
    args.insert(args.end(), {"--out", dir.string(), "--shard", "1/2"});
    vkshade_test::Child task(VKSHADE_BINARY, args, test_dir() / "log_task");
    ASSERT_TRUE(vkshade_test::wait_for_file(dir / frame_name(50002), std::chrono::seconds(120)))
        << task.err();
    task.send(SIGKILL);
    EXPECT_EQ(task.wait(), 128 + SIGKILL);
    EXPECT_EQ(read_json(dir / "shard-1-of-2.json")["partial"], true);
    expect_refused({dir}, "shard-1-of-2.json is half-written");
}

TEST(MergeInput, AnOutFolderHoldingACaptureIsLeftAlone) {
    const std::vector<fs::path> dirs = shards(2, {0, 1});
    const fs::path out = fresh_dir("taken");
    render(scene_args(3), out);
    const std::string before = vkshade_test::read_file(out / "capture.json");
    const RunOutput r =
        vkshade({"merge", "--out", out.string(), dirs[0].string(), dirs[1].string()}, "merge");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("already holds a capture"), std::string::npos) << r.err;
    EXPECT_EQ(vkshade_test::read_file(out / "capture.json"), before);
    EXPECT_FALSE(fs::exists(out / frame_name(5)));
}

TEST(MergeInput, BadFlagsAreOneLine) {
    const fs::path out = fresh_dir("merged");
    expect_refused({}, "--out", {"merge", "somewhere"});
    expect_refused({}, "SHARD_DIR", {"merge", "--out", out.string()});
    expect_refused({}, "--bogus", {"merge", "--bogus", "--out", out.string(), "x"});
}

}  // namespace

// tests/scale_out/test_hostile_folders.cpp — shard and capture folders that lie (issue 25, item 7):
// `vkshade merge` and --resume trust nothing in a folder. File names come from frame numbers, never
// from a record's strings; a symbolic link is an error naming it, never followed; every frame is
// checked before it is counted or copied; records are cross-checked against the frames both ways;
// a corrupted frame is redone by --resume. Each folder here is made by hand from a real shard.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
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

constexpr int kFrames = 6;

void write_text(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

/// Both shards of the 6-frame capture in one shared folder (frames 0..2 and 3..5).
fs::path shared_shards(const std::string& name = "shared") {
    const fs::path dir = fresh_dir(name);
    render(scene_args(kFrames), dir, "0/2");
    render(scene_args(kFrames), dir, "1/2");
    return dir;
}

/// Expects `vkshade merge --out <fresh> dir` refused: exit 2, one line containing `needle`, --out
/// not created.
void expect_merge_refused(const fs::path& dir, const std::string& needle) {
    const fs::path out = fresh_dir("merged");
    const RunOutput r = vkshade({"merge", "--out", out.string(), dir.string()}, "merge");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.err.starts_with("vkshade: error: merge: ")) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "merge wrote into --out";
}

/// Edits the record of shard `index` of 2 in `dir` with `edit`.
template <typename Edit>
void edit_record(const fs::path& dir, int index, Edit edit) {
    const fs::path path = dir / ("shard-" + std::to_string(index) + "-of-2.json");
    json doc = read_json(path);
    ASSERT_TRUE(doc.is_object()) << path;
    edit(doc);
    write_text(path, doc.dump(2));
}

TEST(HostileMerge, ARecordNamingAFileOutsideTheFolderIsRefused) {
    for (const std::string name : {"../victim.png", "/etc/passwd", "frame_0001.png"}) {
        const fs::path dir = shared_shards();
        edit_record(dir, 0, [&](json& doc) { doc["frames"][2]["file"] = name; });
        expect_merge_refused(dir, "names frame 2's file \"" + name + "\", not frame_0002.png");
    }
}

TEST(HostileMerge, ASymlinkedFrameIsAnErrorNamingItAndIsNotFollowed) {
    const fs::path dir = shared_shards();
    const fs::path target = test_dir() / "secret.png";
    fs::copy_file(dir / frame_name(4), target, fs::copy_options::overwrite_existing);
    fs::remove(dir / frame_name(4));
    fs::create_symlink(target, dir / frame_name(4));
    expect_merge_refused(dir, (dir / frame_name(4)).string() + " is a symbolic link");
    // Not followed to a file outside the folder either.
    fs::remove(dir / frame_name(4));
    fs::create_symlink("/etc/passwd", dir / frame_name(4));
    expect_merge_refused(dir, (dir / frame_name(4)).string() + " is a symbolic link");
}

TEST(HostileMerge, ASymlinkedRecordIsRefused) {
    const fs::path dir = shared_shards();
    const fs::path elsewhere = test_dir() / "record.json";
    fs::rename(dir / "shard-1-of-2.json", elsewhere);
    fs::create_symlink(elsewhere, dir / "shard-1-of-2.json");
    expect_merge_refused(dir, "shard-1-of-2.json is a symbolic link");
}

TEST(HostileMerge, DamagedFramesAreNamedAndNotCopied) {
    const fs::path dir = shared_shards();
    const std::string good = read_file(dir / frame_name(1));
    ASSERT_GT(good.size(), 100u);
    std::mt19937 random(25);
    std::string noise(good.size(), '\0');
    for (char& c : noise) {
        c = static_cast<char>(random() & 0xff);
    }
    std::string flipped = good;
    flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 0x40);
    const std::vector<std::pair<std::string, std::string>> cases{
        {noise, "not a PNG"},
        {good.substr(0, good.size() / 2), "truncated"},
        {flipped, "bad CRC in chunk IDAT"},
        {good + "extra", "bytes after its IEND chunk"},
        {"", "empty (0 bytes)"}};
    for (const auto& [bytes, why] : cases) {
        write_text(dir / frame_name(1), bytes);
        expect_merge_refused(dir,
                             "1 frame is damaged: " + (dir / frame_name(1)).string() + " (" + why);
    }
    // A whole PNG of another size is not a frame of this capture.
    const fs::path other = fresh_dir("other_size");
    render({"--frames", "1", "--size", "32x24", "--quiet"}, other);
    fs::copy_file(other / frame_name(0), dir / frame_name(1), fs::copy_options::overwrite_existing);
    expect_merge_refused(dir, "it is 32x24, the capture 64x48");
}

TEST(HostileMerge, AWrongSizedPpmIsDamaged) {
    const fs::path dir = fresh_dir("ppm");
    render(scene_args(kFrames), dir, "0/2", {"--format", "ppm"});
    render(scene_args(kFrames), dir, "1/2", {"--format", "ppm"});
    const fs::path frame = dir / "frame_0003.ppm";
    const std::string good = read_file(frame);
    write_text(frame, good.substr(0, good.size() - 3));
    expect_merge_refused(dir, "frame_0003.ppm (truncated (");
    write_text(frame, "P6\n64 47\n255\n" + good.substr(13));
    expect_merge_refused(dir, "frame_0003.ppm (not a 64x48 PPM (header))");
}

TEST(HostileMerge, RecordsAreCrossCheckedWithTheFramesBothWays) {
    const fs::path dir = shared_shards();
    // A record that lists no frames: its frames on disk are in no record.
    edit_record(dir, 1, [](json& doc) { doc["frames"] = json::array(); });
    expect_merge_refused(dir, "shard-1-of-2.json lists 0 frame records for its 3 frames");
    // Two records naming one file for two frames.
    const fs::path again = shared_shards("again");
    edit_record(again, 0, [](json& doc) { doc["frames"][1]["file"] = doc["frames"][0]["file"]; });
    expect_merge_refused(again, "names frame 1's file \"frame_0000.png\", not frame_0001.png");
    // Two records for one frame.
    const fs::path twice = shared_shards("twice");
    edit_record(twice, 0, [](json& doc) { doc["frames"][1]["frame"] = 0; });
    expect_merge_refused(twice, "lists a frame record outside its frames 0..2 or twice");
}

TEST(HostileMerge, AFramesFileNamedByARecordIsNeverOpened) {
    const fs::path dir = shared_shards();
    edit_record(dir, 0, [](json& doc) { doc["frames_file"] = "/etc/passwd"; });
    expect_merge_refused(dir,
                         "names \"/etc/passwd\" as its frames_file, not "
                         "shard-0-of-2.frames.jsonl");
}

TEST(HostileMerge, AnOutItCannotCreateIsBadInput) {
    const fs::path dir = shared_shards();
    write_text(test_dir() / "a_file", "x");
    const fs::path out = test_dir() / "a_file" / "merged";
    const RunOutput r = vkshade({"merge", "--out", out.string(), dir.string()}, "merge");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("--out " + out.string() + ": cannot create the folder"), std::string::npos)
        << r.err;
}

TEST(HostileMerge, TheMergedRecordNamesFramesByNumberOnly) {
    const fs::path dir = shared_shards();
    const fs::path out = fresh_dir("merged");
    const RunOutput r = vkshade({"merge", "--out", out.string(), dir.string()}, "merge");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json doc = read_json(out / "capture.json");
    ASSERT_EQ(doc["frames"].size(), static_cast<size_t>(kFrames));
    for (int k = 0; k < kFrames; ++k) {
        EXPECT_EQ(doc["frames"][static_cast<size_t>(k)]["file"], frame_name(k));
        EXPECT_FALSE(fs::is_symlink(out / frame_name(k)));
    }
}

/// A whole 6-frame capture in `dir`, and a copy of its frames' bytes.
std::vector<std::string> whole_capture(const fs::path& dir) {
    render(scene_args(kFrames), dir);
    std::vector<std::string> frames;
    for (int k = 0; k < kFrames; ++k) {
        frames.push_back(read_file(dir / frame_name(k)));
    }
    return frames;
}

RunOutput resume(const fs::path& dir, const std::string& name = "resume") {
    std::vector<std::string> args = scene_args(kFrames);
    args.insert(args.end(), {"--out", dir.string(), "--resume"});
    return vkshade(args, name);
}

TEST(HostileResume, DamagedFramesAnywhereAreRedoneByteForByte) {
    const fs::path dir = fresh_dir("capture");
    const std::vector<std::string> frames = whole_capture(dir);
    std::string flipped = frames[2];
    flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x01);
    write_text(dir / frame_name(2), flipped);  // corrupted in the middle of the folder
    write_text(dir / frame_name(4), "");       // zero-length: a crash mid-write
    const RunOutput r = resume(dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (int k = 0; k < kFrames; ++k) {
        EXPECT_EQ(read_file(dir / frame_name(k)), frames[static_cast<size_t>(k)]) << k;
    }
    const json doc = read_json(dir / "capture.json");
    EXPECT_EQ(doc["resumed_from"], 2);
    EXPECT_EQ(doc["frames_completed"], kFrames);
    EXPECT_EQ(doc["partial"], false);
    ASSERT_EQ(doc["frames"].size(), static_cast<size_t>(kFrames));
}

TEST(HostileResume, ASymlinkedFrameIsAnErrorNamingIt) {
    const fs::path dir = fresh_dir("capture");
    whole_capture(dir);
    const fs::path target = test_dir() / "target.png";
    write_text(target, "not to be touched");
    fs::remove(dir / frame_name(3));
    fs::create_symlink(target, dir / frame_name(3));
    const std::string before = read_file(dir / "capture.json");
    const RunOutput r = resume(dir);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("--resume: " + (dir / frame_name(3)).string() + " is a symbolic link"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(read_file(target), "not to be touched");
    EXPECT_EQ(read_file(dir / "capture.json"), before);
}

TEST(HostileResume, TheRecordIsRebuiltFromTheFramesOnDisk) {
    // A run killed after its last frame but before its final record: the record lists frames 0
    // and 1 only, one of them under a hostile name; the frames on disk are all whole.
    const fs::path dir = fresh_dir("capture");
    const std::vector<std::string> frames = whole_capture(dir);
    json doc = read_json(dir / "capture.json");
    doc["frames"] = json::array({doc["frames"][0], doc["frames"][1]});
    doc["frames"][1]["file"] = "../victim.png";
    doc["partial"] = true;
    doc["frames_completed"] = 2;
    write_text(dir / "capture.json", doc.dump(2));
    const RunOutput r = resume(dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json rebuilt = read_json(dir / "capture.json");
    EXPECT_EQ(rebuilt["partial"], false);
    EXPECT_EQ(rebuilt["frames_completed"], kFrames);
    ASSERT_EQ(rebuilt["frames"].size(), static_cast<size_t>(kFrames));
    for (int k = 0; k < kFrames; ++k) {
        const json& f = rebuilt["frames"][static_cast<size_t>(k)];
        EXPECT_EQ(f["frame"], k);
        EXPECT_EQ(f["file"], frame_name(k));
        EXPECT_EQ(read_file(dir / frame_name(k)), frames[static_cast<size_t>(k)]) << k;
    }
    // Frame 0 keeps its recorded timings; frames 2.. were never recorded: their timings are null.
    EXPECT_TRUE(rebuilt["frames"][0]["frame_ms"].is_number());
    EXPECT_TRUE(rebuilt["frames"][3]["frame_ms"].is_null());
}

TEST(HostileResume, ANoOpResumeOfAFinishedCaptureOrShardChangesNothing) {
    const fs::path dir = fresh_dir("capture");
    whole_capture(dir);
    const std::string before = read_file(dir / "capture.json");
    const RunOutput r = resume(dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("nothing to resume"), std::string::npos) << r.out;
    EXPECT_EQ(read_file(dir / "capture.json"), before);
    const fs::path shard = fresh_dir("shard");
    render(scene_args(kFrames), shard, "0/2");
    render(scene_args(kFrames), shard, "1/2");
    const std::string record = read_file(shard / "shard-1-of-2.json");
    std::vector<std::string> args = scene_args(kFrames);
    args.insert(args.end(), {"--out", shard.string(), "--shard", "1/2", "--resume"});
    const RunOutput again = vkshade(args, "resume_shard");
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_TRUE(again.out.starts_with("vkshade: shard 1/2: ")) << again.out;
    EXPECT_NE(again.out.find("nothing to resume"), std::string::npos) << again.out;
    EXPECT_EQ(read_file(shard / "shard-1-of-2.json"), record);
    // Its timings stay: the merged rate is the shards' (issue 25: it read 0.0).
    const RunOutput merged = vkshade({"merge", "--out", shard.string(), shard.string()}, "merge");
    ASSERT_EQ(merged.exit_code, 0) << merged.err;
    const json summary = read_json(shard / "capture.json")["summary"];
    EXPECT_GT(summary["frames_per_s_per_shard"].get<double>(), 0.0);
    EXPECT_EQ(read_json(shard / "capture.json")["shards"][1]["summary"],
              json::parse(record)["summary"]);
}

}  // namespace

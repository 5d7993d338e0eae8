// tests/scale_out/test_content_identity.cpp — identity by content (issue 25, item 3): a record
// holds the SHA-256 of each mesh and material file the scene read ("inputs"); merge, a shard
// beside its siblings and --resume compare those, not paths. Shards from different devices merge
// with one warning line and are counted per device in the merged summary.
#include <gtest/gtest.h>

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
using vkshade_test::RunOutput;
using vkshade_test::test_dir;
using vkshade_test::vkshade;

// A tetrahedron with one material from a library beside it. Their SHA-256 (sha256sum) are
// kObjHash and kMtlHash.
constexpr const char* kObj =
    "mtllib tetra.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nusemtl red\n"
    "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
constexpr const char* kMtl = "newmtl red\nKd 0.8 0.1 0.1\n";
constexpr const char* kObjHash = "76a95e787c6a466e0fb902be7803a5ebb56c7ba3c273a58e0b2a9b978304f13a";
constexpr const char* kMtlHash = "abd1efe593932535652ed50bf715384800bfab1a9df606aae871ab5b121af2d4";

void write_text(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

/// Stages the model (OBJ and MTL) in `dir`; returns the OBJ's path.
fs::path stage_model(const fs::path& dir, const std::string& obj = kObj,
                     const std::string& mtl = kMtl) {
    write_text(dir / "tetra.obj", obj);
    write_text(dir / "tetra.mtl", mtl);
    return dir / "tetra.obj";
}

std::vector<std::string> scene(const fs::path& obj) {
    std::vector<std::string> args = vkshade_test::scene_args(6);
    args.insert(args.end(), {"--mesh", obj.string()});
    return args;
}

/// Renders shard `shard` of the model at `obj` into `out`; returns the run.
RunOutput render_shard(const fs::path& obj, const fs::path& out, const std::string& shard,
                       const std::vector<std::string>& more = {}) {
    std::vector<std::string> args = scene(obj);
    args.insert(args.end(), {"--out", out.string(), "--shard", shard});
    args.insert(args.end(), more.begin(), more.end());
    return vkshade(args, "render_" + out.filename().string());
}

RunOutput merge(const fs::path& out, const std::vector<fs::path>& dirs) {
    std::vector<std::string> args{"merge", "--out", out.string()};
    for (const fs::path& d : dirs) {
        args.push_back(d.string());
    }
    return vkshade(args, "merge_" + out.filename().string());
}

/// The number of lines in `text`.
size_t lines(const std::string& text) {
    return static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(ContentIdentity, RecordHoldsEachFilesHashAndAPathRelativeToTheCapture) {
    const fs::path out = fresh_dir("capture");
    const fs::path obj = stage_model(out / "model");  // under --out: recorded relative to it
    const RunOutput r = vkshade(
        [&] {
            std::vector<std::string> a = scene(obj);
            a.insert(a.end(), {"--out", out.string()});
            return a;
        }(),
        "render");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json inputs = read_json(out / "capture.json")["inputs"];
    ASSERT_EQ(inputs.size(), 2u) << inputs.dump();
    EXPECT_EQ(inputs[0], json({{"role", "obj"},
                               {"file", "model/tetra.obj"},
                               {"bytes", std::string(kObj).size()},
                               {"sha256", kObjHash}}));
    EXPECT_EQ(inputs[1], json({{"role", "mtl"},
                               {"file", "model/tetra.mtl"},
                               {"bytes", std::string(kMtl).size()},
                               {"sha256", kMtlHash}}));
}

TEST(ContentIdentity, OneObjStagedAtTwoPathsMerges) {
    const fs::path root = fresh_dir("staged");
    const fs::path a = stage_model(root / "scratch-a");
    const fs::path b = stage_model(root / "scratch-b");
    ASSERT_EQ(render_shard(a, root / "s0", "0/2").exit_code, 0);
    ASSERT_EQ(render_shard(b, root / "s1", "1/2").exit_code, 0);
    const RunOutput m = merge(root / "all", {root / "s0", root / "s1"});
    ASSERT_EQ(m.exit_code, 0) << m.err;
    const json merged = read_json(root / "all" / "capture.json");
    EXPECT_EQ(merged["inputs"][0]["sha256"], kObjHash);
    EXPECT_EQ(merged["frames"].size(), 6u);
}

TEST(ContentIdentity, ADifferentObjAtTheSamePathIsRefusedNamingIt) {
    const fs::path root = fresh_dir("changed");
    const fs::path obj = stage_model(root / "scratch");
    ASSERT_EQ(render_shard(obj, root / "s0", "0/2").exit_code, 0);
    std::string moved = kObj;
    moved.replace(moved.find("v 1 0 0"), 7, "v 2 0 0");  // one vertex moved: another mesh
    stage_model(root / "scratch", moved);
    ASSERT_EQ(render_shard(obj, root / "s1", "1/2").exit_code, 0);
    const RunOutput m = merge(root / "all", {root / "s0", root / "s1"});
    EXPECT_EQ(m.exit_code, 2) << m.err;
    EXPECT_EQ(lines(m.err), 1u) << m.err;
    EXPECT_NE(m.err.find("OBJ file"), std::string::npos) << m.err;
    EXPECT_NE(m.err.find("tetra.obj has other content"), std::string::npos) << m.err;
    EXPECT_FALSE(fs::exists(root / "all"));
}

TEST(ContentIdentity, ADifferentMtlIsRefusedNamingIt) {
    const fs::path root = fresh_dir("mtl");
    const fs::path obj = stage_model(root / "scratch");
    ASSERT_EQ(render_shard(obj, root / "s0", "0/2").exit_code, 0);
    stage_model(root / "scratch", kObj, "newmtl red\nKd 0.1 0.8 0.1\n");
    ASSERT_EQ(render_shard(obj, root / "s1", "1/2").exit_code, 0);
    const RunOutput m = merge(root / "all", {root / "s0", root / "s1"});
    EXPECT_EQ(m.exit_code, 2) << m.err;
    EXPECT_EQ(lines(m.err), 1u) << m.err;
    EXPECT_NE(m.err.find("MTL file"), std::string::npos) << m.err;
    EXPECT_NE(m.err.find("tetra.mtl has other content"), std::string::npos) << m.err;
}

// In a shared folder, a shard whose mesh changed since its sibling ran is refused before it
// writes anything; so is a --resume of a shard whose mesh changed since its first run.
TEST(ContentIdentity, AShardOrResumeWhoseMeshChangedIsRefused) {
    const fs::path root = fresh_dir("shared");
    const fs::path obj = stage_model(root / "scratch");
    const fs::path shared = root / "frames";
    ASSERT_EQ(render_shard(obj, shared, "0/2").exit_code, 0);
    std::string moved = kObj;
    moved.replace(moved.find("v 0 1 0"), 7, "v 0 3 0");
    stage_model(root / "scratch", moved);
    const RunOutput sibling = render_shard(obj, shared, "1/2");
    EXPECT_EQ(sibling.exit_code, 2) << sibling.err;
    EXPECT_EQ(lines(sibling.err), 1u) << sibling.err;
    EXPECT_NE(sibling.err.find("shard-0-of-2.json: the OBJ file"), std::string::npos)
        << sibling.err;
    EXPECT_FALSE(fs::exists(shared / "shard-1-of-2.json"));
    EXPECT_FALSE(fs::exists(shared / frame_name(3)));

    fs::remove(shared / frame_name(2));  // shard 0 has work left: --resume loads the mesh
    const RunOutput resumed = render_shard(obj, shared, "0/2", {"--resume"});
    EXPECT_EQ(resumed.exit_code, 2) << resumed.err;
    EXPECT_NE(resumed.err.find("tetra.obj has other content"), std::string::npos) << resumed.err;
    EXPECT_FALSE(fs::exists(shared / frame_name(2)));

    stage_model(root / "scratch");  // the mesh as it was: the resume completes the shard
    const RunOutput again = render_shard(obj, shared, "0/2", {"--resume"});
    EXPECT_EQ(again.exit_code, 0) << again.err;
    EXPECT_TRUE(vkshade_test::is_complete_png(shared / frame_name(2)));
}

// A --resume of a finished shard renders nothing, but still notices that its OBJ changed.
TEST(ContentIdentity, AResumeOfAFinishedShardWhoseObjChangedIsRefused) {
    const fs::path root = fresh_dir("finished");
    const fs::path obj = stage_model(root / "scratch");
    const fs::path out = root / "frames";
    ASSERT_EQ(render_shard(obj, out, "1/2").exit_code, 0);
    const std::string record = vkshade_test::read_file(out / "shard-1-of-2.json");
    const RunOutput same = render_shard(obj, out, "1/2", {"--resume"});
    EXPECT_EQ(same.exit_code, 0) << same.err;
    EXPECT_NE(same.out.find("nothing to resume"), std::string::npos) << same.out;
    std::string moved = kObj;
    moved.replace(moved.find("v 0 0 1"), 7, "v 0 0 5");
    stage_model(root / "scratch", moved);
    const RunOutput changed = render_shard(obj, out, "1/2", {"--resume"});
    EXPECT_EQ(changed.exit_code, 2) << changed.err;
    EXPECT_EQ(lines(changed.err), 1u) << changed.err;
    EXPECT_NE(changed.err.find("shard-1-of-2.json: the OBJ file"), std::string::npos)
        << changed.err;
    EXPECT_EQ(vkshade_test::read_file(out / "shard-1-of-2.json"), record);
}

// A record edited to claim another device and driver: the merge goes on, with one warning line
// naming both, and the merged summary counts the frames of each.
TEST(ContentIdentity, ShardsFromDifferentDevicesMergeWithAWarning) {
    const fs::path root = fresh_dir("devices");
    const std::vector<std::string> s = vkshade_test::scene_args(6);
    vkshade_test::render(s, root / "s0", "0/3");
    vkshade_test::render(s, root / "s1", "1/3");
    vkshade_test::render(s, root / "s2", "2/3");
    const fs::path edited = root / "s2" / "shard-2-of-3.json";
    json doc = read_json(edited);
    const json own = doc["device"];
    doc["device"]["name"] = "Another GPU 9000";
    doc["device"]["driver_version"] = 12345;
    std::ofstream(edited) << doc.dump(2);
    const RunOutput m = merge(root / "all", {root / "s0", root / "s1", root / "s2"});
    ASSERT_EQ(m.exit_code, 0) << m.err;
    EXPECT_EQ(lines(m.err), 1u) << m.err;
    EXPECT_NE(m.err.find("vkshade: warning: merge: the shards ran on 2 devices"), std::string::npos)
        << m.err;
    EXPECT_NE(m.err.find("shards 0, 1 on " + own["name"].get<std::string>()), std::string::npos)
        << m.err;
    EXPECT_NE(m.err.find("shard 2 on Another GPU 9000"), std::string::npos) << m.err;
    EXPECT_NE(m.err.find("version 12345"), std::string::npos) << m.err;
    const json per_device =
        read_json(root / "all" / "capture.json")["summary"]["frames_per_device"];
    ASSERT_EQ(per_device.size(), 2u) << per_device.dump();
    EXPECT_EQ(per_device[0]["device"], own);
    EXPECT_EQ(per_device[0]["shards"], json({0, 1}));
    EXPECT_EQ(per_device[0]["frames"], 4);
    EXPECT_EQ(per_device[1]["device"]["name"], "Another GPU 9000");
    EXPECT_EQ(per_device[1]["frames"], 2);

    // One device: no warning, one entry.
    std::ofstream(edited) << [&] {
        doc["device"] = own;
        return doc.dump(2);
    }();
    const RunOutput same = merge(root / "one", {root / "s0", root / "s1", root / "s2"});
    ASSERT_EQ(same.exit_code, 0) << same.err;
    EXPECT_EQ(same.err.find("warning"), std::string::npos) << same.err;
    EXPECT_EQ(read_json(root / "one" / "capture.json")["summary"]["frames_per_device"].size(), 1u);
}

}  // namespace

// tests/cli/test_shortcuts_cli.cpp — --shortcuts as a user runs it (docs/capture.md): a capture
// with the throughput shortcuts off writes the same frame files, byte for byte, as one with them
// on, and its record says which it drew with; a bad value is one line naming the flag, exit 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/capture_folder.h"
#include "tests/support/child_process.h"
#include "tests/support/test_dir.h"

namespace {

namespace fs = std::filesystem;

using nlohmann::json;
using vkshade_test::fresh_dir;
using vkshade_test::read_file;

vkshade_test::RunOutput run_vkshade(const std::vector<std::string>& args) {
    return vkshade_test::run_child(VKSHADE_BINARY, args, vkshade_test::test_dir("io"), {});
}

/// Captures `scene` into a fresh folder named `name` with --shortcuts `shortcuts`.
fs::path capture(const std::vector<std::string>& scene, const std::string& name,
                 const std::string& shortcuts) {
    const fs::path out = fresh_dir(name);
    std::vector<std::string> args = scene;
    args.insert(args.end(), {"--quiet", "--shortcuts", shortcuts, "--out", out.string()});
    const auto r = run_vkshade(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
}

bool any_pipeline_has(const json& pipelines, const std::string& word) {
    for (const json& p : pipelines) {
        if (p.get<std::string>().find(word) != std::string::npos) {
            return true;
        }
    }
    return false;
}

struct ShortcutCase {
    const char* name;
    std::vector<std::string> scene;
    int frames;
};

class ShortcutsCli : public ::testing::TestWithParam<ShortcutCase> {};

TEST_P(ShortcutsCli, OffWritesTheSameFrameFilesAsOn) {
    const ShortcutCase& c = GetParam();
    std::vector<std::string> scene = {"--frames", std::to_string(c.frames), "--size", "160x120"};
    scene.insert(scene.end(), c.scene.begin(), c.scene.end());
    const fs::path on = capture(scene, std::string(c.name) + "_on", "on");
    const fs::path off = capture(scene, std::string(c.name) + "_off", "off");
    for (int k = 0; k < c.frames; ++k) {
        const std::string name = "frame_000" + std::to_string(k) + ".png";
        const std::string a = read_file(on / name);
        ASSERT_FALSE(a.empty()) << name;
        EXPECT_TRUE(a == read_file(off / name)) << c.name << ": " << name << " differs";
    }
    const json with = json::parse(read_file(on / "capture.json"));
    const json without = json::parse(read_file(off / "capture.json"));
    EXPECT_EQ(with["summary"]["shortcuts"], true);
    EXPECT_EQ(without["summary"]["shortcuts"], false);
    EXPECT_FALSE(any_pipeline_has(without["pipelines"], "flat inputs")) << without["pipelines"];
    EXPECT_FALSE(any_pipeline_has(without["pipelines"], "no depth")) << without["pipelines"];
    EXPECT_EQ(without["engine"]["command_buffers_recorded"], without["engine"]["frames_submitted"]);
    EXPECT_TRUE(any_pipeline_has(with["pipelines"], "flat inputs")) << with["pipelines"];
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, ShortcutsCli,
    ::testing::Values(ShortcutCase{"MovingLight", {"--move-light"}, 6},
                      ShortcutCase{"SphereSplitView", {"--mesh", "sphere", "--view", "split"}, 2},
                      ShortcutCase{"TorusWireframe", {"--mesh", "torus", "--wireframe"}, 2}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(ShortcutsCliInput, ABadValueIsOneLineNamingTheFlagAndWritesNothing) {
    const fs::path out = fresh_dir("bad") / "out";
    const auto r = run_vkshade({"--frames", "1", "--shortcuts", "fast", "--out", out.string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "vkshade: error: --shortcuts: expected on or off, got 'fast'\n");
    EXPECT_FALSE(fs::exists(out));
}

}  // namespace

// tests/scale_out/shard_runs.h — what the scale-out tests share: running vkshade (a capture, a
// shard, a merge) as a user does, and comparing a merged capture with a single run.
//
// Include where VKSHADE_BINARY and VKSHADE_TEST_OUTPUT_DIR are defined (tests/CMakeLists.txt).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/capture_folder.h"
#include "tests/support/child_process.h"
#include "tests/support/test_dir.h"

namespace vkshade_test {

/// The capture every scale-out test splits: a moving light, so every frame differs.
inline std::vector<std::string> scene_args(int frames) {
    return {"--frames", std::to_string(frames), "--size", "64x48", "--move-light", "--quiet"};
}

/// Runs vkshade with `args`; its output is logged under test_dir()/log_<name>.
inline RunOutput vkshade(const std::vector<std::string>& args, const std::string& name,
                         const ChildOptions& options = {}) {
    return run_child(VKSHADE_BINARY, args, test_dir() / ("log_" + name), options);
}

/// Renders `scene` (scene_args plus flags) into `out`, optionally as shard `shard` ("1/4").
inline void render(const std::vector<std::string>& scene, const std::filesystem::path& out,
                   const std::string& shard = "", const std::vector<std::string>& more = {}) {
    std::vector<std::string> args = scene;
    args.insert(args.end(), {"--out", out.string()});
    if (!shard.empty()) {
        args.insert(args.end(), {"--shard", shard});
    }
    args.insert(args.end(), more.begin(), more.end());
    std::string name = "render_" + out.filename().string() + "_" + shard;
    std::replace(name.begin(), name.end(), '/', '-');
    const RunOutput r = vkshade(args, name);
    ASSERT_EQ(r.exit_code, 0) << r.err;
}

/// capture.json without what differs from run to run: the device and engine accounts, where and
/// when it ran, the summary, the shards' entries and each frame's timings.
inline nlohmann::json comparable(nlohmann::json doc) {
    for (const char* key : {"device", "engine", "run", "summary", "shards"}) {
        doc.erase(key);
    }
    for (nlohmann::json& f : doc["frames"]) {
        for (const char* timing : {"frame_ms", "latency_ms", "gpu_ms"}) {
            f.erase(timing);
        }
    }
    return doc;
}

/// Expects the capture in `merged` to equal the single run in `single`: the same frame files,
/// byte for byte, and the same capture.json but for comparable()'s fields.
inline void expect_same_capture(const std::filesystem::path& single,
                                const std::filesystem::path& merged, int frames) {
    for (int k = 0; k < frames; ++k) {
        const std::string a = read_file(single / frame_name(k));
        ASSERT_FALSE(a.empty()) << single / frame_name(k);
        EXPECT_EQ(a, read_file(merged / frame_name(k))) << frame_name(k) << " differs";
    }
    EXPECT_FALSE(std::filesystem::exists(merged / frame_name(frames)));
    const nlohmann::json a = read_json(single / "capture.json");
    const nlohmann::json b = read_json(merged / "capture.json");
    ASSERT_TRUE(a.is_object() && b.is_object());
    EXPECT_EQ(comparable(a), comparable(b)) << "single run:\n"
                                            << comparable(a).dump(1) << "\nmerged:\n"
                                            << comparable(b).dump(1);
}

}  // namespace vkshade_test

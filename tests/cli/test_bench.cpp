// tests/cli/test_bench.cpp — `vkshade bench`, the capture's formats and --verbose, as a user runs
// them.
//
// Spawns the binary (like tests/cli/test_cli.cpp) with XDG_CACHE_HOME pointed at the test's folder,
// so the pipeline cache it writes stays out of the user's. Asserts on files, exit codes and the
// engine's own account of what it created; speed is measured by the bench, never asserted here.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/image/stb_warnings_off.h"
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb_image.h>
#include "engine/image/stb_warnings_on.h"

#include "app/capture/frame_encoder.h"
#include "tests/support/capture_folder.h"
#include "tests/support/child_process.h"
#include "tests/support/test_dir.h"

namespace {

namespace fs = std::filesystem;

using RunResult = vkshade_test::RunOutput;
using vkshade_test::read_file;

using vkshade_test::test_dir;

/// Runs vkshade with `args`, no DISPLAY, and XDG_CACHE_HOME in the test's folder.
RunResult run_vkshade(const std::vector<std::string>& args) {
    vkshade_test::ChildOptions options;
    options.extra_env = {"XDG_CACHE_HOME=" + (test_dir() / "cache").string()};
    return vkshade_test::run_child(VKSHADE_BINARY, args, test_dir() / "io", options);
}

TEST(Bench, QuickRunWritesEveryModeSizeMeshFloorAndFit) {
    const fs::path out = vkshade_test::fresh_dir("quick");
    fs::create_directories(out);
    const RunResult r =
        run_vkshade({"bench", "--quick", "--validation", "--out", (out / "bench.json").string(),
                     "--markdown", (out / "bench.md").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto doc = nlohmann::json::parse(read_file(out / "bench.json"));
    // --quick: 2 sizes × 2 meshes × 2 modes, one floor per size.
    ASSERT_EQ(doc["grid"].size(), 8u);
    ASSERT_EQ(doc["floors"].size(), 2u);
    std::set<std::string> modes;
    for (const auto& row : doc["grid"]) {
        modes.insert(row["mode"].get<std::string>());
        EXPECT_GT(row["frame_ms_median"].get<double>(), 0.0);
        EXPECT_GT(row["gpu_ms_median"].get<double>(), 0.0) << "lavapipe has timestamps";
        EXPECT_GE(row["frame_ms_p95"].get<double>(), row["frame_ms_median"].get<double>());
    }
    EXPECT_EQ(modes, (std::set<std::string>{"phong", "gouraud"}));
    ASSERT_EQ(doc["fit"].size(), 2u);
    // The terms rows name the variant each frame used: no specular term when ks = 0, and the
    // choices the renderer made for the mesh (its few triangles get the flat lighting inputs).
    const auto& terms = doc["terms"]["rows"];
    ASSERT_EQ(terms.size(), 6u);
    EXPECT_EQ(terms[1]["variant"], "phong[ambient+diffuse, ccw, flat inputs]");
    EXPECT_EQ(terms[2]["variant"], "phong[ambient, ccw, flat inputs]");
    // The captures ran as child processes: their peak RSS comes from the kernel, and after the
    // long one the engine had recorded each frame slot's timed and untimed command buffers once
    // (and slot 0's timed one again: its first frame clears, the later ones keep the colour) and
    // built one pipeline.
    const auto& memory = doc["memory"];
    EXPECT_GT(memory["peak_rss_mib_short"].get<double>(), 1.0);
    EXPECT_GT(memory["peak_rss_mib_long"].get<double>(), 1.0);
    EXPECT_EQ(memory["command_buffers_recorded"],
              vkshade_test::expected_recordings(memory["long_run_frames"].get<uint64_t>(),
                                                memory["frames_in_flight"].get<uint64_t>(),
                                                8));  // the default --gpu-time-every
    EXPECT_EQ(memory["pipelines"], 1);
    ASSERT_EQ(doc["overlap"].size(), 2u);
    for (const auto& o : doc["overlap"]) {
        EXPECT_GT(o["capture_s"].get<double>(), 0.0);
        EXPECT_GE(o["capture_process_s"].get<double>(), o["capture_s"].get<double>())
            << "the process's life contains the capture's own clock";
        EXPECT_GT(o["render_only_s"].get<double>(), 0.0);
    }
    EXPECT_GT(doc["tunables"]["plain_s"].get<double>(), 0.0);
    EXPECT_GT(doc["tunables"]["tuned_s"].get<double>(), 0.0);
    EXPECT_TRUE(doc["render_only"]["ms_per_frame"].is_number());
    EXPECT_GT(doc["startup"]["cold_cache_s"].get<double>(), 0.0);
    EXPECT_NE(r.out.find("fit phong"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("glibc tunables"), std::string::npos) << r.out;
    EXPECT_NE(read_file(out / "bench.md").find("| phong | 160x120 | cube |"), std::string::npos);
}

TEST(Bench, RefusesBadFlagsWithCode2AndWritesNothing) {
    const fs::path out = vkshade_test::fresh_dir("refused");
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"bench", "--bogus"}, std::vector<std::string>{"bench", "--out"},
          std::vector<std::string>{"bench", "--out", (out / "missing" / "b.json").string()},
          std::vector<std::string>{"bench", "--out", fs::temp_directory_path().string()}}) {
        const RunResult r = run_vkshade(args);
        EXPECT_EQ(r.exit_code, 2) << args.back() << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_NE(r.err.find(args.size() > 2 ? "--out" : args.back()), std::string::npos) << r.err;
        EXPECT_TRUE(r.out.empty());
    }
    EXPECT_FALSE(fs::exists(out));
}

TEST(CaptureVerbose, ListsOnlyWhatTheSceneNeedsAndNoWindowSystem) {
    const fs::path out = vkshade_test::fresh_dir("verbose");
    const RunResult r =
        run_vkshade({"--frames", "8", "--size", "160x120", "--verbose", "--out", out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(
        r.err.find("created pipeline phong[ambient+diffuse+specular, ccw, flat inputs, no depth]"),
        std::string::npos)
        << r.err;
    EXPECT_EQ(r.err.find("gouraud"), std::string::npos) << "a Phong capture builds no Gouraud";
    EXPECT_EQ(r.err.find("created pipeline lamp"), std::string::npos) << "the lamp is out of view";
    EXPECT_NE(r.err.find("window-system libraries mapped: none"), std::string::npos) << r.err;
    const auto doc = nlohmann::json::parse(read_file(out / "capture.json"));
    // Each frame slot records its command buffer once and submits it again for later frames; slot
    // 0 records twice, for the first frame (which clears) and the later ones (colour kept).
    const auto slots = doc["engine"]["frames_in_flight"].get<unsigned>();
    ASSERT_LT(slots, 7u);
    EXPECT_EQ(doc["engine"]["command_buffers_recorded"], slots + 1);
    EXPECT_NE(r.err.find("recorded " + std::to_string(slots + 1) + " command buffers for 8 frames"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(doc["engine"]["lamp_draws_recorded"], 0);
}

TEST(CaptureFormat, PpmWritesBinaryPpmFramesOfTheRequestedSize) {
    const fs::path out = vkshade_test::fresh_dir("ppm");
    const RunResult r = run_vkshade(
        {"--frames", "2", "--size", "40x30", "--format", "ppm", "--quiet", "--out", out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string ppm = read_file(out / "frame_0001.ppm");
    const std::string header = "P6\n40 30\n255\n";
    ASSERT_EQ(ppm.size(), header.size() + 40 * 30 * 3);
    EXPECT_EQ(ppm.substr(0, header.size()), header);
    EXPECT_FALSE(fs::exists(out / "frame_0000.png"));
}

TEST(FastPng, DecodesToExactlyTheImagesRgb) {
    engine::ImageRgba8 image;
    image.width = 37;  // odd sizes: no row padding assumptions
    image.height = 11;
    for (uint32_t i = 0; i < image.width * image.height; ++i) {
        const auto v = static_cast<uint8_t>((i * 97u) & 0xffu);
        image.bytes.insert(image.bytes.end(),
                           {v, static_cast<uint8_t>(255 - v), static_cast<uint8_t>(i & 7u), 255});
    }
    const std::vector<uint8_t> png = app::encode_png_fast(image);
    int w = 0, h = 0, channels = 0;
    stbi_uc* pixels =
        stbi_load_from_memory(png.data(), static_cast<int>(png.size()), &w, &h, &channels, 4);
    ASSERT_NE(pixels, nullptr) << stbi_failure_reason();
    EXPECT_EQ(w, 37);
    EXPECT_EQ(h, 11);
    EXPECT_EQ(channels, 3) << "opaque frames are written as RGB";
    const std::vector<uint8_t> decoded(pixels, pixels + 37 * 11 * 4);
    stbi_image_free(pixels);
    EXPECT_EQ(decoded, image.bytes);
}

}  // namespace

// tests/cli/test_overlays_cli.cpp — --wireframe and --show-normals as a user runs them
// (docs/overlays.md): a capture draws the lines in their colours, records them in capture.json and
// renders the same again from it; a bad value is one line naming the flag or key, exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/image/png.h"
#include "tests/support/capture_folder.h"
#include "tests/support/child_process.h"
#include "tests/support/test_dir.h"

namespace {

namespace fs = std::filesystem;

using vkshade_test::fresh_dir;
using vkshade_test::read_file;

vkshade_test::RunOutput run_vkshade(const std::vector<std::string>& args) {
    return vkshade_test::run_child(VKSHADE_BINARY, args, vkshade_test::test_dir("io"), {});
}

engine::ImageRgba8 read_png(const fs::path& path) {
    const std::string bytes = read_file(path);
    auto png = engine::decode_png(
        std::span(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), path.string());
    EXPECT_TRUE(png.has_value()) << (png ? "" : png.error().message);
    return png ? png->image : engine::ImageRgba8{};
}

size_t pixels_of(const engine::ImageRgba8& image, uint8_t r, uint8_t g, uint8_t b) {
    size_t n = 0;
    for (size_t i = 0; i + 3 < image.bytes.size(); i += 4) {
        n += image.bytes[i] == r && image.bytes[i + 1] == g && image.bytes[i + 2] == b;
    }
    return n;
}

TEST(OverlaysCli, ACaptureDrawsBothOverlaysInTheirColoursAndRecordsThem) {
    const fs::path dir = fresh_dir("both");
    const auto r = run_vkshade({"--frames", "1", "--size", "320x240", "--wireframe",
                                "--show-normals", "face", "--validation", "--out", dir.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
    const engine::ImageRgba8 image = read_png(dir / "frame_0000.png");
    EXPECT_GT(pixels_of(image, 0, 255, 255), 200u) << "the wireframe, cyan";
    EXPECT_GT(pixels_of(image, 255, 0, 255), 10u) << "the normals, magenta";
    const auto doc = nlohmann::json::parse(read_file(dir / "capture.json"));
    EXPECT_EQ(doc["scene"]["overlays"]["wireframe"], true) << doc["scene"];
    EXPECT_EQ(doc["scene"]["overlays"]["normals"], "face") << doc["scene"];
    const auto& created = doc["engine"]["pipelines_created"];
    EXPECT_EQ(std::count(created.begin(), created.end(), "overlay[line list]"), 1) << created;
    EXPECT_EQ(doc["engine"]["overlay_draws_recorded"], 2) << "one frame, two overlays";

    // The record is a scene file: it renders the same image again.
    const fs::path again = fresh_dir("again");
    const auto from_record = run_vkshade(
        {"--frames", "1", "--scene", (dir / "capture.json").string(), "--out", again.string()});
    ASSERT_EQ(from_record.exit_code, 0) << from_record.err;
    EXPECT_EQ(read_file(again / "frame_0000.png"), read_file(dir / "frame_0000.png"));
}

TEST(OverlaysCli, WithoutOverlaysNoLineColourAppears) {
    const fs::path dir = fresh_dir("plain");
    const auto r = run_vkshade({"--frames", "1", "--size", "320x240", "--out", dir.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const engine::ImageRgba8 image = read_png(dir / "frame_0000.png");
    EXPECT_EQ(pixels_of(image, 0, 255, 255), 0u);
    EXPECT_EQ(pixels_of(image, 255, 0, 255), 0u);
    const auto doc = nlohmann::json::parse(read_file(dir / "capture.json"));
    EXPECT_EQ(doc["engine"]["pipelines_created"].size(), 1u) << "no overlay pipeline";
    EXPECT_EQ(doc["engine"]["overlay_draws_recorded"], 0);
}

TEST(OverlaysCli, AnUnknownNormalsModeIsOneLineNamingTheFlagAndTheModes) {
    const fs::path dir = fresh_dir("bad");
    const auto r =
        run_vkshade({"--frames", "1", "--show-normals", "sideways", "--out", dir.string()});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
    for (const char* text : {"--show-normals", "sideways", "none", "vertex", "face"}) {
        EXPECT_NE(r.err.find(text), std::string::npos) << text << ": " << r.err;
    }
    EXPECT_FALSE(fs::exists(dir)) << "nothing may be written for refused input";
}

TEST(OverlaysCli, BadOverlayKeysInASceneFileAreOneLineNamingTheKey) {
    const fs::path dir = fresh_dir("bad_scene");
    for (const auto& [json, key] :
         {std::pair{R"({"overlays": {"normals": "up"}})", "overlays.normals"},
          std::pair{R"({"overlays": {"wireframe": 3}})", "overlays.wireframe"}}) {
        const fs::path scene = vkshade_test::test_dir("overlay_scene") / "scene.json";
        std::ofstream(scene) << json;
        const auto r =
            run_vkshade({"--frames", "1", "--scene", scene.string(), "--out", dir.string()});
        EXPECT_EQ(r.exit_code, 2) << json << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
        EXPECT_NE(r.err.find(key), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(dir));
    }
}

}  // namespace

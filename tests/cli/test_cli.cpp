// tests/cli/test_cli.cpp — vkshade as a user runs it: files written, exit codes, one-line errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/capture_folder.h"
#include "tests/support/child_process.h"
#include "tests/support/test_dir.h"

namespace {

namespace fs = std::filesystem;

using RunResult = vkshade_test::RunOutput;
using vkshade_test::read_file;

using vkshade_test::fresh_dir;

/// Runs the vkshade binary with `args` and the test's environment, minus DISPLAY (headless must
/// not need one), plus `extra_env` ("NAME=value").
RunResult run_vkshade(const std::vector<std::string>& args,
                      const std::vector<std::string>& extra_env = {}) {
    vkshade_test::ChildOptions options;
    options.extra_env = extra_env;
    return vkshade_test::run_child(VKSHADE_BINARY, args, vkshade_test::test_dir("io"), options);
}

std::vector<std::string> pngs_in(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) {
        if (e.path().extension() == ".png") {
            names.push_back(e.path().filename().string());
        }
    }
    std::sort(names.begin(), names.end());
    return names;
}

TEST(Capture, ThreeFramesWriteThreePngsAndCaptureJsonWithoutADisplay) {
    const fs::path dir = fresh_dir("three");
    const RunResult r = run_vkshade({"--frames", "3", "--out", dir.string(), "--validation"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
    EXPECT_EQ(pngs_in(dir),
              (std::vector<std::string>{"frame_0000.png", "frame_0001.png", "frame_0002.png"}));
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << "one summary line: " << r.out;
    EXPECT_NE(r.out.find("3 frames"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("median"), std::string::npos) << r.out;

    const auto doc = nlohmann::json::parse(read_file(dir / "capture.json"));
    EXPECT_EQ(doc["scene"]["shading"], "phong");
    EXPECT_EQ(doc["scene"]["material"]["shininess"], 32.0);
    EXPECT_EQ(doc["scene"]["width"], 800);
    EXPECT_FALSE(doc["device"]["name"].get<std::string>().empty());
    ASSERT_EQ(doc["frames"].size(), 3u);
    for (const auto& f : doc["frames"]) {
        EXPECT_GT(f["frame_ms"].get<double>(), 0.0);
        EXPECT_GT(f["latency_ms"].get<double>(), 0.0);
    }
    // GPU time from the first 8 frames and frames 0, 8, 16, ... by default (--gpu-time-every 8).
    for (const auto& f : doc["frames"]) {
        ASSERT_TRUE(f["gpu_ms"].is_number()) << "lavapipe has timestamps";
        EXPECT_GT(f["gpu_ms"].get<double>(), 0.0);
    }
    EXPECT_EQ(doc["summary"]["gpu_time_every"], 8);
    EXPECT_GT(doc["summary"]["frames_per_s"].get<double>(), 0.0);
}

// --gpu-time-every N times the first N frames and frames 0, N, 2N, ... and only those, with or
// without read-back.
TEST(Capture, GpuTimeEveryNTimesTheFirstNFramesAndEveryNthOnly) {
    for (const char* format : {"png", "none"}) {
        const fs::path dir = fresh_dir(std::string("gpu_every_") + format);
        const RunResult r =
            run_vkshade({"--frames", "11", "--size", "64x48", "--gpu-time-every", "3", "--format",
                         format, "--validation", "--quiet", "--out", dir.string()});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const auto doc = nlohmann::json::parse(read_file(dir / "capture.json"));
        ASSERT_EQ(doc["frames"].size(), 11u);
        for (size_t k = 0; k < 11; ++k) {
            const auto& f = doc["frames"][k];
            if (k < 3 || k % 3 == 0) {
                ASSERT_TRUE(f["gpu_ms"].is_number()) << format << " frame " << k;
                EXPECT_GT(f["gpu_ms"].get<double>(), 0.0) << format << " frame " << k;
            } else {
                EXPECT_TRUE(f["gpu_ms"].is_null()) << format << " frame " << k;
            }
        }
        EXPECT_EQ(doc["summary"]["gpu_time_every"], 3);
        EXPECT_GT(doc["summary"]["gpu_ms_median"].get<double>(), 0.0) << format;
    }
}

TEST(Capture, TheSameCommandWritesByteIdenticalImages) {
    const fs::path a = fresh_dir("repeat_a");
    const fs::path b = fresh_dir("repeat_b");
    for (const fs::path& dir : {a, b}) {
        ASSERT_EQ(run_vkshade(
                      {"--frames", "4", "--move-light", "--size", "200x150", "--out", dir.string()})
                      .exit_code,
                  0);
    }
    const auto names = pngs_in(a);
    ASSERT_EQ(names.size(), 4u);
    for (const std::string& name : names) {
        EXPECT_EQ(read_file(a / name), read_file(b / name)) << name << " differs between runs";
    }
    // The light moves: consecutive frames differ.
    EXPECT_NE(read_file(a / names[0]), read_file(a / names[3]));
}

TEST(Capture, GouraudAndSrgbCapturesDifferFromTheDefault) {
    const fs::path phong = fresh_dir("mode_phong");
    const fs::path gouraud = fresh_dir("mode_gouraud");
    const fs::path srgb = fresh_dir("mode_srgb");
    const std::vector<std::string> common{"--frames", "1", "--size", "160x120", "--quiet"};
    auto run = [&](const fs::path& dir, std::vector<std::string> extra) {
        std::vector<std::string> args = common;
        args.insert(args.end(), extra.begin(), extra.end());
        args.insert(args.end(), {"--out", dir.string()});
        return run_vkshade(args).exit_code;
    };
    ASSERT_EQ(run(phong, {}), 0);
    ASSERT_EQ(run(gouraud, {"--shading", "gouraud"}), 0);
    ASSERT_EQ(run(srgb, {"--srgb"}), 0);
    const std::string p = read_file(phong / "frame_0000.png");
    EXPECT_NE(p, read_file(gouraud / "frame_0000.png"));
    EXPECT_NE(p, read_file(srgb / "frame_0000.png"));
}

struct BadInput {
    std::vector<std::string> args;
    std::string must_mention;
};

class RefusedInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(RefusedInput, ExitsWithCode2OneLineNamingTheInputAndWritesNothing) {
    const fs::path dir = fresh_dir("refused");
    std::vector<std::string> args = GetParam().args;
    if (std::find(args.begin(), args.end(), "--out") == args.end()) {
        args.insert(args.end(), {"--out", dir.string()});
    }
    if (std::find(args.begin(), args.end(), "--frames") == args.end()) {
        args.insert(args.end(), {"--frames", "1"});
    }
    const RunResult r = run_vkshade(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
    EXPECT_NE(r.err.find(GetParam().must_mention), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(fs::exists(dir)) << "nothing may be written for refused input";
}

INSTANTIATE_TEST_SUITE_P(
    Cli, RefusedInput,
    ::testing::Values(
        BadInput{{"--bogus"}, "--bogus"}, BadInput{{"--ambient", "abc"}, "--ambient"},
        BadInput{{"--ambient", "nan"}, "--ambient"}, BadInput{{"--diffuse", "inf"}, "--diffuse"},
        BadInput{{"--specular", "-0.5"}, "--specular"},
        BadInput{{"--shininess", "-1"}, "--shininess"},
        BadInput{{"--light-color", "1,2"}, "--light-color"},
        BadInput{{"--light-pos", "1,nan,2"}, "--light-pos"},
        BadInput{{"--size", "0x600"}, "--size"}, BadInput{{"--size", "99999x600"}, "--size"},
        BadInput{{"--frames", "0"}, "--frames"}, BadInput{{"--frames", "-3"}, "--frames"},
        BadInput{{"--frames", "3", "--gpu-time-every", "0"}, "--gpu-time-every"},
        BadInput{{"--mesh", "dodecahedron"}, "--mesh"},
        BadInput{{"--shading", "facet"}, "--shading"}, BadInput{{"--gpu", "7"}, "--gpu"},
        BadInput{{"--out", "/proc/vkshade-cannot-write-here"}, "--out"}),
    [](const ::testing::TestParamInfo<BadInput>& param_info) {
        std::string name = std::to_string(param_info.index);
        for (char c : param_info.param.args.front()) {
            if (std::isalnum(static_cast<unsigned char>(c)) != 0) {
                name += c;
            }
        }
        return name;
    });

TEST(Cli, AnUnknownMistakeIsOneLineNamingTheFlagAndEveryMistake) {
    const fs::path dir = fresh_dir("mistake");
    const RunResult r =
        run_vkshade({"--frames", "1", "--mistake", "reflect", "--out", dir.string()});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
    for (const char* text :
         {"--mistake", "'reflect'", "none", "model-matrix-normals", "no-renormalize",
          "unclamped-diffuse", "specular-behind", "reflect-sign", "gouraud-specular-only-vertices",
          "gamma-twice", "view-space-mix"}) {
        EXPECT_NE(r.err.find(text), std::string::npos) << text << ": " << r.err;
    }
    EXPECT_FALSE(fs::exists(dir));
    const fs::path scene = vkshade_test::test_dir("mistake_scene") / "scene.json";
    std::ofstream(scene) << R"({"mistake": "reflect"})";
    const RunResult from_file =
        run_vkshade({"--frames", "1", "--scene", scene.string(), "--out", dir.string()});
    EXPECT_EQ(from_file.exit_code, 2) << from_file.err;
    EXPECT_NE(from_file.err.find("mistake"), std::string::npos) << from_file.err;
    EXPECT_NE(from_file.err.find("view-space-mix"), std::string::npos) << from_file.err;
}

TEST(Cli, NoVulkanDeviceIsACleanErrorWithCode1) {
    const fs::path dir = fresh_dir("no_device");
    const RunResult r = run_vkshade(
        {"--frames", "1", "--out", dir.string()},
        {"VK_ICD_FILENAMES=/nonexistent/icd.json", "VK_DRIVER_FILES=/nonexistent/icd.json"});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("Vulkan"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir));
}

TEST(Cli, ListGpusNamesTheCpuDevice) {
    const RunResult r = run_vkshade({"--list-gpus"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("0: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("llvmpipe"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(cpu)"), std::string::npos) << r.out;
}

TEST(Cli, HelpDocumentsFlagsWithDefaults) {
    const RunResult r = run_vkshade({"--help"});
    ASSERT_EQ(r.exit_code, 0);
    for (const char* flag : {"--frames", "--shading", "--shininess", "--light-pos", "--size",
                             "--out", "--srgb", "--gpu", "--list-gpus", "--validation"}) {
        EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
    }
    // The default is shown on the flag's own line ("--shininess N=32"), not just somewhere: "32"
    // alone is also in "--sphere-rings N=32" and "2^32".
    const size_t at = r.out.find("--shininess");
    ASSERT_NE(at, std::string::npos);
    const std::string line = r.out.substr(at, r.out.find('\n', at) - at);
    EXPECT_NE(line.find("N=32 "), std::string::npos) << line;
}

}  // namespace

// tests/compare/test_compare_options.cpp — compare's command line: the flag table's scene flags
// and only those, compare's own flags with their defaults, and --size's meaning.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/cli/flag_table.h"
#include "app/cli/scene_command.h"
#include "app/compare/compare_options.h"

namespace vkshade_test {
namespace {

engine::Result<app::CompareOptions> parse(std::vector<std::string> args) {
    args.insert(args.begin(), "compare");
    std::vector<const char*> argv;
    for (const std::string& a : args) {
        argv.push_back(a.c_str());
    }
    return app::parse_compare_options(static_cast<int>(argv.size()), argv.data());
}

TEST(CompareOptions, DefaultsAreTheRasterRule) {
    auto o = parse({"shot.png"});
    ASSERT_TRUE(o.has_value()) << o.error().message;
    EXPECT_EQ(o->image, "shot.png");
    EXPECT_EQ(o->thresholds.rule, app::Rule::kRaster);
    EXPECT_EQ(o->thresholds.max_mean, 1.0);
    EXPECT_EQ(o->thresholds.tolerance, 2.0);
    EXPECT_EQ(o->thresholds.min_within, 99.5);
    EXPECT_EQ(o->thresholds.max_abs, 12.0);
    EXPECT_EQ(o->thresholds.max_region, 3.0);
    EXPECT_EQ(o->thresholds.max_shift, 1.5);
    EXPECT_TRUE(std::isinf(o->thresholds.min_ssim));
    EXPECT_TRUE(o->out_dir.empty());
    EXPECT_FALSE(o->base.size_given);
    EXPECT_EQ(o->frame, 0);
}

TEST(CompareOptions, OwnFlagsAndSceneFlagsAreRead) {
    auto o = parse({"shot.png", "--max-mean", "0.5",      "--tolerance",  "1",       "--min-within",
                    "100",      "--max-abs",  "8",        "--diff-scale", "6",       "--frame",
                    "7",        "--out",      "d",        "--shading",    "gouraud", "--size",
                    "64x48",    "--srgb",     "--no-lamp"});
    ASSERT_TRUE(o.has_value()) << o.error().message;
    EXPECT_EQ(o->thresholds.max_mean, 0.5);
    EXPECT_EQ(o->thresholds.tolerance, 1.0);
    EXPECT_EQ(o->thresholds.min_within, 100.0);
    EXPECT_EQ(o->thresholds.max_abs, 8.0);
    EXPECT_EQ(o->diff_scale, 6.0);
    EXPECT_EQ(o->frame, 7);
    EXPECT_EQ(o->out_dir, "d");
    EXPECT_EQ(o->base.scene.shading, engine::Shading::kGouraud);
    EXPECT_TRUE(o->base.size_given);
    EXPECT_EQ(o->base.scene.width, 64u);
    EXPECT_TRUE(o->base.scene.srgb);
    EXPECT_FALSE(o->base.scene.light.draw_lamp);
}

// Every value flag of the table is either taken by compare (a scene flag) or unknown to it, so a
// flag added to a scene group later is accepted without touching compare.
TEST(CompareOptions, TheTablesSceneFlagsAreTakenAndNoOthers) {
    int scene_flags = 0;
    for (const app::FlagGroup& group : app::value_flag_groups()) {
        for (const app::ValueFlag& flag : group.flags) {
            if (std::string(flag.name) == "--out" || std::string(flag.name) == "--diff-scale") {
                continue;  // compare has its own --out (what it writes) and --diff-scale (levels)
            }
            auto o = parse({"shot.png", flag.name, "1"});
            const bool unknown =
                !o && o.error().message.find("unknown option") != std::string::npos;
            EXPECT_EQ(unknown, !app::is_scene_flag(flag.name, group.title))
                << flag.name << ": " << (o ? "accepted" : o.error().message);
            scene_flags += app::is_scene_flag(flag.name, group.title) ? 1 : 0;
        }
    }
    EXPECT_GT(scene_flags, 30);
    for (const char* capture_only : {"--frames", "--out-format", "--format", "--vsync"}) {
        auto o = parse({"shot.png", capture_only, "1"});
        ASSERT_FALSE(o.has_value()) << capture_only;
        EXPECT_NE(o.error().message.find("unknown option"), std::string::npos) << o.error().message;
    }
    for (const char* capture_switch : {"--quiet", "--resume", "--list-gpus", "--verbose"}) {
        auto o = parse({"shot.png", capture_switch});
        ASSERT_FALSE(o.has_value()) << capture_switch;
        EXPECT_NE(o.error().message.find("unknown option"), std::string::npos) << o.error().message;
    }
}

TEST(CompareOptions, RuleSetsTheThresholdsAndFlagsOverrideThem) {
    auto strict = parse({"shot.png", "--rule", "strict"});
    ASSERT_TRUE(strict.has_value()) << strict.error().message;
    EXPECT_EQ(strict->thresholds.rule, app::Rule::kStrict);
    EXPECT_EQ(strict->thresholds.tolerance, 1.0);
    EXPECT_EQ(strict->thresholds.max_abs, 1.0);
    // A flag before or after --rule replaces the rule's value.
    auto loose = parse({"shot.png", "--max-abs", "5", "--rule", "strict", "--max-region", "2"});
    ASSERT_TRUE(loose.has_value()) << loose.error().message;
    EXPECT_EQ(loose->thresholds.max_abs, 5.0);
    EXPECT_EQ(loose->thresholds.max_region, 2.0);
    EXPECT_EQ(loose->thresholds.tolerance, 1.0);
    auto perceptual = parse({"shot.png", "--rule", "perceptual", "--min-ssim", "0.9"});
    ASSERT_TRUE(perceptual.has_value()) << perceptual.error().message;
    EXPECT_EQ(perceptual->thresholds.min_ssim, 0.9);
    EXPECT_TRUE(std::isinf(perceptual->thresholds.max_abs));
    auto bad = parse({"shot.png", "--rule", "lenient"});
    ASSERT_FALSE(bad.has_value());
    EXPECT_NE(bad.error().message.find("--rule: must be strict, raster or perceptual, got "
                                       "'lenient'"),
              std::string::npos)
        << bad.error().message;
}

TEST(CompareOptions, HelpIsReturnedNotPrinted) {
    auto o = parse({"--help"});
    ASSERT_TRUE(o.has_value());
    EXPECT_EQ(o->base.mode, app::Mode::kHelp);
    EXPECT_NE(o->base.help_text.find("vkshade compare"), std::string::npos);
}

}  // namespace
}  // namespace vkshade_test

// tests/compare/test_compare_metric.cpp — the metric `vkshade compare` shares with the tests
// (engine::compare_images in 8-bit levels), its pass rule at the thresholds' edges, and the heat
// map's legend.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "app/compare/compare_rule.h"
#include "engine/image/difference_analysis.h"
#include "engine/image/heat_legend.h"
#include "engine/image/image_compare.h"
#include "engine/image/ssim.h"

namespace vkshade_test {
namespace {

using engine::ImageRgba8;

ImageRgba8 solid(uint32_t width, uint32_t height, uint8_t r, uint8_t g, uint8_t b) {
    ImageRgba8 image{width, height, {}};
    for (size_t i = 0; i < size_t{width} * height; ++i) {
        image.bytes.insert(image.bytes.end(), {r, g, b, 255});
    }
    return image;
}

TEST(CompareMetric, LevelsAreExactSoNLevelsOffIsExactlyN) {
    const ImageRgba8 a = solid(10, 10, 26, 128, 254);
    const ImageRgba8 b = solid(10, 10, 27, 129, 255);
    const engine::ImageErrorStats s =
        engine::compare_images(engine::to_levels(a), engine::to_levels(b), {}, 1.0);
    EXPECT_EQ(s.mean_abs, 1.0);
    EXPECT_EQ(s.max_abs, 1.0);
    EXPECT_EQ(s.over_tolerance, 0u) << "1 level is within a tolerance of 1";
    EXPECT_EQ(s.frac_over_tolerance, 0.0);
}

TEST(CompareMetric, MeanIsOverPixelsAndChannelsAndToleranceOverTheLargestChannel) {
    const ImageRgba8 expected = solid(2, 2, 0, 0, 0);
    ImageRgba8 actual = expected;
    actual.bytes[0] = 12;  // pixel 0: R 12 off
    actual.bytes[5] = 3;   // pixel 1: G 3 off
    const engine::ImageErrorStats s =
        engine::compare_images(engine::to_levels(actual), engine::to_levels(expected), {}, 3.0);
    EXPECT_DOUBLE_EQ(s.mean_abs, 15.0 / 12.0);
    EXPECT_EQ(s.over_tolerance, 1u) << "3 is within 3; 12 is not";
    EXPECT_EQ(s.frac_over_tolerance, 0.25);
    EXPECT_EQ(s.worst_x, 0);
    const std::vector<uint8_t> mask{1, 0, 0, 0};
    const engine::ImageErrorStats masked =
        engine::compare_images(engine::to_levels(actual), engine::to_levels(expected), mask, 3.0);
    EXPECT_EQ(masked.over_tolerance, 0u);
    EXPECT_EQ(masked.compared, 3u);
    EXPECT_DOUBLE_EQ(masked.mean_abs, 3.0 / 9.0);
}

TEST(CompareMetric, NonFiniteDifferencesAreOverAnyTolerance) {
    engine::ImageRgba32f a{1, 1, {glm::vec4(0.5f)}};
    engine::ImageRgba32f b{1, 1, {glm::vec4(std::numeric_limits<float>::quiet_NaN())}};
    EXPECT_EQ(engine::compare_images(a, b, {}, 1e30).over_tolerance, 1u);
}

ImageRgba8 with_pixel(ImageRgba8 image, uint32_t x, uint32_t y, uint8_t r) {
    image.bytes[(size_t{y} * image.width + x) * 4] = r;
    return image;
}

TEST(DifferenceAnalysis, RegionsAreEightConnectedAndTheLargestIsKept) {
    const ImageRgba8 expected = solid(20, 20, 100, 100, 100);
    ImageRgba8 actual = expected;
    // A diagonal of three pixels (one region under 8-connectivity), and two pixels apart.
    for (const auto& [x, y] : {std::pair{2u, 2u}, {3u, 3u}, {4u, 4u}, {10u, 2u}, {15u, 15u}}) {
        actual = with_pixel(actual, x, y, 110);
    }
    const engine::DifferenceAnalysis d = engine::analyse_difference(actual, expected, {}, 2.0);
    EXPECT_EQ(d.regions, 3u);
    EXPECT_EQ(d.over_tolerance, 5u);
    EXPECT_EQ(d.largest_region.pixels, 3u);
    EXPECT_EQ(d.largest_region.min_x, 2);
    EXPECT_EQ(d.largest_region.max_y, 4);
    EXPECT_EQ(d.largest_region.peak, 10);
    // A masked pixel splits a region: masked pixels are not compared.
    std::vector<uint8_t> mask(400, 0);
    mask[3 * 20 + 3] = 1;
    const engine::DifferenceAnalysis split =
        engine::analyse_difference(actual, expected, mask, 2.0);
    EXPECT_EQ(split.largest_region.pixels, 1u);
    EXPECT_EQ(split.masked, 1u);
    // Differences at or under the tolerance make no region.
    EXPECT_EQ(engine::analyse_difference(actual, expected, {}, 10.0).regions, 0u);
}

TEST(DifferenceAnalysis, PercentilesAreNearestRankOverThePixelsLargestChannel) {
    const ImageRgba8 expected = solid(10, 10, 0, 0, 0);
    ImageRgba8 actual = expected;
    for (uint32_t i = 0; i < 4; ++i) {
        actual.bytes[i * 4 + 2] = 7;  // 4% of the pixels 7 off in blue
    }
    actual.bytes[99 * 4 + 1] = 50;  // one pixel, 1%, 50 off in green
    const engine::DifferenceAnalysis d = engine::analyse_difference(actual, expected, {}, 2.0);
    EXPECT_EQ(d.p95, 0) << "95 of the 100 pixels are exact";
    EXPECT_EQ(d.p99, 7);
    EXPECT_EQ(d.max_abs, 50);
    EXPECT_EQ(d.worst_x, 9);
    EXPECT_EQ(d.worst_y, 9);
}

TEST(DifferenceAnalysis, TheLargestWindowShiftIsSignedAndNeedsHalfTheWindowCompared) {
    const ImageRgba8 expected = solid(40, 40, 100, 100, 100);
    ImageRgba8 actual = expected;
    for (uint32_t y = 8; y < 24; ++y) {
        for (uint32_t x = 20; x < 36; ++x) {
            actual.bytes[(y * 40 + x) * 4 + 1] = 98;  // a 16x16 patch 2 levels darker in green
        }
    }
    const engine::DifferenceAnalysis d = engine::analyse_difference(actual, expected, {}, 2.0);
    EXPECT_EQ(d.regions, 0u) << "2 levels are within the tolerance";
    EXPECT_DOUBLE_EQ(d.largest_shift.mean, -2.0);
    EXPECT_EQ(d.largest_shift.channel, 1);
    EXPECT_EQ(d.largest_shift.x, 20);
    EXPECT_EQ(d.largest_shift.y, 8);
    EXPECT_EQ(d.largest_shift.side, 16);
    // Masking most of the patch leaves no window with half its pixels compared there.
    std::vector<uint8_t> mask(1600, 0);
    for (uint32_t y = 0; y < 40; ++y) {
        for (uint32_t x = 12; x < 40; ++x) {
            mask[y * 40 + x] = 1;
        }
    }
    EXPECT_EQ(engine::analyse_difference(actual, expected, mask, 2.0).largest_shift.mean, 0.0);
}

TEST(Ssim, IdenticalImagesScoreOneAndAStructuralChangeScoresLower) {
    ImageRgba8 expected = solid(32, 32, 80, 80, 80);
    for (uint32_t y = 0; y < 32; ++y) {
        for (uint32_t x = 16; x < 32; ++x) {
            expected.bytes[(y * 32 + x) * 4] = 200;  // an edge down the middle
        }
    }
    const engine::SsimStats same = engine::ssim(expected, expected, {});
    EXPECT_DOUBLE_EQ(same.mean, 1.0);
    EXPECT_DOUBLE_EQ(same.min, 1.0);
    const engine::SsimStats flat = engine::ssim(solid(32, 32, 80, 80, 80), expected, {});
    EXPECT_LT(flat.min, 0.5) << "the edge is gone";
    EXPECT_GE(flat.min_x, 10);
    EXPECT_LE(flat.min_x, 21);
    // A masked difference does not count.
    std::vector<uint8_t> mask(1024, 1);
    EXPECT_DOUBLE_EQ(engine::ssim(solid(32, 32, 80, 80, 80), expected, mask).min, 1.0);
}

TEST(CompareVerdict, TheRasterRuleFailsEachCheckJustPastItsThreshold) {
    const app::Thresholds raster = app::thresholds_for(app::Rule::kRaster, {});
    const ImageRgba8 expected = solid(100, 40, 100, 100, 100);
    EXPECT_TRUE(app::judge(expected, expected, {}, raster).match());
    // Every channel 1 level off: mean exactly 1, shift 1: a match; one more level somewhere and
    // the mean is over.
    EXPECT_TRUE(app::judge(solid(100, 40, 101, 99, 101), expected, {}, raster).match());
    const app::Verdict mean_over =
        app::judge(with_pixel(solid(100, 40, 101, 99, 101), 50, 20, 102), expected, {}, raster);
    EXPECT_EQ(mean_over.failed(), std::vector<std::string>{"mean"});

    // Three neighbouring pixels over the tolerance pass, a fourth fails on region.
    ImageRgba8 cluster = expected;
    for (uint32_t x = 10; x < 13; ++x) {
        cluster = with_pixel(cluster, x, 10, 110);
    }
    EXPECT_TRUE(app::judge(cluster, expected, {}, raster).match());
    cluster = with_pixel(cluster, 13, 11, 110);  // diagonal neighbour
    EXPECT_EQ(app::judge(cluster, expected, {}, raster).failed(),
              std::vector<std::string>{"region"});

    // One pixel at the largest difference allowed passes, one level more fails on max.
    const auto far = static_cast<uint8_t>(100 + raster.max_abs);
    EXPECT_TRUE(app::judge(with_pixel(expected, 5, 5, far), expected, {}, raster).match());
    EXPECT_EQ(
        app::judge(with_pixel(expected, 5, 5, static_cast<uint8_t>(far + 1)), expected, {}, raster)
            .failed(),
        std::vector<std::string>{"max"});

    // A 16x16 window 2 levels off on average (within the tolerance) fails on shift.
    ImageRgba8 patch = expected;
    for (uint32_t y = 0; y < 16; ++y) {
        for (uint32_t x = 0; x < 16; ++x) {
            patch = with_pixel(patch, x, y, 102);
        }
    }
    EXPECT_EQ(app::judge(patch, expected, {}, raster).failed(), std::vector<std::string>{"shift"});
}

TEST(CompareVerdict, StrictAllowsOneLevelAndPerceptualOnlyJudgesSsim) {
    const ImageRgba8 expected = solid(100, 40, 100, 100, 100);
    const app::Thresholds strict = app::thresholds_for(app::Rule::kStrict, {});
    EXPECT_TRUE(app::judge(solid(100, 40, 101, 99, 101), expected, {}, strict).match());
    EXPECT_EQ(app::judge(with_pixel(expected, 3, 3, 102), expected, {}, strict).failed(),
              (std::vector<std::string>{"max", "within", "region"}));
    const app::Thresholds perceptual = app::thresholds_for(app::Rule::kPerceptual, {});
    // A flat 3-level offset is invisible to SSIM: a perceptual match, a raster mismatch.
    const ImageRgba8 brighter = solid(100, 40, 103, 103, 103);
    EXPECT_TRUE(app::judge(brighter, expected, {}, perceptual).match());
    EXPECT_FALSE(
        app::judge(brighter, expected, {}, app::thresholds_for(app::Rule::kRaster, {})).match());
    // A sharp blemish is not.
    ImageRgba8 blemish = expected;
    for (uint32_t y = 10; y < 16; ++y) {
        for (uint32_t x = 40; x < 46; ++x) {
            blemish = with_pixel(blemish, x, y, 0);
        }
    }
    EXPECT_EQ(app::judge(blemish, expected, {}, perceptual).failed(),
              std::vector<std::string>{"ssim"});
    // A flag's value replaces the rule's.
    app::ThresholdFlags flags;
    flags.max_abs = 0.0;
    EXPECT_EQ(app::thresholds_for(app::Rule::kPerceptual, flags).max_abs, 0.0);
    EXPECT_EQ(app::thresholds_for(app::Rule::kPerceptual, flags).min_ssim, perceptual.min_ssim);
}

TEST(CompareVerdict, ADifferentSizeIsAMismatchWithNothingCompared) {
    const app::Verdict v =
        app::judge(solid(4, 3, 0, 0, 0), solid(4, 4, 0, 0, 0), {}, app::Thresholds{});
    EXPECT_FALSE(v.same_size);
    EXPECT_FALSE(v.match());
    EXPECT_EQ(v.diff.compared, 0u);
    EXPECT_EQ(v.failed(), std::vector<std::string>{"size"});
}

TEST(HeatLegend, TheMapKeepsItsPixelsAndTheBarRunsThroughTheHeatColours) {
    ImageRgba8 map = solid(400, 50, 0, 0, 0);
    map.bytes[(10 * 400 + 20) * 4] = 77;  // a marked pixel at (20, 10)
    engine::HeatLegend legend;
    legend.full_scale = 12.0;
    legend.lines = {"|difference| in levels"};
    legend.tick_labels = {"0", "4", "8", "12+"};
    legend.marker = std::pair{3.0, std::string("tolerance 3")};
    const ImageRgba8 out = engine::with_heat_legend(map, legend);
    ASSERT_EQ(out.width, 400u);
    ASSERT_GT(out.height, 50u);
    for (uint32_t y = 0; y < 50; ++y) {
        for (uint32_t x = 0; x < 400; ++x) {
            for (uint32_t c = 0; c < 4; ++c) {
                ASSERT_EQ(out.bytes[(y * 400 + x) * 4 + c], map.bytes[(y * 400 + x) * 4 + c]);
            }
        }
    }
    // The bar's row: it starts black, passes red and yellow and ends white, and the blue masked
    // swatch follows it.
    bool red = false, yellow = false, white = false, blue = false;
    for (uint32_t y = 50; y < out.height; ++y) {
        for (uint32_t x = 0; x < out.width; ++x) {
            const uint8_t* p = &out.bytes[(y * out.width + x) * 4];
            red = red || (p[0] == 255 && p[1] < 40 && p[2] == 0);
            yellow = yellow || (p[0] == 255 && p[1] == 255 && p[2] < 40);
            white = white || (p[0] == 255 && p[1] == 255 && p[2] == 255);
            blue = blue || (p[0] == 0 && p[1] == 0 && p[2] == 255);
        }
    }
    EXPECT_TRUE(red && yellow && white && blue);
    EXPECT_EQ(engine::heat_color(0.0, 12.0).r, 0);
    EXPECT_EQ(engine::heat_color(4.0, 12.0).r, 255);
    EXPECT_EQ(engine::heat_color(4.0, 12.0).g, 0);
    EXPECT_EQ(engine::heat_color(8.0, 12.0).g, 255);
    EXPECT_EQ(engine::heat_color(12.0, 12.0).b, 255);
    EXPECT_EQ(engine::heat_color(std::nan(""), 12.0).b, 255);
    // A narrow map is widened for the legend, its own pixels still at the top left.
    const ImageRgba8 narrow = engine::with_heat_legend(solid(16, 16, 9, 9, 9), legend);
    EXPECT_GT(narrow.width, 16u);
    EXPECT_EQ(narrow.bytes[0], 9);
}

}  // namespace
}  // namespace vkshade_test

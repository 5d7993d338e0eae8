// tests/compare/test_compare_metric.cpp — the metric `vkshade compare` shares with the tests
// (engine::compare_images in 8-bit levels), its pass rule at the thresholds' edges, and the heat
// map's legend.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "app/compare/compare_check.h"
#include "engine/image/heat_legend.h"
#include "engine/image/image_compare.h"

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

TEST(CompareVerdict, TheDefaultsPassAtTheirEdgesAndFailJustPast) {
    const app::Thresholds defaults;
    // 1000 pixels: every channel 1 level off is a mean of exactly 1/255: a match.
    const ImageRgba8 expected = solid(100, 10, 100, 100, 100);
    EXPECT_TRUE(app::judge(solid(100, 10, 101, 99, 101), expected, {}, defaults).match());
    // One level more on one channel of one pixel tips the mean over.
    ImageRgba8 over = solid(100, 10, 101, 99, 101);
    over.bytes[0] = 102;
    const app::Verdict mean_over = app::judge(over, expected, {}, defaults);
    EXPECT_FALSE(mean_over.mean_ok);
    EXPECT_TRUE(mean_over.within_ok);
    EXPECT_FALSE(mean_over.match());

    // 5 of 1000 pixels (0.5%) at 4 levels, the rest exact: 99.5% within 3 levels, a match; 6 are
    // not.
    ImageRgba8 spots = expected;
    for (size_t i = 0; i < 5; ++i) {
        spots.bytes[i * 4] = 104;
    }
    const app::Verdict five = app::judge(spots, expected, {}, defaults);
    EXPECT_EQ(five.within_percent, 99.5);
    EXPECT_TRUE(five.match());
    spots.bytes[5 * 4] = 104;
    EXPECT_FALSE(app::judge(spots, expected, {}, defaults).within_ok);

    // --max-abs is off by default; given, it bounds the largest difference.
    spots.bytes[5 * 4] = 100;
    app::Thresholds strict = defaults;
    strict.max_abs = 3.0;
    const app::Verdict bounded = app::judge(spots, expected, {}, strict);
    EXPECT_TRUE(bounded.mean_ok && bounded.within_ok);
    EXPECT_FALSE(bounded.max_ok);
    EXPECT_FALSE(bounded.match());
    strict.max_abs = 4.0;
    EXPECT_TRUE(app::judge(spots, expected, {}, strict).match());
}

TEST(CompareVerdict, ADifferentSizeIsAMismatchWithNothingCompared) {
    const app::Verdict v =
        app::judge(solid(4, 3, 0, 0, 0), solid(4, 4, 0, 0, 0), {}, app::Thresholds{});
    EXPECT_FALSE(v.same_size);
    EXPECT_FALSE(v.match());
    EXPECT_EQ(v.stats.compared, 0u);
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

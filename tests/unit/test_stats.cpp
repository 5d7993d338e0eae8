// tests/unit/test_stats.cpp — the one quantile definition (app/common/stats.h) every figure uses.
#include <gtest/gtest.h>

#include <vector>

#include "app/common/stats.h"

namespace {

TEST(Stats, MedianOfAnOddCountIsTheMiddleValue) {
    EXPECT_DOUBLE_EQ(app::median({5.0, 1.0, 3.0}), 3.0);
}

TEST(Stats, MedianOfAnEvenCountIsTheMeanOfTheMiddleTwo) {
    EXPECT_DOUBLE_EQ(app::median({4.0, 1.0, 2.0, 3.0}), 2.5);
}

TEST(Stats, QuantilesInterpolateBetweenTheClosestRanks) {
    // Ranks p·(n−1) over 0..10: p95 of eleven values 0..10 is 9.5, as numpy.quantile gives.
    std::vector<double> v;
    for (int i = 10; i >= 0; --i) {
        v.push_back(double(i));
    }
    EXPECT_DOUBLE_EQ(app::quantile(v, 0.95), 9.5);
    EXPECT_DOUBLE_EQ(app::quantile(v, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(app::quantile(v, 1.0), 10.0);
    EXPECT_DOUBLE_EQ(app::quantile({1.0, 2.0}, 0.25), 1.25);
}

TEST(Stats, NoValuesGiveZeroAndOneValueGivesItself) {
    EXPECT_EQ(app::median({}), 0.0);
    EXPECT_EQ(app::quantile({7.0}, 0.95), 7.0);
}

}  // namespace

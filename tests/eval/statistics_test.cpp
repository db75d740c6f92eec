// SPDX-License-Identifier: MIT
#include "eval/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace landloc::eval {
namespace {

TEST(EvalStatistics, MeanAndSampleStd) {
  const std::vector<double> v{2, 4, 4, 4, 5, 5, 7, 9};
  const auto r = mean_std(v);
  ASSERT_TRUE(r) << r.error();
  EXPECT_DOUBLE_EQ(r->mean, 5.0);
  EXPECT_DOUBLE_EQ(r->std, std::sqrt(32.0 / 7.0));  // n − 1, not the population 2.0
  EXPECT_EQ(r->n, 8u);
}

TEST(EvalStatistics, OneValueHasZeroStdAndEmptyFails) {
  const std::vector<double> one{0.153};
  const auto r = mean_std(one);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->mean, 0.153);
  EXPECT_EQ(r->std, 0.0);
  EXPECT_EQ(r->n, 1u);
  const auto empty = mean_std(std::vector<double>{});
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.error().find("empty"), std::string::npos);
}

TEST(EvalStatistics, NonFiniteValuesRejected) {
  EXPECT_FALSE(mean_std(std::vector<double>{1.0, std::numeric_limits<double>::quiet_NaN()}));
  EXPECT_FALSE(mean_std(std::vector<double>{std::numeric_limits<double>::infinity()}));
  EXPECT_FALSE(trimmed_mean(std::vector<double>{1.0, std::numeric_limits<double>::quiet_NaN()}));
  EXPECT_FALSE(trimmed_mean(std::vector<double>{}));
}

TEST(EvalStatistics, TrimmedMeanDropsOutliersAtBothEnds) {
  // 10 values, 10 % per side: the -500 and the 1000 go, 2..9 stay (unsorted on purpose).
  const std::vector<double> v{5, 1000, 3, 9, -500, 2, 8, 4, 7, 6};
  const auto trimmed = trimmed_mean(v, 0.10);
  ASSERT_TRUE(trimmed) << trimmed.error();
  EXPECT_DOUBLE_EQ(*trimmed, 5.5);
  const auto plain = trimmed_mean(v, 0.0);
  ASSERT_TRUE(plain);
  EXPECT_DOUBLE_EQ(*plain, (5 + 1000 + 3 + 9 - 500 + 2 + 8 + 4 + 7 + 6) / 10.0);
  EXPECT_DOUBLE_EQ(*trimmed_mean(v), 5.5);  // default is 10 %
}

TEST(EvalStatistics, TrimCountIsFloorOfFractionTimesCount) {
  // 9 values at 10 %: floor(0.9) = 0 dropped, so the outlier stays.
  const std::vector<double> nine{1, 1, 1, 1, 1, 1, 1, 1, 10};
  EXPECT_DOUBLE_EQ(*trimmed_mean(nine, 0.10), 2.0);
  // 100 values at 29 %: exactly 29 dropped per side despite 0.29 · 100 < 29 in floating point.
  std::vector<double> hundred;
  for (int i = 0; i < 100; ++i) hundred.push_back(i < 29 ? -1e6 : (i >= 71 ? 1e6 : 1.0));
  EXPECT_DOUBLE_EQ(*trimmed_mean(hundred, 0.29), 1.0);
  // Just below one half keeps the median (odd count) or the middle two (even count).
  EXPECT_DOUBLE_EQ(*trimmed_mean(std::vector<double>{9, 1, 5}, 0.4999999999), 5.0);
  EXPECT_DOUBLE_EQ(*trimmed_mean(std::vector<double>{9, 1, 4, 6}, 0.4999999999), 5.0);
  EXPECT_DOUBLE_EQ(*trimmed_mean(std::vector<double>{3.0}, 0.4), 3.0);
}

TEST(EvalStatistics, TrimFractionOutsideRangeRejected) {
  const std::vector<double> v{1, 2, 3};
  EXPECT_FALSE(trimmed_mean(v, 0.5));
  EXPECT_FALSE(trimmed_mean(v, -0.1));
  EXPECT_FALSE(trimmed_mean(v, std::numeric_limits<double>::quiet_NaN()));
}

}  // namespace
}  // namespace landloc::eval

// SPDX-License-Identifier: MIT
#include "eval/onboard_metrics.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace landloc::eval {
namespace {

TEST(EvalOnboard, RoundPeriodIsTheMedianInterval) {
  std::vector<double> arrivals;
  for (int i = 0; i < 100; ++i) arrivals.push_back(1.5 + 0.048 * i);  // 4 MDs: every 48 ms
  const auto p = round_period_s(arrivals);
  ASSERT_TRUE(p) << p.error();
  EXPECT_NEAR(*p, 0.048, 1e-12);
  // A lost exchange leaves one double interval; the round is still 48 ms.
  arrivals.erase(arrivals.begin() + 50);
  arrivals.push_back(1.5 + 0.048 * 100);
  EXPECT_NEAR(*round_period_s(arrivals), 0.048, 1e-12);
  // An even number of intervals: the mean of the two middle ones.
  EXPECT_NEAR(*round_period_s(std::vector<double>{0.0, 0.040, 0.090}), 0.045, 1e-12);
  EXPECT_NEAR(*round_period_s(std::vector<double>{0.0, 0.096}), 0.096, 1e-15);
}

TEST(EvalOnboard, RoundPeriodRejectsBadArrivals) {
  EXPECT_FALSE(round_period_s(std::vector<double>{}));
  EXPECT_FALSE(round_period_s(std::vector<double>{1.0}));
  EXPECT_FALSE(round_period_s(std::vector<double>{1.0, 1.0}));
  EXPECT_FALSE(round_period_s(std::vector<double>{1.0, 1.1, 1.05}));
  EXPECT_FALSE(round_period_s(std::vector<double>{1.0, std::numeric_limits<double>::quiet_NaN()}));
  EXPECT_FALSE(round_period_s(std::vector<double>{1.0, std::numeric_limits<double>::infinity()}));
}

TEST(EvalOnboard, MeanPowerIsEnergyOverDuration) {
  const auto p = mean_power_w(0.342 * 30.0, 30.0);  // the paper's 342 mW over a 30 s flight
  ASSERT_TRUE(p) << p.error();
  EXPECT_NEAR(*p, 0.342, 1e-12);
  EXPECT_EQ(*mean_power_w(0.0, 1.0), 0.0);
}

TEST(EvalOnboard, MeanPowerRejectsBadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(mean_power_w(1.0, 0.0));
  EXPECT_FALSE(mean_power_w(1.0, -1.0));
  EXPECT_FALSE(mean_power_w(-0.1, 1.0));
  EXPECT_FALSE(mean_power_w(nan, 1.0));
  EXPECT_FALSE(mean_power_w(1.0, nan));
  EXPECT_FALSE(mean_power_w(1.0, std::numeric_limits<double>::infinity()));
}

}  // namespace
}  // namespace landloc::eval

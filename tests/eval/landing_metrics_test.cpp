// SPDX-License-Identifier: MIT
#include "eval/landing_metrics.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace landloc::eval {
namespace {

TEST(EvalLanding, HorizontalDistanceBetweenActualAndAnnounced) {
  // 3-4-5 triangle; the height difference (landed on the floor vs announced 0.1 m) is ignored.
  const auto e = landing_error_m({-2.0, 2.0, 0.0}, {-2.3, 2.4, 0.1});
  ASSERT_TRUE(e) << e.error();
  EXPECT_NEAR(*e, 0.5, 1e-12);
  EXPECT_EQ(*landing_error_m({2.0, -2.0, 0.0}, {2.0, -2.0, 0.0}), 0.0);
}

TEST(EvalLanding, MeanOverAnchorDrones) {
  const std::vector<AnchorLanding> ads{
      {{-2.0, 2.0, 0.0}, {-2.3, 2.4, 0.0}},    // 0.5
      {{2.0, -2.0, 0.0}, {2.0, -2.1, 0.0}},    // 0.1
      {{2.0, 2.0, 0.0}, {2.0, 2.0, 0.0}},      // 0
      {{-2.0, -2.0, 0.0}, {-1.8, -2.0, 0.0}},  // 0.2
  };
  const auto m = mean_landing_error_m(ads);
  ASSERT_TRUE(m) << m.error();
  EXPECT_NEAR(*m, 0.2, 1e-12);
}

TEST(EvalLanding, BadInputIsReportedNotComputed) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(landing_error_m({nan, 0.0, 0.0}, {0.0, 0.0, 0.0}));
  EXPECT_FALSE(
      landing_error_m({0.0, 0.0, 0.0}, {0.0, std::numeric_limits<double>::infinity(), 0.0}));
  EXPECT_TRUE(landing_error_m({0.0, 0.0, nan}, {0.0, 0.0, 0.0}));  // z is not used
  EXPECT_FALSE(mean_landing_error_m(std::vector<AnchorLanding>{}));
  const std::vector<AnchorLanding> ads{{{0, 0, 0}, {0, 0, 0}}, {{0, 0, 0}, {nan, 0, 0}}};
  const auto m = mean_landing_error_m(ads);
  ASSERT_FALSE(m);
  EXPECT_NE(m.error().find("anchor-drone 1"), std::string::npos);
}

}  // namespace
}  // namespace landloc::eval

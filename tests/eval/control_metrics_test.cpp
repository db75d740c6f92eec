// SPDX-License-Identifier: MIT
#include "eval/control_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/eval/synthetic_trajectories.hpp"

namespace landloc::eval {
namespace {

using testing::circle_at;
using testing::kCircleRadiusM;
using testing::sample;

const testing::PositionAt kCircle = [](double t) { return circle_at(t); };

// The drone tracks `flown` in its estimator's frame, which is `offset` away from the world:
// estimate = flown, truth = flown − offset, setpoint = the commanded circle.
Trajectory flown_with_offset(const testing::PositionAt& flown, const Eigen::Vector3d& offset) {
  return sample([&](double t) -> Eigen::Vector3d { return flown(t) - offset; }, flown, kCircle);
}

void expect_c_rmse(const Trajectory& tr, double rmse_3d_m, double rmse_horizontal_m) {
  const auto c = control_rmse(tr, TimeWindow::whole());
  ASSERT_TRUE(c) << c.error();
  EXPECT_NEAR(c->rmse_3d_m, rmse_3d_m, 1e-12);
  EXPECT_NEAR(c->rmse_horizontal_m, rmse_horizontal_m, 1e-12);
  EXPECT_EQ(c->samples, tr.size());
}

TEST(EvalControl, PerfectTrackingWithConstantOffsetHasZeroCRmse) {
  const Eigen::Vector3d offset(0.2, -0.3, 0.05);
  const Trajectory tr = flown_with_offset(kCircle, offset);  // truth + offset = setpoint
  expect_c_rmse(tr, 0.0, 0.0);
  EXPECT_NEAR((control_rmse(tr, TimeWindow::whole())->shift.shift_m - offset).norm(), 0.0, 1e-12);
  // The same flight has an l-RMSE of the whole offset.
  EXPECT_NEAR(localization_rmse(tr, TimeWindow::whole())->rmse_3d_m, offset.norm(), 1e-12);
}

TEST(EvalControl, RadiusErrorGivesItsSize) {
  // Flown radius 1.5 + 0.1 m, in phase: every sample is 0.1 m off the commanded circle.
  const Trajectory tr = flown_with_offset(
      [](double t) { return circle_at(t, kCircleRadiusM + 0.1); }, {0.3, 0.1, 0.0});
  expect_c_rmse(tr, 0.1, 0.1);
}

TEST(EvalControl, RadiusErrorWithLagMatchesTheChord) {
  // Flown radius r = R − 0.08 m lagging the setpoint by φ = 0.1 rad: the distance between the two
  // points is the same at every sample, sqrt(R² + r² − 2 R r cos φ).
  const double r = kCircleRadiusM - 0.08;
  const double phi = 0.1;
  const Trajectory tr =
      flown_with_offset([&](double t) { return circle_at(t, r, -phi); }, {-0.4, 0.25, 0.0});
  const double expected =
      std::sqrt(kCircleRadiusM * kCircleRadiusM + r * r - 2 * kCircleRadiusM * r * std::cos(phi));
  expect_c_rmse(tr, expected, expected);
  EXPECT_GT(expected, 0.15);  // larger than the radius error alone
}

TEST(EvalControl, HeightErrorCountsIn3dOnly) {
  const Trajectory tr = flown_with_offset(
      [](double t) -> Eigen::Vector3d { return circle_at(t) + Eigen::Vector3d(0, 0, -0.07); },
      {0.1, 0.1, 0.0});
  expect_c_rmse(tr, 0.07, 0.0);
}

TEST(EvalControl, GivenShiftIsUsedAsIs) {
  const Trajectory tr = flown_with_offset(kCircle, {0.2, 0.0, 0.0});
  const auto right = control_rmse_with_shift(tr, TimeWindow::whole(), {0.2, 0.0, 0.0});
  ASSERT_TRUE(right);
  EXPECT_NEAR(right->rmse_3d_m, 0.0, 1e-12);
  const auto wrong = control_rmse_with_shift(tr, TimeWindow::whole(), {0.0, 0.0, 0.0});
  ASSERT_TRUE(wrong);
  EXPECT_NEAR(wrong->rmse_3d_m, 0.2, 1e-12);
  EXPECT_NEAR(wrong->shift.norm_m, 0.0, 1e-12);
}

TEST(EvalControl, BadInputIsReportedNotComputed) {
  Trajectory tr = flown_with_offset(kCircle, {0.2, 0.0, 0.0});
  EXPECT_FALSE(control_rmse_with_shift(tr, TimeWindow::whole(),
                                       {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0}));
  EXPECT_FALSE(control_rmse(tr, {31.0, 32.0}));
  EXPECT_FALSE(control_rmse(tr, TimeWindow::whole(), -0.1));
  tr.setpoint_m[42].x() = std::numeric_limits<double>::quiet_NaN();
  const auto c = control_rmse(tr, TimeWindow::whole());
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().find("setpoint"), std::string::npos);
  EXPECT_TRUE(control_rmse(tr, {1.0, 30.0}));  // the NaN lies before this window
  tr.estimate_m.pop_back();
  EXPECT_FALSE(control_rmse(tr, {1.0, 30.0}));
}

}  // namespace
}  // namespace landloc::eval

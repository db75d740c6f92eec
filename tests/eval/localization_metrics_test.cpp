// SPDX-License-Identifier: MIT
#include "eval/localization_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "tests/eval/synthetic_trajectories.hpp"

namespace landloc::eval {
namespace {

using testing::circle_at;
using testing::sample;

const testing::PositionAt kCircle = [](double t) { return circle_at(t); };

Trajectory offset_circle(const Eigen::Vector3d& offset) {
  return sample(
      kCircle, [offset](double t) -> Eigen::Vector3d { return circle_at(t) + offset; }, kCircle);
}

TEST(EvalLocalization, ConstantOffsetGivesItsNormAndIsTheShift) {
  const Eigen::Vector3d offset(0.12, -0.09, 0.04);  // 3D norm 0.155, horizontal 0.15
  const Trajectory tr = offset_circle(offset);
  const auto l = localization_rmse(tr, TimeWindow::whole());
  ASSERT_TRUE(l) << l.error();
  EXPECT_NEAR(l->rmse_3d_m, offset.norm(), 1e-12);
  EXPECT_NEAR(l->rmse_horizontal_m, 0.15, 1e-12);
  EXPECT_EQ(l->samples, 3001u);
  const auto s = shift_vector(tr, TimeWindow::whole());
  ASSERT_TRUE(s) << s.error();
  EXPECT_NEAR((s->shift_m - offset).norm(), 0.0, 1e-12);
  EXPECT_NEAR(s->norm_m, offset.norm(), 1e-12);
  EXPECT_EQ(s->samples, 3001u);
}

TEST(EvalLocalization, SinusoidalErrorHasRmsAmplitudeOverRootTwo) {
  // x error 0.2·sin(2π t), whole periods in 10 s: RMS 0.2/√2; the shift averages it away.
  const Trajectory tr = sample(
      kCircle,
      [](double t) -> Eigen::Vector3d {
        return circle_at(t) + Eigen::Vector3d(0.2 * std::sin(2 * std::numbers::pi * t), 0, 0);
      },
      kCircle, 10.0);
  const auto l = localization_rmse(tr, {0.0, 9.995});  // 1000 samples = 10 whole periods
  ASSERT_TRUE(l);
  EXPECT_NEAR(l->rmse_3d_m, 0.2 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(l->rmse_horizontal_m, l->rmse_3d_m, 1e-12);
  const auto s = shift_vector(tr, {0.0, 9.995}, 0.0);
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->norm_m, 0.0, 1e-12);
}

TEST(EvalLocalization, VerticalErrorCountsIn3dOnly) {
  const Trajectory tr = offset_circle({0.0, 0.0, 0.3});
  const auto l = localization_rmse(tr, TimeWindow::whole());
  ASSERT_TRUE(l);
  EXPECT_NEAR(l->rmse_3d_m, 0.3, 1e-12);
  EXPECT_NEAR(l->rmse_horizontal_m, 0.0, 1e-12);
}

TEST(EvalLocalization, TrimmedShiftIgnoresOutliersThePlainMeanDoesNot) {
  // Offset (0.1, 0.2, 0) plus a 2 m x-spike on 5 % of the samples (every 20th, e.g. NLOS bursts).
  const Eigen::Vector3d offset(0.1, 0.2, 0.0);
  Trajectory tr = offset_circle(offset);
  std::size_t spikes = 0;
  for (std::size_t k = 0; k < tr.size(); k += 20, ++spikes) tr.estimate_m[k].x() += 2.0;
  const auto trimmed = shift_vector(tr, TimeWindow::whole(), 0.10);
  ASSERT_TRUE(trimmed);
  EXPECT_NEAR((trimmed->shift_m - offset).norm(), 0.0, 1e-12);
  const auto plain = shift_vector(tr, TimeWindow::whole(), 0.0);
  ASSERT_TRUE(plain);
  EXPECT_NEAR(plain->shift_m.x(),
              0.1 + 2.0 * static_cast<double>(spikes) / static_cast<double>(tr.size()), 1e-12);
  EXPECT_GT(plain->shift_m.x() - offset.x(), 0.09);
}

TEST(EvalLocalization, WindowRestrictsTheSamples) {
  // Offset 0.5 m during the first 10 s, 0.1 m after: the window [15, 30] sees only 0.1 m.
  const Trajectory tr = sample(
      kCircle,
      [](double t) -> Eigen::Vector3d {
        return circle_at(t) + Eigen::Vector3d(t < 10.0 ? 0.5 : 0.1, 0, 0);
      },
      kCircle);
  const auto late = localization_rmse(tr, {15.0, 30.0});
  ASSERT_TRUE(late);
  EXPECT_NEAR(late->rmse_3d_m, 0.1, 1e-12);
  EXPECT_EQ(late->samples, 1501u);
  const auto all = localization_rmse(tr, TimeWindow::whole());
  EXPECT_GT(all->rmse_3d_m, 0.2);
}

TEST(EvalLocalization, BadInputIsReportedNotComputed) {
  Trajectory tr = offset_circle({0.1, 0, 0});
  EXPECT_FALSE(localization_rmse(tr, {40.0, 50.0}));
  EXPECT_FALSE(shift_vector(tr, {40.0, 50.0}));
  EXPECT_FALSE(shift_vector(tr, TimeWindow::whole(), 0.5));
  tr.estimate_m[100].y() = std::numeric_limits<double>::quiet_NaN();
  const auto l = localization_rmse(tr, TimeWindow::whole());
  ASSERT_FALSE(l);
  EXPECT_NE(l.error().find("estimate"), std::string::npos);
  EXPECT_FALSE(shift_vector(tr, TimeWindow::whole()));
  tr.truth_m.pop_back();
  EXPECT_FALSE(localization_rmse(tr, {2.0, 3.0}));
}

}  // namespace
}  // namespace landloc::eval

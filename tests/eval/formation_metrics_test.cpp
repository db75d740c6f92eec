// SPDX-License-Identifier: MIT
#include "eval/formation_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "tests/eval/synthetic_trajectories.hpp"

namespace landloc::eval {
namespace {

using testing::circle_at;
using testing::sample;

Trajectory truth_only(const testing::PositionAt& truth, double duration_s = testing::kFlightS) {
  return sample(truth, truth, truth, duration_s);
}

// n MDs evenly spaced on the paper's circle, all flying it together, plus a common drift.
std::vector<Trajectory> rotating_formation(int n, const Eigen::Vector3d& drift_mps) {
  std::vector<Trajectory> mds;
  for (int i = 0; i < n; ++i) {
    const double phase = 2.0 * std::numbers::pi * i / n;
    mds.push_back(truth_only([=](double t) -> Eigen::Vector3d {
      return circle_at(t, testing::kCircleRadiusM, phase) + drift_mps * t;
    }));
  }
  return mds;
}

// Four MDs on the corners of a 1 m square, the square scaled by 1 + alpha·t about its centre.
constexpr double kAlphaPerS = 0.01;
std::vector<Trajectory> stretching_square() {
  std::vector<Trajectory> mds;
  for (const auto& [x, y] : {std::pair{0.5, 0.5}, {-0.5, 0.5}, {-0.5, -0.5}, {0.5, -0.5}}) {
    mds.push_back(truth_only(
        [x, y](double t) -> Eigen::Vector3d {
          return Eigen::Vector3d(1.0, -1.0, 0.8) +
                 (1.0 + kAlphaPerS * t) * Eigen::Vector3d(x, y, 0.0);
        },
        10.0));
  }
  return mds;
}

TEST(EvalFormation, RigidMotionHasZeroError) {
  for (const int n : {4, 8}) {
    const auto mds = rotating_formation(n, {0.05, -0.02, 0.01});
    const auto r = relative_distance_error(mds, TimeWindow::whole());
    ASSERT_TRUE(r) << r.error();
    EXPECT_NEAR(r->mean_abs_error_m, 0.0, 1e-12);
    EXPECT_NEAR(r->max_relative_error_pct, 0.0, 1e-9);
    EXPECT_EQ(r->pairs, static_cast<std::size_t>(n * (n - 1) / 2));
    EXPECT_EQ(r->samples_per_pair, 3000u);
  }
}

TEST(EvalFormation, StretchGivesKnownErrors) {
  // d_ij(t) = (1 + αt)·d_ij(0): e = α t d_ij(0), r = α t. Samples t_k = k/100, k = 1..1000.
  const auto mds = stretching_square();
  const auto r = relative_distance_error(mds, TimeWindow::whole());
  ASSERT_TRUE(r) << r.error();
  const double mean_t = 5.005;
  const double mean_d0 = (4.0 * 1.0 + 2.0 * std::sqrt(2.0)) / 6.0;  // 4 sides, 2 diagonals
  EXPECT_NEAR(r->mean_relative_error_pct, 100.0 * kAlphaPerS * mean_t, 1e-9);
  EXPECT_NEAR(r->mean_abs_error_m, kAlphaPerS * mean_t * mean_d0, 1e-12);
  EXPECT_NEAR(r->max_relative_error_pct, 100.0 * kAlphaPerS * 10.0, 1e-9);
  EXPECT_NEAR(r->max_abs_error_m, kAlphaPerS * 10.0 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(r->pairs, 6u);
  EXPECT_EQ(r->samples_per_pair, 1000u);
}

TEST(EvalFormation, ReferenceIsTheWindowStart) {
  // From t0 = 5 s: r(t) = α(t − 5)/(1 + 5α); t = 5.01..10, mean (t − 5) = 2.505 s.
  const auto r = relative_distance_error(stretching_square(), {5.0, 10.0});
  ASSERT_TRUE(r) << r.error();
  EXPECT_NEAR(r->mean_relative_error_pct, 100.0 * kAlphaPerS * 2.505 / (1.0 + 5.0 * kAlphaPerS),
              1e-9);
  EXPECT_EQ(r->samples_per_pair, 500u);
}

TEST(EvalFormation, BadInputIsReportedNotComputed) {
  const auto mds = stretching_square();
  EXPECT_FALSE(relative_distance_error(std::span(mds).first(1), TimeWindow::whole()));
  EXPECT_FALSE(relative_distance_error(std::vector<Trajectory>{}, TimeWindow::whole()));
  EXPECT_FALSE(relative_distance_error(mds, {5.0, 5.0}));  // one sample: no comparison
  EXPECT_FALSE(relative_distance_error(mds, {20.0, 30.0}));

  auto shifted = mds;  // drone 2 sampled 5 ms later
  for (double& t : shifted[2].t_s) t += 0.005;
  const auto times = relative_distance_error(shifted, {1.0, 2.0});
  ASSERT_FALSE(times);
  EXPECT_NE(times.error().find("mission-drone 2"), std::string::npos);

  auto shorter = mds;  // drone 1 stops early
  shorter[1] = truth_only([](double) -> Eigen::Vector3d { return {-0.5, 0.5, 0.8}; }, 5.0);
  EXPECT_FALSE(relative_distance_error(shorter, TimeWindow::whole()));

  auto coincident = mds;
  coincident[3] = coincident[0];
  EXPECT_NE(relative_distance_error(coincident, TimeWindow::whole()).error().find("same position"),
            std::string::npos);

  auto nan = mds;
  nan[1].truth_m[50].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(relative_distance_error(nan, TimeWindow::whole()));
  EXPECT_TRUE(relative_distance_error(nan, {1.0, 10.0}));
  nan[1].estimate_m[500].x() = std::numeric_limits<double>::quiet_NaN();  // estimate is not used
  EXPECT_TRUE(relative_distance_error(nan, {1.0, 10.0}));
}

}  // namespace
}  // namespace landloc::eval

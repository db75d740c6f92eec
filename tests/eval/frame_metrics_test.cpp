// SPDX-License-Identifier: MIT
#include "eval/frame_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "sim/random.hpp"

namespace landloc::eval {
namespace {

// An MD flying a 1.5 m circle at 1 m, 100 Hz; its estimate is the truth seen in a frame turned by
// `yaw` and shifted by `offset`, plus white noise of σ per axis.
Trajectory circle_in_frame(double yaw, const Eigen::Vector3d& offset, double sigma, sim::Rng& rng) {
  Trajectory t;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (int k = 0; k < 3000; ++k) {
    const double s = 0.01 * k, a = 0.63 * s;
    const Eigen::Vector3d x(1.5 * std::cos(a), 1.5 * std::sin(a), 1.0);
    t.t_s.push_back(s);
    t.truth_m.push_back(x);
    t.estimate_m.push_back(R * x + offset + Eigen::Vector3d(rng.normal(0, sigma), rng.normal(0, sigma), rng.normal(0, sigma)));
    t.setpoint_m.push_back(x);
  }
  return t;
}

TEST(FrameMetrics, AlignmentRemovesAFrameRotationAndShiftButNotTheNoise) {
  sim::Rng rng(1);
  const double sigma = 0.05;
  std::vector<Trajectory> t = {circle_in_frame(0.1, {0.3, -0.2, 0.05}, sigma, rng),
                               circle_in_frame(0.1, {0.3, -0.2, 0.05}, sigma, rng)};
  const std::vector<TimeWindow> w = {{5.0, 25.0}, {0.0, 29.0}};
  const auto a = best_rigid_alignment(t, w);
  ASSERT_TRUE(a) << a.error();
  EXPECT_NEAR(a->yaw_rad, -0.1, 2e-3);
  // What is left is the noise: √3 σ in 3D.
  EXPECT_NEAR(a->aligned_rmse_m, std::sqrt(3.0) * sigma, 0.003);
  EXPECT_EQ(a->samples, 2001u + 2901u);
  // The unaligned error is far larger (the frame's 0.36 m shift and 0.1 rad turn).
  double sq = 0;
  for (size_t k = 0; k < t[0].size(); ++k) sq += (t[0].estimate_m[k] - t[0].truth_m[k]).squaredNorm();
  EXPECT_GT(std::sqrt(sq / static_cast<double>(t[0].size())), 3 * a->aligned_rmse_m);
}

TEST(FrameMetrics, AnAlignedFrameIsLeftAlone) {
  sim::Rng rng(2);
  const auto a = best_rigid_alignment({circle_in_frame(0.0, Eigen::Vector3d::Zero(), 0.0, rng)}, {TimeWindow{}});
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->yaw_rad, 0.0, 1e-9);
  EXPECT_LT(a->translation_m.norm(), 1e-9);
  EXPECT_LT(a->aligned_rmse_m, 1e-9);
}

TEST(FrameMetrics, DegenerateInputIsAnError) {
  Trajectory still;
  for (int k = 0; k < 10; ++k) {
    still.t_s.push_back(k);
    still.truth_m.push_back(Eigen::Vector3d(1, 2, 1));
    still.estimate_m.push_back(Eigen::Vector3d(1.1, 2, 1));
    still.setpoint_m.push_back(Eigen::Vector3d(1, 2, 1));
  }
  EXPECT_FALSE(best_rigid_alignment({still}, {TimeWindow{}}));              // no heading to fit
  EXPECT_FALSE(best_rigid_alignment({still}, {TimeWindow{100.0, 200.0}}));  // no sample in the window
  EXPECT_FALSE(best_rigid_alignment({still}, {}));                          // windows do not match
}

TEST(FrameMetrics, AnchorFrameErrorIsTheRmsOverAnchors) {
  const std::vector<AnchorPlacement> a = {{{0, 0, 0}, {0.03, 0.04, 0}}, {{2, 0, 0}, {2, 0, 0}}};
  const auto e = anchor_frame_error_m(a);
  ASSERT_TRUE(e);
  EXPECT_NEAR(*e, std::sqrt(0.05 * 0.05 / 2), 1e-12);
  EXPECT_FALSE(anchor_frame_error_m({}));
}

}  // namespace
}  // namespace landloc::eval

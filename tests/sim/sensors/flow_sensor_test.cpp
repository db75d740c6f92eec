// SPDX-License-Identifier: MIT
#include "sim/sensors/flow_sensor.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace landloc::sim {
namespace {

TEST(FlowSensor, MeanIsTheFlowModelWithTheScaleError) {
  FlowSensorParams p;
  p.scale_error = 0.04;
  FlowSensor flow(p, Rng::stream(21, {1}));
  const Eigen::Vector3d v(0.5, -0.3, 0.1), w(0.2, -0.1, 0.3);
  const double z = 0.8, roll = 10.0 * M_PI / 180.0;
  const Eigen::Quaterniond att(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  // REFERENCE.md §4: n = dt·Npix/θpix·(v·R22/z ∓ ω), ×(1 + scale error).
  const double k = 1.04 * 0.01 * 35.0 / 0.71674;
  const double expect_x = k * (0.5 * std::cos(roll) / z + 0.1);
  const double expect_y = k * (-0.3 * std::cos(roll) / z + 0.2);
  const int n = 20000;
  double sx = 0, sy = 0, sxx = 0;
  for (int i = 0; i < n; ++i) {
    const auto m = flow.measure(v, z, att, w);
    ASSERT_TRUE(m);
    EXPECT_NEAR(m->dpixel_x * 10.0f, std::round(m->dpixel_x * 10.0f), 1e-3f);  // whole raw counts (0.1)
    EXPECT_FLOAT_EQ(m->dt_s, 0.01f);
    EXPECT_FLOAT_EQ(m->std_px, 0.135f);  // the real Flow deck's measured σ (flow_sensor.hpp)
    sx += m->dpixel_x;
    sy += m->dpixel_y;
    sxx += (m->dpixel_x - expect_x) * (m->dpixel_x - expect_x);
  }
  // The mean to ±0.01 px (the carried remainder keeps it exact up to the noise walk).
  EXPECT_NEAR(sx / n, expect_x, 0.01);
  EXPECT_NEAR(sy / n, expect_y, 0.01);
  // Per reading: the 0.135 px noise plus twice the variance of a remainder uniform over ±0.05 px.
  EXPECT_NEAR(std::sqrt(sxx / n), std::sqrt(0.135 * 0.135 + 2.0 * 0.01 / 12.0), 0.01);
}

TEST(FlowSensor, WholeCountsCarryTheRemainderSoTheSumTracksTheMotion) {
  FlowSensorParams p;
  p.scale_error = 0.0;
  p.noise_px = 0.0;
  FlowSensor flow(p, Rng(24));
  const Eigen::Vector3d v(0.137, 0, 0), w(0, 0, 0);
  const double per_reading = 0.01 * 35.0 / 0.71674 * 0.137 / 0.8;  // 0.8363 px
  double sum = 0;
  for (int i = 1; i <= 1000; ++i) {
    sum += flow.measure(v, 0.8, Eigen::Quaterniond::Identity(), w)->dpixel_x;
    ASSERT_LE(std::abs(sum - i * per_reading), 0.05 + 1e-6) << i;  // within half a raw count
  }
}

TEST(FlowSensor, ScaleErrorIsDrawnPerDrone) {
  const FlowSensorParams p;  // σ = 3 %
  double s = 0, ss = 0;
  const int n = 2000;
  for (uint64_t k = 0; k < n; ++k) {
    const double e = FlowSensor(p, Rng::stream(22, {k})).scale_error();
    s += e;
    ss += e * e;
  }
  EXPECT_NEAR(s / n, 0.0, 0.003);
  EXPECT_NEAR(std::sqrt(ss / n), 0.03, 0.003);
}

TEST(FlowSensor, NoDataTooLowWithTheMotorsOffOrOverATexturelessFloor) {
  FlowSensor flow(FlowSensorParams{}, Rng(23));
  const Eigen::Vector3d v(0.2, 0, 0), w(0, 0, 0);
  const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();
  EXPECT_FALSE(flow.measure(v, 0.09, level, w));
  EXPECT_TRUE(flow.measure(v, 0.09, level, w, /*motors_running=*/true));
  EXPECT_TRUE(flow.measure(v, 0.11, level, w));
  flow.set_textured_floor(false);
  EXPECT_FALSE(flow.measure(v, 0.8, level, w));
  flow.set_textured_floor(true);
  EXPECT_TRUE(flow.measure(v, 0.8, level, w));
  // A drone resting on the floor gets nothing either.
  EXPECT_FALSE(flow.measure(Quadrotor(QuadrotorParams{}, Rng(1))));
}

}  // namespace
}  // namespace landloc::sim

namespace landloc::sim {
namespace {

// Below the focus height with the motors running, a still drone's deck reports a correlated error
// of σ near_ground_error_sigma_px: the floored estimator reads it as motion (README "Checked
// against real data": 5.0 cm per axis per episode on the UTIL flights).
TEST(FlowSensor, NearTheGroundWithTheMotorsRunningAStillDroneSeesACorrelatedError) {
  FlowSensorParams p;
  p.integer_counts = false;
  p.noise_px = 0.0;
  p.scale_error = 0.0;
  const Eigen::Vector3d still(0, 0, 0);
  const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();
  double ss = 0, lag = 0, prev = 0, episode_sum_ss = 0;
  int n = 0;
  constexpr int kEpisodes = 400, kReadings = 90;  // ≈ 0.9 s each, like the real ones
  for (int e = 0; e < kEpisodes; ++e) {
    FlowSensor flow(p, Rng::stream(31, {static_cast<uint64_t>(e)}));
    double sum = 0;
    for (int k = 0; k < kReadings; ++k) {
      const auto m = flow.measure(still, 0.02, level, still, true);
      ASSERT_TRUE(m);
      ss += m->dpixel_x * m->dpixel_x;
      if (k > 0) lag += m->dpixel_x * prev;
      prev = m->dpixel_x;
      sum += m->dpixel_x;
      ++n;
    }
    episode_sum_ss += sum * sum;
    EXPECT_FALSE(flow.measure(still, 0.02, level, still, false));  // motors off: nothing, the episode ends
  }
  const double sigma = std::sqrt(ss / n);
  EXPECT_NEAR(sigma, 1.1, 0.05);
  EXPECT_NEAR(lag / ss, std::exp(-0.01 / 0.03), 0.05);
  // As displacement at the floored 0.1 m: 0.1·θpix/Npix per unit.
  const double motion_rms = std::sqrt(episode_sum_ss / kEpisodes) * 0.1 * 0.71674 / 35.0;
  EXPECT_NEAR(motion_rms, 0.050, 0.008);  // the real episodes: 5.0 cm RMS per axis
}

}  // namespace
}  // namespace landloc::sim

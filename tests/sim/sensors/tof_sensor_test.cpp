// SPDX-License-Identifier: MIT
#include "sim/sensors/tof_sensor.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace landloc::sim {
namespace {

struct Stats {
  double mean = 0, sd = 0;
  float reported_std = 0;
};

Stats read_many(TofSensor& tof, double z, const Eigen::Quaterniond& att, int n) {
  double s = 0, ss = 0;
  Stats out;
  for (int i = 0; i < n; ++i) {
    const auto m = tof.measure(z, att);
    EXPECT_TRUE(m);
    if (!m) return out;
    s += m->distance_m;
    ss += double(m->distance_m) * m->distance_m;
    out.reported_std = m->std_m;
  }
  out.mean = s / n;
  out.sd = std::sqrt(ss / n - out.mean * out.mean);
  return out;
}

TEST(TofSensor, NoiseFollowsTheDistanceModel) {
  TofSensor tof(TofSensorParams{}, Rng::stream(31, {1}));
  for (const double d : {1.0, 3.0, 3.8}) {
    const double sigma = 0.0025 * (1.0 + std::exp(2.92 * (d - 2.5)));  // REFERENCE.md §4
    const Stats st = read_many(tof, d, Eigen::Quaterniond::Identity(), 20000);
    // Whole millimetres add (1 mm)²/12 of variance.
    EXPECT_NEAR(st.sd, std::sqrt(sigma * sigma + 1e-6 / 12.0), 0.03 * sigma) << d;
    EXPECT_NEAR(st.mean, d, 4.0 * sigma / std::sqrt(20000.0) + 1e-4) << d;
    EXPECT_NEAR(st.reported_std, sigma, 1e-6 * sigma + 1e-9) << d;
  }
}

TEST(TofSensor, NothingBeyondFourMetres) {
  TofSensor tof(TofSensorParams{}, Rng(32));
  const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();
  EXPECT_TRUE(tof.measure(3.99, level));
  EXPECT_FALSE(tof.measure(4.01, level));
  // 3.8 m up at 25° of tilt is 4.19 m along the beam.
  EXPECT_FALSE(tof.measure(3.8, Eigen::Quaterniond(Eigen::AngleAxisd(25.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()))));
  // Upside down the beam misses the floor.
  EXPECT_FALSE(tof.measure(1.0, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))));
}

TEST(TofSensor, TiltLengthensTheReading) {
  TofSensor tof(TofSensorParams{}, Rng::stream(33, {1}));
  const double tilt = 20.0 * M_PI / 180.0;
  const Eigen::Quaterniond att(Eigen::AngleAxisd(tilt, Eigen::Vector3d(1, 1, 0).normalized()) *
                               Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  const Stats st = read_many(tof, 1.0, att, 20000);
  EXPECT_NEAR(st.mean, 1.0 / std::cos(tilt), 1e-4);  // 1.0642 m, σ of the mean 0.02 mm
  EXPECT_GT(st.mean, 1.06);
}

TEST(TofSensor, ReadsAboutZeroOnTheFloor) {
  TofSensor tof(TofSensorParams{}, Rng(34));
  const auto m = tof.measure(Quadrotor(QuadrotorParams{}, Rng(1)));
  ASSERT_TRUE(m);
  EXPECT_GE(m->distance_m, 0.0f);
  EXPECT_LT(m->distance_m, 0.01f);
}

}  // namespace
}  // namespace landloc::sim

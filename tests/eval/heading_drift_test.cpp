// SPDX-License-Identifier: MIT
// The hand-placed heading error and the gyro heading drift, on the real UTIL logs and on a
// simulated one: the first sets sim::MissionConfig::placement_yaw_sigma_rad, the second checks
// the simulated IMU's residual gyro bias (sim/sensors/imu.hpp, 0.1 °/s per axis).
#include "eval/heading_drift.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "io/sim_log/sim_usd_log.hpp"
#include "io/usd_log_reader.hpp"
#include "sim/mission.hpp"

namespace landloc::eval {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const std::string kUtil = std::string(LANDLOC_SHARED_DATA) + "/util/";

HeadingStats real(const std::string& log) {
  const auto read = io::read_usd_log_file(kUtil + log);
  EXPECT_TRUE(read.ok()) << read.error.message;
  const HeadingStats h = heading_stats(read.log);
  EXPECT_TRUE(h.error.empty()) << h.error;
  return h;
}

TEST(HeadingDrift, HandPlacedHeadingsOfTheRealDronesSetTheSimulatedPlacementError) {
  const HeadingStats a = real("twr-static-0607-log00/log00");
  const HeadingStats b = real("tdoa3-flight-0425-traj13/0425-traj13");
  const HeadingStats c = real("tdoa2-flight-0425-traj1/0425-traj1");
  EXPECT_NEAR(a.rest_yaw_rad / kDeg, -1.11, 0.15);
  EXPECT_NEAR(b.rest_yaw_rad / kDeg, -0.79, 0.15);
  EXPECT_NEAR(c.rest_yaw_rad / kDeg, -2.54, 0.15);
  const double rms = std::sqrt((a.rest_yaw_rad * a.rest_yaw_rad + b.rest_yaw_rad * b.rest_yaw_rad +
                                c.rest_yaw_rad * c.rest_yaw_rad) / 3.0);
  ::testing::Test::RecordProperty("rest_yaw_rms_deg", std::to_string(rms / kDeg));
  // The simulator draws each hand-placed drone's heading error from N(0, this RMS).
  ::testing::Test::RecordProperty("rest_yaw_deg", std::to_string(a.rest_yaw_rad / kDeg) + " " +
                                  std::to_string(b.rest_yaw_rad / kDeg) + " " + std::to_string(c.rest_yaw_rad / kDeg));
  EXPECT_NEAR(sim::MissionConfig{}.placement_yaw_sigma_rad, rms, 0.15 * kDeg);
}

TEST(HeadingDrift, RealGyroHeadingDriftsAtTheRateTheSimulatedBiasAssumes) {
  const HeadingStats a = real("twr-static-0607-log00/log00");
  const HeadingStats b = real("tdoa3-flight-0425-traj13/0425-traj13");
  const HeadingStats c = real("tdoa2-flight-0425-traj1/0425-traj1");
  std::string rates;
  for (const HeadingStats* h : {&a, &b, &c}) {
    EXPECT_GT(h->span_s, 40.0);
    rates += std::to_string(h->drift_rate_rad_s() / kDeg) + " ";
    // Measured +0.003 (static), −0.015 and −0.095 °/s (flights); the simulated residual gyro bias
    // is N(0, 0.1 °/s) per axis: the flights sit within one σ of it.
    EXPECT_LT(std::abs(h->drift_rate_rad_s()), 0.15 * kDeg);
    EXPECT_LT(h->max_abs_drift_rad, 6.0 * kDeg);
  }
  ::testing::Test::RecordProperty("drift_rate_deg_s", rates);
  EXPECT_GT(std::abs(c.drift_rate_rad_s()), 0.03 * kDeg);  // it does drift in flight
}

TEST(HeadingDrift, ASimulatedDroneStartsWithItsDrawnHeadingErrorAndDriftsAlike) {
  sim::MissionConfig cfg;
  cfg.system = sim::System::IdealLanding;
  cfg.circle_duration_s = 20.0;
  cfg.record_md_sensors = true;
  const sim::MissionResult r = sim::run_mission(cfg);
  ASSERT_TRUE(r.error.empty()) << r.error;
  double sum_sq = 0.0;
  for (const auto& md : r.mds) {
    const HeadingStats h = heading_stats(io::usd_log_of(md.sensors, md.range_log));
    ASSERT_TRUE(h.error.empty()) << h.error;
    EXPECT_LT(std::abs(h.rest_yaw_rad), 4.0 * cfg.placement_yaw_sigma_rad);
    EXPECT_GT(std::abs(h.rest_yaw_rad), 1e-4);  // not exactly 0: the error is drawn
    EXPECT_LT(std::abs(h.drift_rate_rad_s()), 0.4 * kDeg);
    sum_sq += h.rest_yaw_rad * h.rest_yaw_rad;
  }
  ::testing::Test::RecordProperty("sim_rest_yaw_rms_deg", std::to_string(std::sqrt(sum_sq / 4) / kDeg));
}

}  // namespace
}  // namespace landloc::eval

// SPDX-License-Identifier: MIT
// A Crazyflie's heading against the mocap: where it points when put down by hand (before take-off
// its EKF starts at yaw 0, so the mocap heading at rest is its initial heading error), and how far
// the gyro-integrated heading walks off the mocap one over the log (what an anchor-drone flying on
// IMU and flow alone accumulates: the flow cannot observe yaw). The numbers the simulator's hand
// placement (sim::MissionConfig::placement_yaw_sigma_rad) and gyro bias (sim/sensors/imu.hpp)
// are checked against. Measured alike on a real log and a simulated one.
#pragma once

#include <string>

#include "io/usd_log.hpp"

namespace landloc::eval {

struct HeadingStats {
  std::string error;
  double rest_yaw_rad = 0;            // median mocap heading over the first rest_window_s of the log
  double span_s = 0;                  // over which the gyro was integrated
  double gyro_heading_drift_rad = 0;  // (integrated gyro heading − mocap heading), change over span_s
  double max_abs_drift_rad = 0;       // the largest |drift| anywhere in the span
  double drift_rate_rad_s() const { return span_s > 0 ? gyro_heading_drift_rad / span_s : 0.0; }
};

// Needs estPose (locSrv.qx … qw) and estGyroscope (gyro.z, deg/s; x, y for the tilt coupling).
// The world yaw rate is the gyro vector rotated by the mocap attitude (z row), so tilt in flight
// does not read as drift.
// rest_window_s: the UTIL logs start 1.3 s before lift-off and the motors spin up after ≈ 0.2 s,
// turning the drone on the floor by 3–4° (the gyro sees that, so an EKF follows it): the hand
// placement is the heading before that.
HeadingStats heading_stats(const io::UsdLog& log, double rest_window_s = 0.1);

}  // namespace landloc::eval

// SPDX-License-Identifier: MIT
// The Flow deck v2's VL53L1x time-of-flight ranger: distance along the body −z axis to the floor,
// d = z / R22 for a flat floor (so tilt lengthens it as z/cos(tilt)), at ~40 Hz, with the noise
// the Crazyflie's estimator assumes, σ(d) = 0.0025·(1 + exp(2.92·(d − 2.5))) m (REFERENCE.md §4),
// reported in whole millimetres as the chip does, and nothing beyond its 4 m range.
#pragma once

#include <optional>

#include <Eigen/Geometry>

#include "core/estimation/ekf/measurements.hpp"
#include "sim/random.hpp"
#include "sim/vehicle/quadrotor.hpp"

namespace landloc::sim {

struct TofSensorParams {
  double rate_hz = 40.0;      // REFERENCE.md §4
  double max_range_m = 4.0;   // VL53L1x long-distance mode, 4 m (data sheet)
  double sigma_base_m = 0.0025;  // REFERENCE.md §4 noise model constants
  double sigma_growth_per_m = 2.92;
  double sigma_knee_m = 2.5;
  bool millimetre_counts = true;
};

class TofSensor {
 public:
  TofSensor(const TofSensorParams& params, Rng rng);

  // One reading; nothing if the true distance exceeds max_range_m or the sensor does not face
  // the floor (R22 ≤ 0).
  std::optional<est::TofMeasurement> measure(double height_m, const Eigen::Quaterniond& attitude);
  std::optional<est::TofMeasurement> measure(const Quadrotor& q) {
    return measure(q.height_above_floor_m(), q.state().attitude);
  }

  double sigma_m(double distance_m) const;  // the noise model at a true distance
  double period_s() const { return 1.0 / params_.rate_hz; }
  const TofSensorParams& params() const { return params_; }

 private:
  TofSensorParams params_;
  Rng rng_;
};

}  // namespace landloc::sim

// SPDX-License-Identifier: MIT
// Synthetic trajectories with known answers for the eval/ tests.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <functional>

#include "eval/trajectory.hpp"

namespace landloc::eval::testing {

using PositionAt = std::function<Eigen::Vector3d(double t_s)>;

// The paper's MD circle (REFERENCE.md §1): radius 1.5 m, 0.95 m/s, 0.8 m high, 30 s.
inline constexpr double kCircleRadiusM = 1.5;
inline constexpr double kCircleSpeedMps = 0.95;
inline constexpr double kCircleHeightM = 0.8;
inline constexpr double kFlightS = 30.0;
inline constexpr double kRateHz = 100.0;

inline Eigen::Vector3d circle_at(double t_s, double radius_m = kCircleRadiusM,
                                 double phase_rad = 0.0) {
  const double angle = kCircleSpeedMps / kCircleRadiusM * t_s + phase_rad;
  return {radius_m * std::cos(angle), radius_m * std::sin(angle), kCircleHeightM};
}

// Samples k = 0 … duration·rate (inclusive) at t = k / rate.
inline Trajectory sample(const PositionAt& truth, const PositionAt& estimate,
                         const PositionAt& setpoint, double duration_s = kFlightS,
                         double rate_hz = kRateHz) {
  Trajectory out;
  const auto n = static_cast<std::size_t>(std::llround(duration_s * rate_hz)) + 1;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / rate_hz;
    out.t_s.push_back(t);
    out.truth_m.push_back(truth(t));
    out.estimate_m.push_back(estimate(t));
    out.setpoint_m.push_back(setpoint(t));
  }
  return out;
}

}  // namespace landloc::eval::testing

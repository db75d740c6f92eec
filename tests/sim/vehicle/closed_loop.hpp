// SPDX-License-Identifier: MIT
// Test rig: one quadrotor flown by the controller on its own truth (perfect state estimation),
// following a commander, at 1 kHz. The truth is copied into the ControlState here, in the test
// only; the controller itself never sees the quadrotor.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>

#include "sim/vehicle/commander.hpp"
#include "sim/vehicle/flight_controller.hpp"
#include "sim/vehicle/quadrotor.hpp"

namespace landloc::sim::testing {

inline ControlState perfect_state(const Quadrotor& q) {
  ControlState s;
  s.position_m = q.state().position_m;
  s.velocity_mps = q.state().velocity_mps;
  s.attitude = q.state().attitude;
  s.body_rates_rad_s = q.state().body_rates_rad_s;
  return s;
}

inline double tilt_rad(const Quadrotor& q) {
  return std::acos(std::clamp(q.state().attitude.toRotationMatrix()(2, 2), -1.0, 1.0));
}

struct ClosedLoop {
  static constexpr double kDt = 1e-3;
  QuadrotorParams params;
  Quadrotor quad;
  FlightController controller;
  Commander commander;
  double t = 0.0;

  explicit ClosedLoop(uint64_t seed = 1, const Eigen::Vector3d& start = Eigen::Vector3d::Zero())
      : quad(params, Rng::stream(seed, {1}), start), controller(params), commander(start) {}

  // Steps until `until_s`, calling `each(setpoint)` after every step.
  void run(double until_s, const std::function<void(const Setpoint&)>& each = {}) {
    while (t < until_s - 1e-9) {
      const Setpoint sp = commander.setpoint(t);
      quad.step(controller.update(perfect_state(quad), sp, kDt), kDt);
      t += kDt;
      if (each) each(sp);
    }
  }
};

}  // namespace landloc::sim::testing

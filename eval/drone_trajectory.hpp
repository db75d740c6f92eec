// SPDX-License-Identifier: MIT
// A simulated drone's 100 Hz log (truth, estimate, setpoint) as the metrics' Trajectory.
#pragma once

#include <vector>

#include "eval/trajectory.hpp"
#include "sim/drone.hpp"

namespace landloc::eval {

inline Trajectory trajectory_of(const std::vector<sim::DroneSample>& log) {
  Trajectory t;
  for (const auto& s : log) {
    t.t_s.push_back(s.t_s);
    t.truth_m.push_back(s.truth);
    t.estimate_m.push_back(s.estimate);
    t.setpoint_m.push_back(s.setpoint);
  }
  return t;
}

}  // namespace landloc::eval

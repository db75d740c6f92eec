// SPDX-License-Identifier: MIT
// How far core's estimator drifts on IMU, flow and ToF alone — what an automatic-landing
// anchor-drone flies on to its landing point (paper §IV-B). Measured the same way on a real log
// and on a simulated one (`landloc run --usd-logs`): windows of the airborne part, each started
// at the mocap pose (velocity unknown, as for a drone that starts at rest), the horizontal error
// at the window's end against the path flown in it.
#pragma once

#include <vector>

#include "eval/log_replay.hpp"

namespace landloc::eval {

struct DriftWindow {
  double from_s = 0;
  double travelled_m = 0;  // true path length of the tag in the window
  double error_xy_m = 0;   // horizontal estimate error at its end
};

// Windows of `window_s` every `step_s` while the pose is airborne (z > config.airborne_min_z_m)
// throughout; config's anchors are unused (no UWB).
std::vector<DriftWindow> dead_reckoning_drift(const io::UsdLog& log, ReplayConfig config, double window_s, double step_s);

// Σ error / Σ travelled over the windows (drift per metre flown), 0 if nothing was flown.
double drift_per_metre(const std::vector<DriftWindow>& windows);

}  // namespace landloc::eval

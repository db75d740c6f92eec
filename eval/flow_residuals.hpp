// SPDX-License-Identifier: MIT
// How a real Flow deck's readings differ from what the mocap motion predicts: each estFlow
// record against the flow model of core (mm_flow: n = k·(v·R22/z ∓ ω), k = dt·Npix/θpix) fed with
// the mocap body velocity and height and the logged gyro. Gives the scale (least-squares slope
// of measured against predicted, per axis) and the noise about it, in the estimator's units —
// the numbers the simulated flow sensor (sim/sensors/flow_sensor.hpp) is set from. Measured alike
// on a real log and a simulated one.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "eval/log_replay.hpp"

namespace landloc::eval {

struct FlowResidualStats {
  std::string error;
  size_t samples = 0;
  double slope[2] = {0, 0};          // measured ≈ slope · predicted (x, y)
  double residual_sigma[2] = {0, 0};  // robust σ of measured − slope·predicted
  double predicted_rms[2] = {0, 0};   // how much motion there was
};

// Airborne records only (pose z > config.airborne_min_z_m); the flow axis mapping and the tag
// offset of `config` (the deck sits config.flow_deck_below_body_m below the body origin).
FlowResidualStats flow_residuals(const io::UsdLog& log, const ReplayConfig& config, double deck_below_body_m = 0.04);

}  // namespace landloc::eval

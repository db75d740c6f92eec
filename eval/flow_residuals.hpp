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

// The Flow deck near the floor, while the motors run (take-off and the landing's last second):
// the PMW3901 is out of focus there (data sheet: 80 mm minimum), but it keeps reporting, and an
// estimator that floors the height at 0.1 m (mm_flow, as the Crazyflie's) reads those counts as
// motion. Error = measured − the flow that estimator expects from the true (mocap) motion, i.e.
// the model at the floored height. An episode is a run of records with the deck (ToF, estTOF)
// below `below_height_m`, at most 0.1 s apart; the log has no flow records with the motors off.
struct NearGroundEpisode {
  double from_s = 0, duration_s = 0;  // log time of its first record; first to last record
  size_t records = 0;
  double mean_error[2] = {0, 0};       // estimator units (raw counts × 0.1), body x / y
  double spurious_motion_m[2] = {0, 0};  // Σ error as displacement at the floored height
};
struct NearGroundFlowStats {
  std::string error;
  std::vector<NearGroundEpisode> episodes;  // with at least min_records records
  double error_sigma[2] = {0, 0};           // pooled over the episodes, about each episode's mean
  double lag1_correlation = 0;              // of the error, pooled over axes and episodes
  double spurious_motion_rms_m = 0;         // per axis, over the episodes
};
NearGroundFlowStats near_ground_flow(const io::UsdLog& log, const ReplayConfig& config, double below_height_m = 0.1,
                                     size_t min_records = 20);

}  // namespace landloc::eval

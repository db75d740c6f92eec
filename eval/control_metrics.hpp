// SPDX-License-Identifier: MIT
// How well a drone followed the commanded trajectory's shape (paper §V-B, Fig. 6B and Fig. 7).
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "eval/localization_metrics.hpp"
#include "eval/result.hpp"
#include "eval/trajectory.hpp"

namespace landloc::eval {

// c-RMSE (paper §V-B): the real trajectory is moved by the shift vector s into the estimator's
// frame, in which the setpoints are commanded, and compared with the commanded trajectory:
//   rmse_3d_m         = sqrt( (1/N) Σ_k ‖(truth_k + s) − setpoint_k‖² )
//   rmse_horizontal_m = the same with only x and y.
// A constant localization offset therefore costs nothing; a distorted shape (radius error, lag,
// wobble) does.
struct ControlError {
  double rmse_3d_m = 0.0;
  double rmse_horizontal_m = 0.0;
  std::size_t samples = 0;
  ShiftVector shift;  // the s used
};

// s = shift_vector(trajectory, window, trim_fraction): the paper's procedure.
Result<ControlError> control_rmse(const Trajectory& trajectory, TimeWindow window,
                                  double trim_fraction = kDefaultTrimFraction);

// With a given s (e.g. computed over another window). Fails on a non-finite shift.
Result<ControlError> control_rmse_with_shift(const Trajectory& trajectory, TimeWindow window,
                                             const Eigen::Vector3d& shift_m);

}  // namespace landloc::eval

// SPDX-License-Identifier: MIT
// How far the onboard estimate is from the real position (paper §V-A, Fig. 5A; §V-B, Fig. 6C).
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "eval/result.hpp"
#include "eval/statistics.hpp"
#include "eval/trajectory.hpp"

namespace landloc::eval {

// l-RMSE (paper §V-A): over the N samples k of the window,
//   rmse_3d_m         = sqrt( (1/N) Σ_k ‖estimate_k − truth_k‖² )
//   rmse_horizontal_m = the same with only x and y of the difference.
// Samples are weighted equally (uniform 100 Hz sampling makes this the time average).
struct LocalizationError {
  double rmse_3d_m = 0.0;
  double rmse_horizontal_m = 0.0;
  std::size_t samples = 0;
};

Result<LocalizationError> localization_rmse(const Trajectory& trajectory, TimeWindow window);

// Shift vector (paper §V-B: "the trimmed mean of the distance vectors between the estimated and
// real curves"): per axis a ∈ {x, y, z}, shift_a = trimmed_mean over the window of
// (estimate_k − truth_k)_a, trimming floor(trim_fraction · N) samples at each end of that axis's
// sorted values (see trimmed_mean). norm_m = ‖shift_m‖ (Fig. 6C).
struct ShiftVector {
  Eigen::Vector3d shift_m = Eigen::Vector3d::Zero();
  double norm_m = 0.0;
  std::size_t samples = 0;
};

Result<ShiftVector> shift_vector(const Trajectory& trajectory, TimeWindow window,
                                 double trim_fraction = kDefaultTrimFraction);

}  // namespace landloc::eval

// SPDX-License-Identifier: MIT
#include "eval/localization_metrics.hpp"

#include <vector>

#include "eval/rms.hpp"

namespace landloc::eval {

Result<LocalizationError> localization_rmse(const Trajectory& trajectory, TimeWindow window) {
  const Result<SampleRange> range =
      select_window(trajectory, window, {Field::Truth, Field::Estimate});
  if (!range) return Result<LocalizationError>::failure(range.error());
  const Rms rms = rms_over(*range, [&](std::size_t k) -> Eigen::Vector3d {
    return trajectory.estimate_m[k] - trajectory.truth_m[k];
  });
  LocalizationError out;
  out.rmse_3d_m = rms.rms_3d;
  out.rmse_horizontal_m = rms.rms_horizontal;
  out.samples = range->size();
  return Result<LocalizationError>::success(out);
}

Result<ShiftVector> shift_vector(const Trajectory& trajectory, TimeWindow window,
                                 double trim_fraction) {
  const Result<SampleRange> range =
      select_window(trajectory, window, {Field::Truth, Field::Estimate});
  if (!range) return Result<ShiftVector>::failure(range.error());
  ShiftVector out;
  std::vector<double> axis_values(range->size());
  for (int axis = 0; axis < 3; ++axis) {
    for (std::size_t k = range->begin; k < range->end; ++k) {
      axis_values[k - range->begin] = trajectory.estimate_m[k][axis] - trajectory.truth_m[k][axis];
    }
    const Result<double> mean = trimmed_mean(axis_values, trim_fraction);
    if (!mean) return Result<ShiftVector>::failure(mean.error());
    out.shift_m[axis] = *mean;
  }
  out.norm_m = out.shift_m.norm();
  out.samples = range->size();
  return Result<ShiftVector>::success(out);
}

}  // namespace landloc::eval

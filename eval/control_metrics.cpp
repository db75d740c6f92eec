// SPDX-License-Identifier: MIT
#include "eval/control_metrics.hpp"

#include "eval/rms.hpp"

namespace landloc::eval {

Result<ControlError> control_rmse(const Trajectory& trajectory, TimeWindow window,
                                  double trim_fraction) {
  const Result<ShiftVector> shift = shift_vector(trajectory, window, trim_fraction);
  if (!shift) return Result<ControlError>::failure(shift.error());
  Result<ControlError> out = control_rmse_with_shift(trajectory, window, shift->shift_m);
  if (!out) return out;
  ControlError error = *out;
  error.shift = *shift;
  return Result<ControlError>::success(error);
}

Result<ControlError> control_rmse_with_shift(const Trajectory& trajectory, TimeWindow window,
                                             const Eigen::Vector3d& shift_m) {
  if (!shift_m.allFinite()) return Result<ControlError>::failure("non-finite shift vector");
  const Result<SampleRange> range =
      select_window(trajectory, window, {Field::Truth, Field::Setpoint});
  if (!range) return Result<ControlError>::failure(range.error());
  const Rms rms = rms_over(*range, [&](std::size_t k) -> Eigen::Vector3d {
    return trajectory.truth_m[k] + shift_m - trajectory.setpoint_m[k];
  });
  ControlError out;
  out.rmse_3d_m = rms.rms_3d;
  out.rmse_horizontal_m = rms.rms_horizontal;
  out.samples = range->size();
  out.shift.shift_m = shift_m;
  out.shift.norm_m = shift_m.norm();
  out.shift.samples = range->size();
  return Result<ControlError>::success(out);
}

}  // namespace landloc::eval

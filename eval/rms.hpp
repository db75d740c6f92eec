// SPDX-License-Identifier: MIT
// Root mean square of a per-sample 3D error over a window, in full and horizontally (x, y):
// the one reduction behind l-RMSE and c-RMSE.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "eval/trajectory.hpp"

namespace landloc::eval {

struct Rms {
  double rms_3d = 0.0;
  double rms_horizontal = 0.0;
};

// error_at(k) -> Eigen::Vector3d for each sample k of `range` (non-empty).
template <class ErrorAt>
Rms rms_over(SampleRange range, ErrorAt error_at) {
  double sum_3d = 0.0;
  double sum_horizontal = 0.0;
  for (std::size_t k = range.begin; k < range.end; ++k) {
    const Eigen::Vector3d e = error_at(k);
    sum_3d += e.squaredNorm();
    sum_horizontal += e.head<2>().squaredNorm();
  }
  const double n = static_cast<double>(range.size());
  return {std::sqrt(sum_3d / n), std::sqrt(sum_horizontal / n)};
}

}  // namespace landloc::eval

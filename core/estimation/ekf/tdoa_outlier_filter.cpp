// SPDX-License-Identifier: MIT
#include "core/estimation/ekf/tdoa_outlier_filter.hpp"

#include <cmath>

namespace landloc::est {

bool TdoaOutlierFilter::accept(const TdoaMeasurement& m, float innovation_m, uint32_t now_ms) {
  float sep2 = 0.0f;
  for (int k = 0; k < 3; ++k) sep2 += (m.anchor1_m[k] - m.anchor0_m[k]) * (m.anchor1_m[k] - m.anchor0_m[k]);
  if (!(m.distance_diff_m * m.distance_diff_m < sep2)) return false;  // longer than the baseline
  const float step_ms = std::fmin(static_cast<float>(now_ms - last_ms_), kMaxStepMs);
  last_ms_ = now_ms;
  const float err = std::fabs(innovation_m);
  if (err < kCountWithinStd * m.std_m) {
    integrator_ms_ = std::fmin(integrator_ms_ + step_ms, kIntegratorMs);
  } else {
    integrator_ms_ = std::fmax(integrator_ms_ - step_ms, 0.0f);
  }
  if (open_) {
    if (integrator_ms_ > kCloseAbove) open_ = false;
    return true;
  }
  if (integrator_ms_ < kOpenBelow) open_ = true;
  return err < kAcceptWithinStd * m.std_m;
}

}  // namespace landloc::est

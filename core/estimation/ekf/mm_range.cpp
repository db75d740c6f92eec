// SPDX-License-Identifier: MIT
#include "core/estimation/ekf/mm_range.hpp"

namespace landloc::est {

ScalarMeasurement range_model(const NavState& x, const RangeMeasurement& m) {
  ScalarMeasurement out;
  const Eigen::Vector3f d = x.position - Eigen::Vector3f(m.anchor_m[0], m.anchor_m[1], m.anchor_m[2]);
  const float h = d.norm();
  // On top of the anchor the direction is undefined: skip rather than divide by zero.
  if (!(h > 1e-3f)) return out;
  out.H.segment<3>(kPx) = (d / h).transpose();
  out.observation = m.distance_m;
  out.predicted = h;
  out.variance = m.std_m * m.std_m;
  out.valid = true;
  return out;
}

}  // namespace landloc::est

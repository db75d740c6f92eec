// SPDX-License-Identifier: MIT
#include "core/estimation/ekf/mm_tdoa.hpp"

namespace landloc::est {

ScalarMeasurement tdoa_model(const NavState& x, const TdoaMeasurement& m) {
  ScalarMeasurement out;
  const Eigen::Vector3f d0 = x.position - Eigen::Vector3f(m.anchor0_m[0], m.anchor0_m[1], m.anchor0_m[2]);
  const Eigen::Vector3f d1 = x.position - Eigen::Vector3f(m.anchor1_m[0], m.anchor1_m[1], m.anchor1_m[2]);
  const float n0 = d0.norm(), n1 = d1.norm();
  if (!(n0 > 1e-3f) || !(n1 > 1e-3f)) return out;  // on top of an anchor: direction undefined
  out.H.segment<3>(kPx) = (d1 / n1 - d0 / n0).transpose();
  out.predicted = n1 - n0;
  out.observation = m.distance_diff_m;
  out.variance = m.std_m * m.std_m;
  out.valid = true;
  return out;
}

}  // namespace landloc::est

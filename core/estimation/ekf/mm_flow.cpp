// SPDX-License-Identifier: MIT
#include "core/estimation/ekf/mm_flow.hpp"

namespace landloc::est {

ScalarMeasurement flow_model(const NavState& x, const FlowMeasurement& m, const Eigen::Vector3f& gyro_rad_s, int axis) {
  ScalarMeasurement out;
  if (axis < 0 || axis > 1 || !(m.dt_s > 0.0f)) return out;
  const Eigen::Matrix3f R = x.attitude.toRotationMatrix();
  const float r22 = R(2, 2);
  const bool floored = !(x.position.z() > kFlowMinHeightM);
  const float z = floored ? kFlowMinHeightM : x.position.z();
  const float k = m.dt_s * kFlowNpix / kFlowThetaPixRad;
  const float v = x.velocity[axis];
  const float omega = axis == 0 ? -gyro_rad_s.y() : gyro_rad_s.x();
  out.predicted = k * (v * r22 / z + omega);
  out.H(kVx + axis) = k * r22 / z;
  if (!floored) out.H(kPz) = -k * v * r22 / (z * z);
  // R22 of R·(I + [δ]×) = R22 + R20·δy − R21·δx.
  out.H(kDx) = -k * v / z * R(2, 1);
  out.H(kDy) = k * v / z * R(2, 0);
  out.observation = axis == 0 ? m.dpixel_x : m.dpixel_y;
  const float std_px = axis == 1 && m.std_y_px > 0.0f ? m.std_y_px : m.std_px;  // mm_flow.c: stdDevY for y
  out.variance = std_px * std_px;
  out.valid = true;
  return out;
}

}  // namespace landloc::est

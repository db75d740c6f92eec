// SPDX-License-Identifier: MIT
// Each measurement model's H row against a central-difference derivative of its h(x), over the
// nine error states (attitude perturbed as R·exp([δ]×), the convention of the filter).
#include <gtest/gtest.h>

#include <functional>

#include "core/estimation/ekf/mm_flow.hpp"
#include "core/estimation/ekf/mm_range.hpp"
#include "core/estimation/ekf/mm_tdoa.hpp"
#include "core/estimation/ekf/mm_tof.hpp"

namespace landloc::est {
namespace {

NavState perturbed(const NavState& x, int i, float e) {
  NavState y = x;
  if (i < 3) {
    y.position[i] += e;
  } else if (i < 6) {
    y.velocity[i - 3] += e;
  } else {
    Eigen::Vector3f axis = Eigen::Vector3f::Zero();
    axis[i - 6] = 1.0f;
    y.attitude = (x.attitude * Eigen::Quaternionf(Eigen::AngleAxisf(e, axis))).normalized();
  }
  return y;
}

void expect_jacobian(const NavState& x, const std::function<ScalarMeasurement(const NavState&)>& model, float tol) {
  const ScalarMeasurement m = model(x);
  ASSERT_TRUE(m.valid);
  const float e = 1e-3f;
  for (int i = 0; i < kStateDim; ++i) {
    const ScalarMeasurement hi = model(perturbed(x, i, e)), lo = model(perturbed(x, i, -e));
    ASSERT_TRUE(hi.valid && lo.valid);
    const float numeric = (hi.predicted - lo.predicted) / (2 * e);
    EXPECT_NEAR(m.H(i), numeric, tol * std::max(1.0f, std::abs(numeric))) << "state " << i;
  }
}

NavState sample_state(float roll, float pitch, float yaw) {
  NavState x;
  x.position = {0.7f, -1.2f, 0.85f};
  x.velocity = {0.6f, -0.4f, 0.1f};
  x.attitude = Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()) * Eigen::AngleAxisf(pitch, Eigen::Vector3f::UnitY()) *
               Eigen::AngleAxisf(roll, Eigen::Vector3f::UnitX());
  return x;
}

TEST(EkfJacobian, Range) {
  RangeMeasurement r;
  r.anchor_m[0] = -2.0f;
  r.anchor_m[1] = 2.0f;
  r.anchor_m[2] = 0.17f;
  r.distance_m = 3.0f;
  expect_jacobian(sample_state(0.1f, -0.2f, 0.5f), [&](const NavState& x) { return range_model(x, r); }, 2e-3f);
}

TEST(EkfJacobian, TofTiltedBeyondTheConeAndWithinIt) {
  TofMeasurement t;
  t.distance_m = 0.9f;
  expect_jacobian(sample_state(0.25f, 0.2f, 1.0f), [&](const NavState& x) { return tof_model(x, t); }, 2e-3f);
  expect_jacobian(sample_state(0.03f, -0.02f, 1.0f), [&](const NavState& x) { return tof_model(x, t); }, 2e-3f);
}

TEST(EkfJacobian, FlowBothAxes) {
  FlowMeasurement f;
  f.dt_s = 0.01f;
  const Eigen::Vector3f gyro(0.3f, -0.2f, 0.1f);
  for (int axis = 0; axis < 2; ++axis) {
    expect_jacobian(sample_state(0.15f, -0.1f, 0.3f), [&](const NavState& x) { return flow_model(x, f, gyro, axis); },
                    2e-3f);
  }
}

TEST(EkfModels, InvalidWhereTheyCannotApply) {
  NavState x = sample_state(0, 0, 0);
  RangeMeasurement r;
  for (int i = 0; i < 3; ++i) r.anchor_m[i] = x.position[i];
  EXPECT_FALSE(range_model(x, r).valid);  // on top of the anchor
  TofMeasurement t;
  t.distance_m = 6.0f;
  EXPECT_FALSE(tof_model(x, t).valid);  // beyond 5 m
  t.distance_m = 1.0f;
  EXPECT_FALSE(tof_model(sample_state(1.55f, 0.0f, 0.0f), t).valid);  // R22 < 0.1: on its side
  FlowMeasurement f;
  f.dt_s = 0.0f;
  EXPECT_FALSE(flow_model(x, f, Eigen::Vector3f::Zero(), 0).valid);
}

TEST(EkfModels, FlowMatchesTheCrazyflieFormulaWhenLevel) {
  NavState x;
  x.position = {0, 0, 0.8f};
  x.velocity = {0.5f, -0.25f, 0};
  FlowMeasurement f;
  f.dt_s = 0.01f;
  const Eigen::Vector3f gyro(0.1f, 0.2f, 0);
  const float k = 0.01f * 35.0f / 0.71674f;
  EXPECT_NEAR(flow_model(x, f, gyro, 0).predicted, k * (0.5f / 0.8f - 0.2f), 1e-5f);
  EXPECT_NEAR(flow_model(x, f, gyro, 1).predicted, k * (-0.25f / 0.8f + 0.1f), 1e-5f);
  x.position.z() = 0.02f;  // floored at 0.1 m
  EXPECT_NEAR(flow_model(x, f, gyro, 0).predicted, k * (0.5f / 0.1f - 0.2f), 1e-4f);
}

}  // namespace
}  // namespace landloc::est

namespace landloc::est {
namespace {

TEST(EkfJacobian, Tdoa) {
  TdoaMeasurement t;
  t.anchor0_m[0] = -3.0f;
  t.anchor0_m[1] = -4.0f;
  t.anchor0_m[2] = 0.2f;
  t.anchor1_m[0] = 4.1f;
  t.anchor1_m[1] = -4.3f;
  t.anchor1_m[2] = 3.2f;
  expect_jacobian(sample_state(0.1f, 0.05f, 0.4f), [&](const NavState& x) { return tdoa_model(x, t); }, 2e-3f);
}

TEST(EkfModels, TdoaSignFollowsTheLogConvention) {
  NavState x;
  x.position = {1.0f, 0.0f, 0.0f};
  TdoaMeasurement t;  // a0 at the origin (1 m away), a1 at (4, 0, 0) (3 m away)
  t.anchor1_m[0] = 4.0f;
  EXPECT_NEAR(tdoa_model(x, t).predicted, 3.0f - 1.0f, 1e-6f);
}

}  // namespace
}  // namespace landloc::est

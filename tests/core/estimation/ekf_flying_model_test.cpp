// SPDX-License-Identifier: MIT
// The stock Crazyflie's two motion models (ekf_core.hpp MotionModel), chosen by set_flying:
// thrust axis + drag while flying, full accelerometer + attitude reversion on the ground.
#include <gtest/gtest.h>

#include <cmath>

#include "core/estimation/ekf/estimator.hpp"

namespace landloc::est {
namespace {

ImuAverage hover_imu() {
  ImuAverage imu;
  imu.accel_mps2 = {0.0f, 0.0f, kGravityMps2};
  return imu;
}

TEST(EkfFlying, TheThrustAxisModelIgnoresTheLateralSpecificForce) {
  ImuAverage imu = hover_imu();
  imu.accel_mps2.x() = 1.0f;  // vibration or drag on the x accelerometer
  imu.accel_mps2.y() = -0.5f;
  Ekf flying, ground;
  for (int k = 0; k < 100; ++k) {
    flying.predict(imu, 0.01f, true);
    ground.predict(imu, 0.01f, false);
  }
  // Flying: body velocity untouched by x, y (level, no gyro); on the ground it integrates them.
  EXPECT_NEAR(flying.state().velocity.x(), 0.0f, 1e-5f);
  EXPECT_NEAR(flying.state().velocity.y(), 0.0f, 1e-5f);
  EXPECT_NEAR(ground.state().velocity.x(), 1.0f, 0.02f);
  EXPECT_NEAR(ground.state().velocity.y(), -0.5f, 0.02f);
  // z is used by both.
  EXPECT_NEAR(flying.state().velocity.z(), 0.0f, 1e-4f);
}

TEST(EkfFlying, TheGroundModelRevertsTheAttitudeTowardsTheResetOne) {
  Ekf flying, ground;
  flying.reset({0, 0, 0}, 0.5f, {0.1f, 0.1f, 0.1f});
  ground.reset({0, 0, 0}, 0.5f, {0.1f, 0.1f, 0.1f});
  const Eigen::Quaternionf tilted =
      ground.initial_attitude() * Eigen::Quaternionf(Eigen::AngleAxisf(0.2f, Eigen::Vector3f::UnitX()));
  NavState x = ground.state();
  x.attitude = tilted;
  ground.set_state(x);
  flying.set_state(x);
  ImuAverage still;  // no rotation, no specific force: only the reversion moves the attitude
  const int n = 500;  // 5 s at 100 Hz
  for (int k = 0; k < n; ++k) {
    ground.predict(still, 0.01f, false);
    flying.predict(still, 0.01f, true);
  }
  // The angle to the reset attitude shrinks by ≈ (1 − r) per prediction (r = 0.001, kalman_core).
  const float expected = 0.2f * std::pow(1.0f - 0.001f, static_cast<float>(n));
  EXPECT_NEAR(ground.state().attitude.angularDistance(ground.initial_attitude()), expected, 2e-3f);
  EXPECT_NEAR(flying.state().attitude.angularDistance(tilted), 0.0f, 1e-5f);
  // r = 0: the plain full-accelerometer model.
  MotionModel plain;
  plain.ground_attitude_reversion = 0.0f;
  Ekf off(EkfNoise{}, plain);
  off.reset({0, 0, 0}, 0.5f, {0.1f, 0.1f, 0.1f});
  off.set_state(x);
  for (int k = 0; k < n; ++k) off.predict(still, 0.01f, false);
  EXPECT_NEAR(off.state().attitude.angularDistance(tilted), 0.0f, 1e-5f);
}

TEST(EkfFlying, TheDragTermSlowsTheBodyVelocityOnlyWhileFlying) {
  MotionModel m;
  m.drag_per_s[0] = 0.5f;
  m.drag_per_s[1] = 0.25f;
  Ekf flying(EkfNoise{}, m), ground(EkfNoise{}, m);
  NavState x = flying.state();
  x.velocity = {1.0f, 1.0f, 0.0f};
  flying.set_state(x);
  ground.set_state(x);
  const float p_vv = flying.covariance(kVx, kVx), p_dd = flying.covariance(kDy, kDy);
  flying.predict(hover_imu(), 0.01f, true);
  // F_vv = I − diag(b)·dt on top of the attitude coupling and the process noise:
  // P⁺(vx, vx) = (1 − b·dt)²·P_vv + (g·dt)²·P_δyδy + dt²·σ²_xy.
  const float f = 1.0f - 0.5f * 0.01f;
  const float g_dt = kGravityMps2 * 0.01f, q = 0.01f * 0.01f * 0.5f * 0.5f;
  EXPECT_NEAR(flying.covariance(kVx, kVx), f * f * p_vv + g_dt * g_dt * p_dd + q, 1e-8f);
  for (int k = 1; k < 200; ++k) flying.predict(hover_imu(), 0.01f, true);
  for (int k = 0; k < 200; ++k) ground.predict(hover_imu(), 0.01f, false);
  EXPECT_NEAR(flying.state().velocity.x(), std::exp(-0.5f * 2.0f), 0.01f);
  EXPECT_NEAR(flying.state().velocity.y(), std::exp(-0.25f * 2.0f), 0.01f);
  EXPECT_NEAR(ground.state().velocity.x(), 1.0f, 1e-4f);
}

TEST(EkfFlying, TheStockCrazyflieHasNoDrag) {
  const MotionModel m;  // platform_defaults.h: DRAG_B_* and CENTER_OF_PRESSURE_* are 0 on the CF2
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(m.drag_per_s[i], 0.0f);
    EXPECT_EQ(m.centre_of_pressure_m[i], 0.0f);
  }
  EXPECT_FLOAT_EQ(m.ground_attitude_reversion, 0.001f);
}

// The estimator starts on the ground, switches when told, keeps the state over a reset, and its
// predictions follow the switch.
TEST(EkfFlying, TheEstimatorSwitchesModelWhenTold) {
  Estimator e;
  EXPECT_FALSE(e.flying());
  e.reset_known({0, 0, 0}, 0.0f);
  ImuSample imu;
  imu.accel_mps2[0] = 1.0f;
  imu.accel_mps2[2] = kGravityMps2;
  uint32_t t = 0;
  const auto run = [&](int ms) {
    for (int k = 0; k < ms; ++k) e.add_imu(imu, t += 1000);
  };
  e.set_flying(true);
  run(500);
  EXPECT_NEAR(e.state().velocity.x(), 0.0f, 1e-4f);
  e.set_flying(false);
  run(500);
  EXPECT_NEAR(e.state().velocity.x(), 0.5f, 0.03f);
  e.set_flying(true);
  e.reset_known({0, 0, 0}, 0.0f);
  EXPECT_TRUE(e.flying());
}

}  // namespace
}  // namespace landloc::est

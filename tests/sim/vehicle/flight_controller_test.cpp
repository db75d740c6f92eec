// SPDX-License-Identifier: MIT
// The controller flown on perfect state (truth copied in the test rig). Bounds are the measured
// figures (README of this area / the report) with a margin.
#include "sim/vehicle/flight_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/sim/vehicle/closed_loop.hpp"

namespace landloc::sim {
namespace {

using testing::ClosedLoop;
using testing::perfect_state;
using testing::tilt_rad;

Setpoint hold_at(const Eigen::Vector3d& position_m) {
  Setpoint sp;
  sp.position_m = position_m;
  sp.motors_on = true;
  return sp;
}

TEST(FlightController, TakesOffHoldsAndGoesToWithoutOvershoot) {
  ClosedLoop loop;
  const double tilt_limit = loop.controller.gains().tilt_limit_rad;
  double max_z = 0.0, max_tilt = 0.0;
  loop.commander.takeoff(0.0, 0.8, 2.0);
  loop.run(5.0, [&](const Setpoint&) {
    max_z = std::max(max_z, loop.quad.state().position_m.z());
    max_tilt = std::max(max_tilt, tilt_rad(loop.quad));
  });
  EXPECT_NEAR(loop.quad.state().position_m.z(), 0.8, 0.01);
  EXPECT_LT(max_z, 0.8 + 0.01);  // measured 2.3 mm

  loop.commander.go_to(5.0, 1.0, 0.0, 0.8, 0.0, 2.0);
  double max_x = 0.0;
  loop.run(9.0, [&](const Setpoint&) {
    max_x = std::max(max_x, loop.quad.state().position_m.x());
    max_tilt = std::max(max_tilt, tilt_rad(loop.quad));
  });
  EXPECT_LT((loop.quad.state().position_m - Eigen::Vector3d(1.0, 0.0, 0.8)).norm(), 0.02);  // measured 4 mm
  EXPECT_GT(max_x, 0.99);
  EXPECT_LT(max_x, 1.0 + 0.02);  // measured 1.0 cm
  EXPECT_LE(max_tilt, tilt_limit);
}

TEST(FlightController, RawStepIsDampedAndKeepsTheTiltLimit) {
  // A 1 m setpoint jump with no feed-forward: the commanded tilt saturates at the limit.
  ClosedLoop loop;
  loop.commander.takeoff(0.0, 0.8, 2.0);
  loop.run(4.0);
  const Setpoint step = hold_at({0.0, 1.0, 0.8});
  double max_y = 0.0, max_tilt = 0.0, max_tilt_cmd = 0.0, last_outside = 0.0;
  for (int i = 0; i < 5000; ++i) {
    loop.quad.step(loop.controller.update(perfect_state(loop.quad), step, ClosedLoop::kDt), ClosedLoop::kDt);
    const double t = (i + 1) * ClosedLoop::kDt;
    max_y = std::max(max_y, loop.quad.state().position_m.y());
    max_tilt = std::max(max_tilt, tilt_rad(loop.quad));
    max_tilt_cmd = std::max(max_tilt_cmd, loop.controller.tilt_command_rad());
    if (std::abs(loop.quad.state().position_m.y() - 1.0) > 0.02) last_outside = t;
  }
  const double limit = loop.controller.gains().tilt_limit_rad;
  EXPECT_NEAR(max_tilt_cmd, limit, 1e-9);  // it did saturate
  EXPECT_LE(max_tilt, limit);              // measured 19.7° for a 20° limit
  EXPECT_LT(max_y - 1.0, 0.03);            // measured overshoot 1.4 cm
  EXPECT_LT(last_outside, 2.0);            // within 2 cm after 1.45 s (measured)
  EXPECT_NEAR(loop.quad.state().position_m.y(), 1.0, 0.01);
}

TEST(FlightController, TracksThePapersCircle) {
  // Radius 1.5 m, 0.95 m/s mean speed over 30 s, 0.8 m height (paper §V).
  ClosedLoop loop;
  loop.commander.takeoff(0.0, 0.8, 2.0);
  loop.run(3.0);
  CircleTrajectory c;
  c.duration_s = 30.0;
  c.speed_mps = c.cruise_speed_for_mean(0.95);
  c.start_time_s = 6.0;
  loop.commander.circle(3.0, c);
  loop.run(c.start_time_s);
  double sum_sq = 0.0, max_err = 0.0, max_tilt = 0.0;
  int n = 0;
  loop.run(c.start_time_s + c.duration_s, [&](const Setpoint& sp) {
    const double e = (loop.quad.state().position_m - sp.position_m).norm();
    sum_sq += e * e;
    max_err = std::max(max_err, e);
    max_tilt = std::max(max_tilt, tilt_rad(loop.quad));
    ++n;
  });
  const double rms = std::sqrt(sum_sq / n);
  EXPECT_LT(rms, 0.03);      // measured 2.0 cm (lag of the velocity loop against drag)
  EXPECT_GT(rms, 0.001);     // a real, not a trivially copied, trajectory
  EXPECT_LT(max_err, 0.04);  // measured 2.4 cm
  EXPECT_LE(max_tilt, loop.controller.gains().tilt_limit_rad);
}

TEST(FlightController, FliesTheStateItIsGivenNotTheTruth) {
  // An estimate 0.1 m off in x makes the drone hold 0.1 m off: the caller owns the state.
  ClosedLoop loop;
  loop.commander.takeoff(0.0, 0.8, 2.0);
  const Eigen::Vector3d offset(0.1, 0.0, 0.0);
  while (loop.t < 8.0) {
    ControlState s = perfect_state(loop.quad);
    s.position_m += offset;
    loop.quad.step(loop.controller.update(s, loop.commander.setpoint(loop.t), ClosedLoop::kDt), ClosedLoop::kDt);
    loop.t += ClosedLoop::kDt;
  }
  EXPECT_NEAR(loop.quad.state().position_m.x(), -0.1, 0.01);
}

TEST(FlightController, MotorsOffStopsTheMotors) {
  const QuadrotorParams p;
  FlightController fc(p);
  Setpoint sp = hold_at({0, 0, 1});
  const MotorRpm on = fc.update(ControlState{}, sp, 1e-3);
  EXPECT_GT(on[0], 0.5 * p.hover_rpm());
  sp.motors_on = false;
  const MotorRpm off = fc.update(ControlState{}, sp, 1e-3);
  for (double w : off) EXPECT_EQ(w, 0.0);
}

TEST(FlightController, HoverCommandIsTheHoverRotorSpeed) {
  const QuadrotorParams p;
  FlightController fc(p);
  const Setpoint sp = hold_at({0, 0, 1});
  ControlState s;
  s.position_m = sp.position_m;
  const MotorRpm rpm = fc.update(s, sp, 1e-3);
  for (double w : rpm) EXPECT_NEAR(w, p.hover_rpm(), 1e-6 * p.hover_rpm());
}

}  // namespace
}  // namespace landloc::sim

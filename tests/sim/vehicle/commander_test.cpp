// SPDX-License-Identifier: MIT
#include "sim/vehicle/commander.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "tests/sim/vehicle/closed_loop.hpp"

namespace landloc::sim {
namespace {

// A mission like the paper's MDs, issued as time passes (the commander holds only the motion in
// force): take off, go to the circle, circle, land; the first go_to is replaced while it still
// accelerates, to show that a new motion starts from the old one's full state.
struct TimedCommand {
  double t_s;
  std::function<void(Commander&, double)> issue;
};

std::vector<TimedCommand> mission() {
  CircleTrajectory circle;
  circle.duration_s = 30.0;
  circle.speed_mps = circle.cruise_speed_for_mean(0.95);
  circle.start_time_s = 9.0;
  return {{1.0, [](Commander& c, double t) { c.takeoff(t, 0.8, 2.0); }},
          {3.5, [](Commander& c, double t) { c.go_to(t, 0.5, 0.5, 1.0, 1.0, 3.0); }},
          {4.3, [](Commander& c, double t) { c.go_to(t, 1.5, 0.0, 0.8, 0.0, 2.7); }},
          {7.5, [circle](Commander& c, double t) { c.circle(t, circle); }},
          {40.0, [](Commander& c, double t) { c.land(t, 3.0); }}};
}

TEST(Commander, SetpointsAreContinuousAndConsistent) {
  Commander c({-1.0, 0.0, 0.0}, 0.3);
  const std::vector<TimedCommand> commands = mission();
  size_t next = 0;
  const int steps = 44000;
  const double h = 1e-3;
  Setpoint prev = c.setpoint(0.0);
  double max_dp = 0, max_dv = 0, max_da = 0, max_v_mismatch = 0, max_a_mismatch = 0, path = 0;
  for (int i = 1; i <= steps; ++i) {
    const double t = i * h;
    while (next < commands.size() && commands[next].t_s <= t + 1e-9) commands[next++].issue(c, t);
    const Setpoint sp = c.setpoint(t);
    if (sp.motors_on && prev.motors_on) {
      max_dp = std::max(max_dp, (sp.position_m - prev.position_m).norm());
      max_dv = std::max(max_dv, (sp.velocity_mps - prev.velocity_mps).norm());
      max_da = std::max(max_da, (sp.acceleration_mps2 - prev.acceleration_mps2).norm());
      path += (sp.position_m - prev.position_m).norm();
      // The feed-forward terms are the derivatives of the position (central differences over
      // the setpoint actually given a step ago and the one due a step ahead).
      const Setpoint after = c.setpoint(t + h);
      if (after.motors_on) {
        max_v_mismatch = std::max(max_v_mismatch, ((after.position_m - prev.position_m) / (2 * h) - sp.velocity_mps).norm());
        max_a_mismatch =
            std::max(max_a_mismatch, ((after.velocity_mps - prev.velocity_mps) / (2 * h) - sp.acceleration_mps2).norm());
      }
    }
    prev = sp;
  }
  EXPECT_EQ(next, commands.size());
  EXPECT_GT(path, 30.0);      // it did fly the mission (3 laps of 9.4 m and the transfers)
  EXPECT_LT(max_dp, 2.0e-3);  // < 2 m/s
  EXPECT_LT(max_dv, 5.0e-3);  // < 5 m/s²
  EXPECT_LT(max_da, 0.05);    // no acceleration steps (< 50 m/s³ of jerk)
  EXPECT_LT(max_v_mismatch, 1e-3);
  EXPECT_LT(max_a_mismatch, 1e-2);
  EXPECT_FALSE(c.setpoint(44.0).motors_on);
}

TEST(Commander, PlanningAheadGivesTheSameFlightAsCommandingLive) {
  Commander live({-1.0, 0.0, 0.0}, 0.3), ahead({-1.0, 0.0, 0.0}, 0.3);
  const std::vector<TimedCommand> commands = mission();
  for (const TimedCommand& c : commands) c.issue(ahead, c.t_s);  // all at set-up time
  EXPECT_FALSE(ahead.setpoint(0.5).motors_on);  // nothing flies before the take-off
  size_t next = 0;
  double max_diff = 0;
  for (int i = 0; i <= 44000; ++i) {
    const double t = i * 1e-3;
    while (next < commands.size() && commands[next].t_s <= t + 1e-9) commands[next++].issue(live, t);
    const Setpoint a = live.setpoint(t), b = ahead.setpoint(t);
    ASSERT_EQ(a.motors_on, b.motors_on) << t;
    max_diff = std::max(max_diff, (a.position_m - b.position_m).norm() + (a.velocity_mps - b.velocity_mps).norm());
  }
  EXPECT_LT(max_diff, 1e-9);
  // A motion replaces what was planned from its start on: a go_to at 20 s cancels the circle
  // and the landing.
  ahead.go_to(20.0, 0.0, 0.0, 1.0, 0.0, 2.0);
  EXPECT_EQ(ahead.motion(30.0), Motion::GoTo);
  EXPECT_TRUE(ahead.setpoint(43.0).motors_on);
  EXPECT_LT((ahead.setpoint(30.0).position_m - Eigen::Vector3d(0.0, 0.0, 1.0)).norm(), 1e-12);
}

TEST(Commander, MotionsEndWhereAskedAndReportFinished) {
  Commander c({-1.0, 0.0, 0.0}, 0.3);
  EXPECT_FALSE(c.setpoint(0.0).motors_on);
  c.go_to(0.0, 1, 1, 1, 0, 1.0);  // ignored on the ground, as on the Crazyflie
  EXPECT_EQ(c.motion(0.0), Motion::Idle);

  c.takeoff(1.0, 0.8, 2.0);
  EXPECT_TRUE(c.setpoint(1.0).motors_on);
  EXPECT_FALSE(c.finished(2.99));
  EXPECT_TRUE(c.finished(3.0));
  EXPECT_LT((c.setpoint(3.0).position_m - Eigen::Vector3d(-1.0, 0.0, 0.8)).norm(), 1e-12);
  EXPECT_NEAR(c.setpoint(3.0).yaw_rad, 0.3, 1e-12);

  c.go_to(4.0, 0.5, 0.5, 1.0, 1.0, 3.0);
  EXPECT_EQ(c.motion(4.0), Motion::GoTo);
  EXPECT_EQ(c.motion(3.9), Motion::Takeoff);
  EXPECT_FALSE(c.finished(6.9));
  EXPECT_TRUE(c.finished(7.0));
  const Setpoint end = c.setpoint(8.0);
  EXPECT_LT((end.position_m - Eigen::Vector3d(0.5, 0.5, 1.0)).norm(), 1e-12);
  EXPECT_LT(end.velocity_mps.norm(), 1e-12);
  EXPECT_NEAR(end.yaw_rad, 1.0, 1e-12);

  CircleTrajectory circle;
  circle.phase_rad = std::numbers::pi / 2;
  circle.duration_s = 30.0;
  circle.speed_mps = circle.cruise_speed_for_mean(0.95);
  circle.start_time_s = 11.0;
  c.circle(8.0, circle);
  EXPECT_TRUE(c.setpoint(10.0).motors_on);
  EXPECT_LT((c.setpoint(11.0).position_m - Eigen::Vector3d(0.0, 1.5, 0.8)).norm(), 1e-12);  // entry point
  EXPECT_NEAR(c.setpoint(20.0).velocity_mps.norm(), circle.speed_mps, 1e-9);               // cruising
  EXPECT_NEAR(c.setpoint(20.0).acceleration_mps2.norm(), circle.speed_mps * circle.speed_mps / 1.5, 1e-9);
  EXPECT_FALSE(c.finished(40.9));
  EXPECT_TRUE(c.finished(41.0));
  // Mean speed over the 30 s: the arc length sampled.
  double arc = 0;
  for (double t = 11.0; t < 41.0; t += 1e-3) arc += (c.setpoint(t + 1e-3).position_m - c.setpoint(t).position_m).norm();
  EXPECT_NEAR(arc / 30.0, 0.95, 1e-3);

  c.land(42.0, 3.0);
  EXPECT_EQ(c.motion(42.0), Motion::Land);
  EXPECT_EQ(c.motion(45.0), Motion::Idle);
  EXPECT_TRUE(c.setpoint(44.9).motors_on);
  EXPECT_FALSE(c.finished(44.9));
  EXPECT_TRUE(c.finished(45.0));
  const Setpoint landed = c.setpoint(45.0);
  EXPECT_FALSE(landed.motors_on);
  EXPECT_NEAR(landed.position_m.z(), 0.0, 1e-12);

  // A new take-off starts from the rest pose the caller reports (e.g. after a slide).
  c.set_rest_pose({2.0, 2.0, 0.0}, 0.0);
  c.takeoff(50.0, 0.5, 1.0);
  EXPECT_LT((c.setpoint(50.0).position_m - Eigen::Vector3d(2.0, 2.0, 0.0)).norm(), 1e-12);
}

TEST(Commander, LandEndsWithMotorsOffOnTheFloor) {
  testing::ClosedLoop loop(5, {0.5, -0.5, 0.0});
  loop.commander.takeoff(0.0, 0.8, 2.0);
  loop.commander.go_to(3.0, 1.0, 0.0, 0.8, 0.0, 2.0);
  loop.run(6.0);
  loop.commander.land(6.0, 3.0);
  bool flying_while_landing = false;
  double max_specific_force = 0.0;
  const auto watch = [&](const Setpoint& sp) {
    flying_while_landing |= sp.motors_on && loop.quad.state().position_m.z() > 0.1;
    max_specific_force = std::max(max_specific_force, loop.quad.specific_force_body_mps2().norm());
  };
  loop.run(9.0, watch);
  EXPECT_TRUE(flying_while_landing);
  loop.run(9.5, watch);
  // The touchdown and its slide stay inside the BMI088's ±24 g (an IMU that clips would bias
  // the estimate right where an anchor-drone stores its landing point).
  EXPECT_LT(max_specific_force, 24.0 * 9.81);
  EXPECT_GT(max_specific_force, 1.5 * 9.81);  // the touchdown does show
  EXPECT_FALSE(loop.commander.setpoint(loop.t).motors_on);
  EXPECT_EQ(loop.quad.contact(), GroundContact::Resting);
  EXPECT_EQ(loop.quad.state().position_m.z(), 0.0);
  for (double w : loop.quad.state().motor_rpm) EXPECT_LT(w, 0.01 * loop.params.hover_rpm());
  EXPECT_EQ(loop.quad.landings(), 1);
  // Came down where commanded, up to the touchdown slide.
  const Eigen::Vector2d error = loop.quad.state().position_m.head<2>() - Eigen::Vector2d(1.0, 0.0);
  EXPECT_LT(error.norm(), loop.params.touchdown_slide_max_m + 0.01);
}

}  // namespace
}  // namespace landloc::sim

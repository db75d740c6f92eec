// SPDX-License-Identifier: MIT
// High-level commander in the manner of the Crazyflie's (REFERENCE.md §4: takeoff, go_to, land):
// each call plans a motion from the setpoint in force at its start time, so position, velocity
// and acceleration stay continuous (quintic polynomials with both end states fixed), and the
// setpoint can be read at any time. Motions form a timeline: a call may be made ahead of its
// start time, and, as on the Crazyflie, a new motion replaces whatever was planned from its
// start time on. Adds the paper's circle (§V: radius 1.5 m, 0.95 m/s mean, 0.8 m height, 30 s)
// with smooth speed ramps. Land ends with the motors off.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "sim/vehicle/flight_controller.hpp"

namespace landloc::sim {

struct CircleTrajectory {
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  double radius_m = 1.5;
  double height_m = 0.8;
  double speed_mps = 1.0;     // cruise tangential speed; > 0 counter-clockwise seen from above
  double phase_rad = 0.0;     // angle of the entry point around the centre (0 = +x side)
  double start_time_s = 0.0;  // when the drone leaves the entry point
  double duration_s = 30.0;   // ramps included
  double ramp_s = 1.5;        // smooth speed-up and slow-down at either end
  double yaw_rad = 0.0;       // held during the circle

  // Cruise speed that gives `mean_speed_mps` over the whole duration (ramps lose half their time).
  double cruise_speed_for_mean(double mean_speed_mps) const;
};

enum class Motion { Idle, Takeoff, GoTo, Circle, Land };

class Commander {
 public:
  explicit Commander(const Eigen::Vector3d& rest_position = Eigen::Vector3d::Zero(), double rest_yaw_rad = 0.0);

  // Where the drone sits while idle (motors off) at the end of the timeline: before the first
  // motion, or after the last landing. A take-off planned afterwards starts from here: report the
  // estimated pose if the drone has moved (e.g. slid on landing).
  void set_rest_pose(const Eigen::Vector3d& position_m, double yaw_rad);

  // Every motion starts at t_s from the setpoint in force then. go_to, circle and land are
  // ignored while the motors are off at t_s, as on the Crazyflie (take off first).
  void takeoff(double t_s, double height_m, double duration_s);
  void go_to(double t_s, double x_m, double y_m, double z_m, double yaw_rad, double duration_s);
  // Flies from the setpoint at t_s to the circle's entry point, arriving at c.start_time_s (if
  // that is not later than t_s the setpoint jumps there), then circles; hovers at the end.
  void circle(double t_s, const CircleTrajectory& c);
  // Descends to the floor below the current setpoint; motors off once duration_s has passed.
  void land(double t_s, double duration_s);
  // The estimator's frame changed under the drone (e.g. the anchor self-localization reset its
  // position): from t on, hover at `position_m`, given in the new frame, instead of the plan.
  void hold_in_new_frame(double t_s, const Eigen::Vector3d& position_m, double yaw_rad);

  Setpoint setpoint(double t_s) const;
  // The motion in force at t_s (Idle before the first one and after a finished landing), and
  // whether it has finished by then.
  Motion motion(double t_s) const;
  bool finished(double t_s) const;
  double end_time_s() const { return timeline_.empty() ? 0.0 : timeline_.back().end_s; }

 private:
  // Quintic from (p0, v0, a0) at t0 to (p1, 0, 0) at t0 + T, per axis; yaw is its fourth axis.
  struct Transfer {
    double t0 = 0.0, duration = 0.0;
    Eigen::Matrix<double, 4, 6> coeffs = Eigen::Matrix<double, 4, 6>::Zero();
  };
  struct Segment {
    Motion kind = Motion::Idle;
    double t0_s = 0.0, end_s = 0.0;
    Transfer transfer;
    CircleTrajectory circle;             // Circle only
    Eigen::Vector3d rest_position_m = Eigen::Vector3d::Zero();  // Land only: where it stays once landed
    double rest_yaw_rad = 0.0;
  };
  static Transfer plan(double t0, double duration, const Setpoint& from, const Eigen::Vector3d& to, double to_yaw);
  static void eval(const Transfer& tr, double t, Setpoint& sp);
  static void eval_circle(const CircleTrajectory& c, double t, Setpoint& sp);
  const Segment* in_force(double t_s) const;
  // Drops what was planned from t_s on and returns the setpoint then (motors off: the rest pose).
  Setpoint cut_at(double t_s);
  // cut_at if the motors are on at t_s; otherwise leaves the timeline as it was.
  std::optional<Setpoint> cut_if_flying(double t_s);
  Segment& append(Motion m, double t_s, const Setpoint& from, const Eigen::Vector3d& to, double to_yaw,
                  double duration_s);

  Eigen::Vector3d rest_position_;  // idle before the first motion
  double rest_yaw_rad_;
  std::vector<Segment> timeline_;  // sorted by start time
};

}  // namespace landloc::sim

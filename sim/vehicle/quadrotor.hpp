// SPDX-License-Identifier: MIT
// Rigid-body Crazyflie 2.1 with Loco + Flow decks: four rotors with first-order lag, thrust and
// drag torque from rotor speed, linear drag, gravity and a floor it rests on, takes off from and
// lands on (with bounce and a small random slide: the paper names landing bounce as a
// landing-error source, §III-B). Frames: world z up, floor at z = 0; body x forward, y left, z up.
// The body origin is the airframe's lowest point, so a drone resting on the floor has z = 0.
#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/random.hpp"

namespace landloc::sim {

// Motor commands / speeds in RPM, M1..M4 in the Crazyflie's numbering.
using MotorRpm = std::array<double, 4>;

// One rotor of the X configuration: arm direction (signs of x, y; each arm at 45° to the body
// axes) and spin: +1 when the rotor turns clockwise seen from above, whose drag reaction yaws the
// body counter-clockwise (+z). Numbering after the Crazyflie 2.x: M1 front-right, M2 back-right,
// M3 back-left, M4 front-left; M1/M3 clockwise, M2/M4 counter-clockwise.
struct Rotor {
  double x_sign, y_sign, spin;
};
inline constexpr std::array<Rotor, 4> kCrazyflieRotors = {{{+1, -1, +1}, {-1, -1, -1}, {-1, +1, +1}, {+1, +1, -1}}};

struct QuadrotorParams {
  double mass_kg = 0.032;                                           // REFERENCE.md §4: 27 g + Loco + Flow decks
  double arm_m = 0.0397;                                            // REFERENCE.md §4: centre to motor axis
  Eigen::Vector3d inertia_kg_m2 = {1.4e-5, 1.4e-5, 2.17e-5};        // REFERENCE.md §4, diagonal
  double kf_n_per_rpm2 = 3.16e-10;                                  // REFERENCE.md §4: thrust = kf·ω²
  double km_nm_per_rpm2 = 7.94e-12;                                 // REFERENCE.md §4: drag torque = km·ω²
  double thrust_to_weight = 2.25;                                   // REFERENCE.md §4: sets the maximum RPM
  double motor_tau_up_s = 0.0125;                                   // REFERENCE.md §4 (CrazySim): spin-up
  double motor_tau_down_s = 0.025;                                  // REFERENCE.md §4 (CrazySim): spin-down
  // Linear drag in the body frame, F = −D·v_body. Förster (ETH 2015, Crazyflie 2.0 system
  // identification) finds rotor drag ≈ 9.2e-7 (x, y) / 1.03e-6 (z) N·s/m per rad/s of summed
  // rotor speed; taken here at the hover rotor speed (Σω ≈ 6600 rad/s), held constant.
  Eigen::Vector3d drag_n_per_mps = {6.1e-3, 6.1e-3, 6.8e-3};
  double gravity_mps2 = 9.81;                                       // measurements.hpp, kGravityMps2

  // Ground contact (assumed values; no measured Crazyflie figure exists for them).
  double restitution = 0.3;              // vertical speed kept after an impact (light plastic legs)
  double bounce_min_speed_mps = 0.1;     // slower impacts stick instead of bouncing
  double friction_coefficient = 0.5;     // plastic on a floor: decelerates the slide at μ·g
  double touchdown_slide_max_m = 0.03;   // a landing slides uniformly within a disc of this radius
  double slide_arm_height_m = 0.05;      // only a touchdown after flying above this draws a new slide
  double slide_kick_s = 0.01;            // the slide's speed builds over the legs' impact (keeps the
                                         // IMU's reading of it inside the BMI088's ±24 g range)

  double max_rpm() const;    // all four at max_rpm give thrust_to_weight × weight
  double hover_rpm() const;  // all four at hover_rpm give the weight
};

enum class GroundContact {
  Airborne,  // free rigid-body flight
  Settling,  // touched down: bouncing and/or sliding, attitude held level by the legs
  Resting,   // on the floor, still; lifts off once the thrust exceeds the weight
};

// Truth state.
struct QuadrotorState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();       // world
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();     // world
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  // body → world
  Eigen::Vector3d body_rates_rad_s = Eigen::Vector3d::Zero();  // body
  MotorRpm motor_rpm = {0, 0, 0, 0};
};

class Quadrotor {
 public:
  // Starts resting on the floor at (x, y, 0) of `position` (z is ignored) with heading `yaw_rad`,
  // motors stopped. `rng` is this drone's own stream (touchdown slides).
  Quadrotor(const QuadrotorParams& params, Rng rng, const Eigen::Vector3d& position = Eigen::Vector3d::Zero(),
            double yaw_rad = 0.0);

  // Advances by dt_s with the motors commanded to `rpm_command` (clamped to [0, max_rpm]).
  // Semi-implicit Euler (velocity first, then position with the new velocity; body rates first,
  // then the attitude by the exact exponential of the new rates): symplectic for the rigid body,
  // one force evaluation per step, and at 1 kHz the step is ≥ 12× below the fastest time
  // constant (motor spin-up, 12.5 ms; the motor lag itself is integrated exactly).
  void step(const MotorRpm& rpm_command, double dt_s);

  // Places the drone in free flight (tests, scenario set-up). A state at z ≤ 0 rests on the floor.
  void set_state(const QuadrotorState& s);

  const QuadrotorState& state() const { return state_; }
  const QuadrotorParams& params() const { return params_; }
  GroundContact contact() const { return contact_; }
  double time_s() const { return time_s_; }
  double height_above_floor_m() const { return state_.position_m.z(); }

  // What an ideal IMU would read over the last step: (dv/dt − g) in the body frame, so +g on z
  // at rest; touchdown impacts show as the spike they are.
  const Eigen::Vector3d& specific_force_body_mps2() const { return specific_force_body_; }
  Eigen::Vector3d body_velocity_mps() const { return state_.attitude.conjugate() * state_.velocity_mps; }

  // Total rotor thrust (N, along body z) and torque (N·m, body) at the current motor speeds.
  double thrust_n() const;
  Eigen::Vector3d torque_nm() const;

  // Landing bookkeeping: how many landings drew a slide, where the last one touched down and
  // the slide drawn for it (world xy, m).
  int landings() const { return landings_; }
  const Eigen::Vector3d& last_touchdown_m() const { return touchdown_m_; }
  const Eigen::Vector2d& last_slide_m() const { return slide_m_; }

 private:
  void step_motors(const MotorRpm& rpm_command, double dt_s);
  void step_airborne(double dt_s);
  void step_in_contact(double dt_s);
  void step_slide(double dt_s);
  void touch_down();
  void impact();
  void level_attitude();

  QuadrotorParams params_;
  Rng rng_;
  QuadrotorState state_;
  GroundContact contact_ = GroundContact::Resting;
  double time_s_ = 0.0;
  double max_rpm_ = 0.0;
  // 1 − exp(−dt/τ) of the motor lag for the last step size (the same dt every step): exp once.
  double lag_dt_s_ = -1.0, lag_up_ = 0.0, lag_down_ = 0.0;
  Eigen::Vector3d specific_force_body_ = Eigen::Vector3d::Zero();

  bool slide_armed_ = false;
  Eigen::Vector2d slide_dir_ = Eigen::Vector2d::Zero();
  double slide_speed_mps_ = 0.0;      // current
  double slide_peak_mps_ = 0.0;       // reached at the end of the kick
  double slide_kick_left_s_ = 0.0;
  double slide_remaining_m_ = 0.0;
  int landings_ = 0;
  Eigen::Vector3d touchdown_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d slide_m_ = Eigen::Vector2d::Zero();
};

}  // namespace landloc::sim

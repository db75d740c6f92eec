// SPDX-License-Identifier: MIT
// The Crazyflie supervisor's "is flying" (supervisor.c isFlyingCheck, REFERENCE.md §4): the drone
// flies while any motor is commanded above idle, and for 2 s after the last time one was (the
// hysteresis that keeps a short thrust dip, or the first seconds after a landing, "flying"). The
// supervisor evaluates it at 100 Hz; the stock estimator picks its motion model from it.
#pragma once

#include "sim/vehicle/quadrotor.hpp"

namespace landloc::sim {

struct FlyingDetectorParams {
  // The idle command: CONFIG_MOTORS_DEFAULT_IDLE_THRUST is 0 on the brushed Crazyflie 2.x (only
  // armed brushless builds set one), so any spinning motor counts.
  double idle_rpm = 0.0;
  double hysteresis_s = 2.0;  // IS_FLYING_HYSTERESIS_THRESHOLD, 2000 ms
  double rate_hz = 100.0;     // RATE_SUPERVISOR: every 10th step of the 1 kHz stabilizer loop
};

class FlyingDetector {
 public:
  explicit FlyingDetector(const FlyingDetectorParams& params = {}) : params_(params) {}
  // One supervisor step at t_s with the motor commands of that step; returns flying().
  bool update(const MotorRpm& command, double t_s);
  bool flying() const { return flying_; }
  const FlyingDetectorParams& params() const { return params_; }

 private:
  FlyingDetectorParams params_;
  bool seen_thrust_ = false;  // the supervisor's latestThrustTick ≠ 0
  double latest_thrust_s_ = 0.0;
  bool flying_ = false;
};

}  // namespace landloc::sim

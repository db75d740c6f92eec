// SPDX-License-Identifier: MIT
#include "sim/vehicle/flying_detector.hpp"

namespace landloc::sim {

bool FlyingDetector::update(const MotorRpm& command, double t_s) {
  for (double rpm : command) {
    if (rpm > params_.idle_rpm) {
      seen_thrust_ = true;
      latest_thrust_s_ = t_s;
      break;
    }
  }
  flying_ = seen_thrust_ && t_s - latest_thrust_s_ < params_.hysteresis_s;
  return flying_;
}

}  // namespace landloc::sim

// SPDX-License-Identifier: MIT
#include "flight_sequence.hpp"

namespace landloc::cf {

FlightStep FlightSequence::enter(FlightPhase phase, FlightCommand command, uint32_t now_ms, float duration_s, float x,
                                 float y, float z) {
  phase_ = phase;
  phase_start_ms_ = now_ms;
  phase_ms_ = duration_s > 0.0f ? static_cast<uint32_t>(duration_s * 1000.0f) : 0u;
  FlightStep s;
  s.command = command;
  s.position_m[0] = x;
  s.position_m[1] = y;
  s.position_m[2] = z;
  s.duration_s = duration_s;
  return s;
}

FlightStep FlightSequence::step(uint32_t now_ms, bool fly, const FlightPlan& plan) {
  const bool rise = fly && !last_fly_;
  const bool fall = !fly && last_fly_;
  last_fly_ = fly;
  if (phase_ == FlightPhase::OnGround) {
    if (!rise) return {};
    plan_ = plan;
    return enter(FlightPhase::TakingOff, FlightCommand::Takeoff, now_ms, plan_.takeoff_s, 0.0f, 0.0f, plan_.height_m);
  }
  if (fall && phase_ != FlightPhase::Landing) {
    return enter(FlightPhase::Landing, FlightCommand::Land, now_ms, plan_.land_s, 0.0f, 0.0f, 0.0f);
  }
  if (now_ms - phase_start_ms_ < phase_ms_) return {};
  switch (phase_) {
    case FlightPhase::TakingOff:
      return enter(FlightPhase::Going, FlightCommand::GoTo, now_ms, plan_.goto_s, plan_.target_m[0], plan_.target_m[1],
                   plan_.height_m);
    case FlightPhase::Going:
      return enter(FlightPhase::Landing, FlightCommand::Land, now_ms, plan_.land_s, 0.0f, 0.0f, 0.0f);
    case FlightPhase::Landing:
      phase_ = FlightPhase::OnGround;
      return {};
    case FlightPhase::OnGround: break;
  }
  return {};
}

}  // namespace landloc::cf

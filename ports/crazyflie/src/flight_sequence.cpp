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

SupervisorOutput RoleSupervisor::step(const SupervisorInputs& in) {
  SupervisorOutput out;
  const FlightPhase before = flight_.phase();
  // An MD's take-off waits for converged ranging: the trigger only reaches the sequence once it
  // has, so a 0 → 1 of `fly` before that takes off as soon as it has.
  const bool clear = in.anchor || before != FlightPhase::OnGround || in.ranging_converged;
  out.step = flight_.step(in.now_ms, in.fly && clear, in.plan);
  const FlightPhase after = flight_.phase();
  if (before == FlightPhase::Landing && after == FlightPhase::OnGround) {
    landed_after_flight_ = true;
    landed_ms_ = in.now_ms;
  }
  if (!in.anchor) return out;
  if (out.step.command == FlightCommand::Takeoff) landed_after_flight_ = false;
  const bool on_ground = after == FlightPhase::OnGround;
  const bool settled = landed_after_flight_ && in.now_ms - landed_ms_ >= kLandSettleMs;
  const bool want = on_ground && (in.serve || settled);
  if (want && !in.serving) {
    out.request = ServeRequest::Serve;
    const float* p = in.position_from_params ? in.param_position_m : in.estimate_m;
    for (int i = 0; i < 3; ++i) out.position_m[i] = p[i];
  } else if (!want && in.serving) {
    out.request = ServeRequest::Stop;  // taking off (or serving no longer wanted)
  }
  return out;
}

}  // namespace landloc::cf

// SPDX-License-Identifier: MIT
// Take-off, go-to, land: the order and timing of the high-level commander calls, as pure logic
// (the app task executes the steps through crtp_commander_high_level.h). The drone rises to
// `height_m`, flies to (x, y) at that height and lands there: an anchor-drone's landing spot is
// the position it then announces, a mission-drone's is its waypoint. RoleSupervisor puts the
// swarm roles around it: an AD flies out, lands, settles and then serves with its landed
// position; an MD waits on the ground for its ranging to converge before it takes off
// (role_supervisor.hpp).
#pragma once

#include <cstdint>

namespace landloc::cf {

struct FlightPlan {
  float height_m = 0.5f;
  float target_m[2] = {0.0f, 0.0f};
  float takeoff_s = 2.0f;
  float goto_s = 4.0f;
  float land_s = 2.0f;
};

// Hold: the estimate has moved into a new frame (the self-localizing AD's EKF reset); the
// commander is told so and holds at position_m, yaw_rad, reached in duration_s.
enum class FlightCommand : uint8_t { None, Takeoff, GoTo, Land, Hold };

struct FlightStep {
  FlightCommand command = FlightCommand::None;
  float position_m[3] = {0.0f, 0.0f, 0.0f};  // GoTo: absolute target; Takeoff/Land: z = height
  float duration_s = 0.0f;
  float yaw_rad = 0.0f;  // Hold only (the other commands fly at yaw 0)
};

enum class FlightPhase : uint8_t { OnGround, TakingOff, Going, Landing };

class FlightSequence {
 public:
  // `fly` is the app's trigger parameter: a rise 0 → non-zero starts a flight from the ground,
  // a fall to 0 while airborne lands where the drone is.
  FlightStep step(uint32_t now_ms, bool fly, const FlightPlan& plan);
  FlightPhase phase() const { return phase_; }

 private:
  FlightStep enter(FlightPhase phase, FlightCommand command, uint32_t now_ms, float duration_s, float x, float y,
                   float z);

  FlightPhase phase_ = FlightPhase::OnGround;
  bool last_fly_ = false;
  uint32_t phase_start_ms_ = 0;
  uint32_t phase_ms_ = 0;
  FlightPlan plan_{};  // the plan of the flight in progress
};

enum class ServeRequest : uint8_t { None, Serve, Stop };

// The estimate settles this long after the land command ends before an AD reads it (motors
// stopped, the at-rest/flow updates have pulled the velocity to zero).
inline constexpr uint32_t kLandSettleMs = 1000;
}  // namespace landloc::cf

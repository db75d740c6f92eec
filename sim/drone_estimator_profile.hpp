// SPDX-License-Identifier: MIT
// A simulated drone on one of core's estimator profiles (core/estimation/ekf/estimator_profile.hpp):
// the profile's estimator configuration and the measurement σ's its sources hand the filter, as
// `landloc replay --profile` applies them to a log (eval::ReplayConfig::use_profile), so that a
// simulated drone on `crazyflie-stock` runs the filter a replayed stock flight runs.
//   landloc          the profile's (default) configuration; the σ's stay the simulator's
//                    data-derived ones (range 0.13 m, flow 0.135), the switch of motion model
//                    stays the mission's (MissionConfig::stock_flying_switch), and the drone fuses
//                    a zero-velocity update while it stands with its motors off.
//   crazyflie-stock  REFERENCE.md §4: range σ 0.25 m behind the Loco deck's 32-sample 4σ rule,
//                    flow σ 2 raw counts, the stock ToF σ law (the simulated ToF reports it
//                    already), the thrust-axis model while the supervisor-like detector says it
//                    flies, no predict-before-update, no gates; and no zero-velocity update, which
//                    the stock estimator does not have.
//   crazyflie-general-purpose  the same σ's, never the flying model (estimator_profile.hpp).
// TDoA (ranging mode tdoa) is given 0.15 m under every profile (core/swarm/beacon/beacon_tdoa.hpp),
// the stock value.
#pragma once

#include "core/estimation/ekf/estimator_profile.hpp"
#include "sim/drone.hpp"

namespace landloc::sim {

void apply_estimator_profile(est::EstimatorProfile profile, DroneConfig* drone);

}  // namespace landloc::sim

// SPDX-License-Identifier: MIT
// The mission a fault scenario is measured against (`landloc faults`, the fault tests): flown on
// the same seed, it differs from the scenario in the fault alone.
//   - A scenario with an attacker (issue 18): the same mission without the attacker. Every other
//     fault (a dead AD, loss on the channel, crystals, AD0's reboot, …) and the security settings
//     stay, so the ratio is the attacker's cost and nothing else.
//   - Any other fault scenario: the default channel and no faults (security as in the file).
#pragma once

#include "sim/mission.hpp"

namespace landloc::sim {

MissionConfig twin_of(const MissionConfig& faulty);

}  // namespace landloc::sim

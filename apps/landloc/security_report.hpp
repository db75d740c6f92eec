// SPDX-License-Identifier: MIT
// The "security" object of summary.json and faults.json (issue 18): authentication counters per
// rejection reason and what the attacker sent and achieved.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "sim/mission.hpp"

namespace landloc::app {

// Present in a summary only when security or an attacker was configured.
bool has_security_report(const sim::SecurityOutcome& s);
nlohmann::json security_json(const sim::SecurityOutcome& s);
// One line for `landloc faults`: what the attacker sent, what of it the swarm took, the rejections
// per reason and the false rejections.
std::string security_line(const sim::SecurityOutcome& s);

}  // namespace landloc::app

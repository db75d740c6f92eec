// SPDX-License-Identifier: MIT
// `landloc faults DIR --out OUT`: every fault scenario (YAML) in DIR against its twin on the same
// seeds (sim/fault_twin.hpp: the same file with the default channel and no faults, or, for an
// attacker scenario, the same file without the attacker and with every other fault); the
// degradation table on stdout and OUT/faults.json.
#pragma once

#include <string>

namespace landloc::app {

struct FaultsOptions {
  std::string scenario_dir;
  std::string out_dir;
  int repetitions = 3;  // seeds: the scenario's seed, +1, …
  int jobs = 1;
  // Empty: each scenario's own `ranging.mode`; a mode name: every scenario in that mode; "all":
  // every scenario once per mode (issue 14, item 8), one row each.
  std::string ranging_mode;
};

// 0: every scenario ran (missions that stop with a reason are reported, not errors);
// 2: bad input (no scenarios, a broken file, an unwritable output), with a message on stderr.
int faults_command(const FaultsOptions& options);

}  // namespace landloc::app

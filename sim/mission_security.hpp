// SPDX-License-Identifier: MIT
// Frame authentication and the attacker in a mission (issue 18): keys every device when
// security is on, runs the attacker of FaultConfig::attacker, reboots AD0's authentication state
// on request, and sums what every device saw into a SecurityOutcome. run_mission() calls it.
#pragma once

#include <memory>
#include <vector>

#include "sim/mission.hpp"
#include "sim/uwb/uwb_device.hpp"

namespace landloc::sim {

class MissionSecurity {
 public:
  MissionSecurity(const MissionConfig& config, EventQueue& queue, Medium& medium);
  // Keys `device` (when security is on) and counts it into the outcome.
  void add(UwbDevice* device);
  // The attacker, impersonating ids 0 … anchors − 1 towards MDs first_md_id … + mds − 1.
  void start_attacker(int anchors, uint8_t first_md_id, int mds);
  // Reboot `device`'s authentication state at `at_s` (SecurityConfig::reboot_after_s).
  void schedule_reboot(UwbDevice* device, double at_s);
  SecurityOutcome outcome() const;

 private:
  const MissionConfig& config_;
  EventQueue& queue_;
  Medium& medium_;
  std::vector<UwbDevice*> devices_;
  std::unique_ptr<Attacker> attacker_;
  bool rebooted_ = false;
};

}  // namespace landloc::sim

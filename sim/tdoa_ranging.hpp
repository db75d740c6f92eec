// SPDX-License-Identifier: MIT
// The mission's wiring for `ranging: {mode: tdoa}`: landed ADs run core's BeaconAnchorRole in
// place of the TDMA AnchorDroneRole, and every MD's radio goes to a BeaconListenerRole whose
// TDoAs its EKF fuses (Estimator::add_tdoa). Called from run_mission in a few lines.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/swarm/beacon/beacon_anchor.hpp"
#include "core/swarm/beacon/beacon_listener.hpp"
#include "sim/drone.hpp"
#include "sim/ranging_mode.hpp"
#include "sim/uwb/uwb_device.hpp"

namespace landloc::sim {

class TdoaRanging {
 public:
  // ADs first_live … anchors − 1 beacon (the live ones after an ASL succession). `sealed`: frame
  // authentication is on, so the schedule is sealed_beacon_schedule() (the MCU time of the seal).
  TdoaRanging(const RangingConfig& config, int anchors, int first_live, bool sealed);
  TdoaRanging(const TdoaRanging&) = delete;
  TdoaRanging& operator=(const TdoaRanging&) = delete;

  // AD i beacons with its announced position once start_anchors() runs.
  void add_anchor(int i, UwbDevice* device, const Eigen::Vector3d& announced);
  void start_anchors();
  // The MD only listens from now on; its TDoAs go to its EKF.
  void listen(Drone& md);

  const swarm::BeaconAnchorRole* anchor(int i) const { return anchors_[i].get(); }

 private:
  struct Listener final : swarm::TdoaSink {
    Listener(Drone& d, const swarm::BeaconListenerConfig& c) : drone(d), role(c) {}
    void on_tdoa(const est::TdoaMeasurement& m, uint64_t) override { drone.fuse_tdoa(m); }
    Drone& drone;
    swarm::BeaconListenerRole role;
  };

  swarm::BeaconSchedule schedule_;
  int first_live_;
  std::vector<std::unique_ptr<swarm::BeaconAnchorRole>> anchors_;
  std::vector<UwbDevice*> devices_;
  std::vector<std::unique_ptr<Listener>> listeners_;
};

// The wiring for `config.ranging.mode`, or nullptr for the paper's TDMA.
std::unique_ptr<TdoaRanging> make_tdoa_ranging(const RangingConfig& config, int anchors, int first_live, bool sealed);

}  // namespace landloc::sim

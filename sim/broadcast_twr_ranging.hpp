// SPDX-License-Identifier: MIT
// The mission's wiring for `ranging: {mode: broadcast-twr}`: landed ADs run core's
// BroadcastResponderRole in place of the TDMA AnchorDroneRole, and every MD's radio goes to a
// BroadcastInitiatorRole, whose ranges reach the MD's usual range handler (on_result). Called
// from run_mission in a few lines, as TdoaRanging is.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/swarm/broadcast_twr/broadcast_initiator.hpp"
#include "core/swarm/broadcast_twr/broadcast_responder.hpp"
#include "sim/drone.hpp"
#include "sim/ranging_mode.hpp"
#include "sim/uwb/uwb_device.hpp"

namespace landloc::sim {

class BroadcastTwrRanging {
 public:
  // ADs first_live … anchors − 1 respond (the live ones after an ASL succession); MD_j has UWB id
  // first_md_id + j and polls in round j of `mission_drones`. `sealed`: security is on (every
  // device has a FrameAuth), so the schedule is sealed_broadcast_schedule().
  BroadcastTwrRanging(int anchors, int first_live, int mission_drones, uint8_t first_md_id, bool sealed = false);
  BroadcastTwrRanging(const BroadcastTwrRanging&) = delete;
  BroadcastTwrRanging& operator=(const BroadcastTwrRanging&) = delete;

  void add_anchor(int i, UwbDevice* device, const Eigen::Vector3d& announced);
  void start_anchors();
  // MD_j polls from now on; its ranges go to its device's on_result, as the TDMA ranges do.
  void poll(Drone& md, int j);

  const swarm::BroadcastSchedule& schedule() const { return schedule_; }
  const swarm::BroadcastResponderRole* anchor(int i) const { return anchors_[i].get(); }
  const swarm::BroadcastInitiatorRole* initiator(int j) const { return initiators_[j] ? &initiators_[j]->role : nullptr; }

 private:
  struct Initiator final : uwb::RangingObserver {
    Initiator(UwbDevice* d, const swarm::BroadcastInitiatorConfig& c) : device(d), role(c) {}
    void on_range(const uwb::RangeResult& r) override {
      if (device->on_result) device->on_result(r);
    }
    UwbDevice* device;
    swarm::BroadcastInitiatorRole role;
  };

  swarm::BroadcastSchedule schedule_;
  int first_live_;
  uint8_t first_md_id_;
  std::vector<std::unique_ptr<swarm::BroadcastResponderRole>> anchors_;
  std::vector<UwbDevice*> devices_;
  std::vector<std::unique_ptr<Initiator>> initiators_;
};

// The wiring for `config.mode`, or nullptr when it is not broadcast-twr.
std::unique_ptr<BroadcastTwrRanging> make_broadcast_twr_ranging(const RangingConfig& config, int anchors, int first_live,
                                                                int mission_drones, uint8_t first_md_id, bool sealed = false);

}  // namespace landloc::sim

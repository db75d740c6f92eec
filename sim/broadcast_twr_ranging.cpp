// SPDX-License-Identifier: MIT
#include "sim/broadcast_twr_ranging.hpp"

namespace landloc::sim {

BroadcastTwrRanging::BroadcastTwrRanging(int anchors, int first_live, int mission_drones, uint8_t first_md_id, bool sealed)
    : first_live_(first_live), first_md_id_(first_md_id), anchors_(anchors), devices_(anchors, nullptr),
      initiators_(mission_drones) {
  schedule_.anchors = static_cast<uint8_t>(anchors - first_live);
  schedule_.mission_drones = static_cast<uint8_t>(mission_drones);
  if (sealed) schedule_ = swarm::sealed_broadcast_schedule(schedule_);  // 12-byte trailers and the MACs' MCU time
}

void BroadcastTwrRanging::add_anchor(int i, UwbDevice* device, const Eigen::Vector3d& announced) {
  swarm::BroadcastResponderConfig c;
  c.index = static_cast<uint8_t>(i - first_live_);
  c.first_ad_id = static_cast<uint8_t>(first_live_);
  c.first_md_id = first_md_id_;
  c.schedule = schedule_;
  anchors_[i] = std::make_unique<swarm::BroadcastResponderRole>(c);
  const Eigen::Vector3f p = announced.cast<float>();
  anchors_[i]->set_position(p.data());
  devices_[i] = device;
  anchors_[i]->set_auth(device->auth());  // security: responses sealed, finals verified (nullptr: off)
  device->set_handler(anchors_[i].get(), &anchors_[i]->counters().frames_used);
}

void BroadcastTwrRanging::start_anchors() {
  for (size_t i = 0; i < anchors_.size(); ++i) {
    if (anchors_[i] && !devices_[i]->failed()) devices_[i]->arm_timeout(anchors_[i]->start(devices_[i]->radio()));
  }
}

void BroadcastTwrRanging::poll(Drone& md, int j) {
  swarm::BroadcastInitiatorConfig c;
  c.index = static_cast<uint8_t>(j);
  c.first_md_id = first_md_id_;
  c.first_ad_id = static_cast<uint8_t>(first_live_);
  c.schedule = schedule_;
  initiators_[j] = std::make_unique<Initiator>(md.uwb(), c);
  Initiator& in = *initiators_[j];
  in.role.set_observer(&in);
  in.role.set_auth(md.uwb()->auth());  // security: finals sealed, responses verified (nullptr: off)
  md.uwb()->set_handler(&in.role, &in.role.counters().frames_used);
  md.uwb()->arm_timeout(in.role.start(md.uwb()->radio()));
}

std::unique_ptr<BroadcastTwrRanging> make_broadcast_twr_ranging(const RangingConfig& config, int anchors, int first_live,
                                                                int mission_drones, uint8_t first_md_id, bool sealed) {
  if (config.mode != RangingMode::BroadcastTwr) return nullptr;
  return std::make_unique<BroadcastTwrRanging>(anchors, first_live, mission_drones, first_md_id, sealed);
}

}  // namespace landloc::sim

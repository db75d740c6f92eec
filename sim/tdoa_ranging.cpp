// SPDX-License-Identifier: MIT
#include "sim/tdoa_ranging.hpp"

namespace landloc::sim {

TdoaRanging::TdoaRanging(const RangingConfig& config, int anchors, int first_live, bool sealed)
    : schedule_(config.beacon), first_live_(first_live), anchors_(anchors), devices_(anchors, nullptr) {
  schedule_.anchors = static_cast<uint8_t>(anchors - first_live);
  if (sealed) schedule_ = swarm::sealed_beacon_schedule(schedule_);
}

void TdoaRanging::add_anchor(int i, UwbDevice* device, const Eigen::Vector3d& announced) {
  swarm::BeaconAnchorConfig c;
  c.index = static_cast<uint8_t>(i - first_live_);
  c.first_ad_id = static_cast<uint8_t>(first_live_);
  c.schedule = schedule_;
  anchors_[i] = std::make_unique<swarm::BeaconAnchorRole>(c);
  const Eigen::Vector3f p = announced.cast<float>();
  anchors_[i]->set_position(p.data());
  devices_[i] = device;
  anchors_[i]->set_auth(device->auth());  // security: beacons sealed and verified (nullptr: off)
  device->set_handler(anchors_[i].get(), &anchors_[i]->counters().beacons_used);
}

void TdoaRanging::start_anchors() {
  for (size_t i = 0; i < anchors_.size(); ++i) {
    if (anchors_[i] && !devices_[i]->failed()) devices_[i]->arm_timeout(anchors_[i]->start(devices_[i]->radio()));
  }
}

void TdoaRanging::listen(Drone& md) {
  swarm::BeaconListenerConfig c;
  c.tdoa.first_ad_id = static_cast<uint8_t>(first_live_);
  c.tdoa.anchors = schedule_.anchors;
  c.schedule = schedule_;
  listeners_.push_back(std::make_unique<Listener>(md, c));
  Listener& l = *listeners_.back();
  l.role.set_sink(&l);
  l.role.set_auth(md.uwb()->auth());
  md.uwb()->set_handler(&l.role, &l.role.counters().beacons_used);
  md.uwb()->arm_timeout(l.role.start(md.uwb()->radio()));
}

std::unique_ptr<TdoaRanging> make_tdoa_ranging(const RangingConfig& config, int anchors, int first_live, bool sealed) {
  if (config.mode != RangingMode::Tdoa) return nullptr;
  return std::make_unique<TdoaRanging>(config, anchors, first_live, sealed);
}

}  // namespace landloc::sim

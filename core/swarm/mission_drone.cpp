// SPDX-License-Identifier: MIT
#include "core/swarm/mission_drone.hpp"

namespace landloc::swarm {

void MissionDroneRole::on_range(const uwb::RangeResult& r) {
  if (r.local_is_initiator) return;  // the MD answers; its own polls are not ranging to anchors
  if (r.status != uwb::RangeStatus::Ok || !r.has_range) {
    ++counters_.failed_exchanges;
    return;
  }
  const int k = static_cast<int>(r.peer_id) - config_.first_ad_id;
  if (k < 0 || k >= config_.anchors || k >= kMaxAnchors) {
    ++counters_.unknown_anchor;
    return;
  }
  if (!r.has_peer_position) {
    ++counters_.without_position;
    return;
  }
  if (!(r.range_m > -1.0f && r.range_m < config_.max_range_m)) {
    ++counters_.implausible;
    return;
  }
  est::RangeMeasurement m;
  for (int a = 0; a < 3; ++a) {
    m.anchor_m[a] = r.peer_position_m[a];
    positions_[k][a] = r.peer_position_m[a];
  }
  known_[k] = true;
  ++per_anchor_[k];
  m.distance_m = r.range_m;
  m.std_m = config_.range_std_m;
  m.anchor_id = r.peer_id;
  ++counters_.ranges;
  if (sink_ != nullptr) sink_->on_anchor_range(m);
}

bool MissionDroneRole::anchor_position(uint8_t k, float out_m[3]) const {
  if (k >= kMaxAnchors || !known_[k]) return false;
  for (int a = 0; a < 3; ++a) out_m[a] = positions_[k][a];
  return true;
}

}  // namespace landloc::swarm

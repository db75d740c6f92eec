// SPDX-License-Identifier: MIT
#include "core/swarm/mission_drone.hpp"

#include <cmath>

#include "core/uwb/device_time.hpp"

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
  take_position(k, r);
  est::RangeMeasurement m;
  for (int a = 0; a < 3; ++a) m.anchor_m[a] = positions_[k][a];
  ++per_anchor_[k];
  m.distance_m = r.range_m;
  m.std_m = config_.range_std_m;
  m.anchor_id = r.peer_id;
  ++counters_.ranges;
  if (sink_ != nullptr) sink_->on_anchor_range(m);
}

void MissionDroneRole::take_position(int k, const uwb::RangeResult& r) {
  const bool was_known = known_[k];
  const uint64_t last = last_rx_ticks_[k];
  for (int a = 0; a < 3; ++a) announced_[k][a] = r.peer_position_m[a];
  last_rx_ticks_[k] = r.last_rx_ticks;
  if (!r.has_peer_version || !was_known || !versioned_[k]) {
    // Unversioned (a position that never changes), or the first versioned one: taken as it is.
    for (int a = 0; a < 3; ++a) positions_[k][a] = r.peer_position_m[a];
    known_[k] = true;
    versioned_[k] = r.has_peer_version;
    version_[k] = r.peer_version;
    return;
  }
  if (r.peer_version != version_[k]) {
    version_[k] = r.peer_version;
    ++counters_.new_versions;
  }
  // Slew the handed position toward the announced one by at most anchor_slew_mps · dt.
  const int64_t dt_ticks = uwb::diff40(r.last_rx_ticks, last);
  float dt_s = dt_ticks > 0 ? static_cast<float>(static_cast<double>(dt_ticks) * uwb::kTickSeconds) : 0.0f;
  if (dt_s > config_.max_slew_interval_s) dt_s = config_.max_slew_interval_s;
  const float max_step = config_.anchor_slew_mps * dt_s;
  float d[3], norm2 = 0.0f;
  for (int a = 0; a < 3; ++a) {
    d[a] = announced_[k][a] - positions_[k][a];
    norm2 += d[a] * d[a];
  }
  const float norm = std::sqrt(norm2);
  const float f = norm <= max_step ? 1.0f : max_step / norm;
  for (int a = 0; a < 3; ++a) positions_[k][a] += f * d[a];
}

bool MissionDroneRole::anchor_version(uint8_t k, uint8_t* out) const {
  if (k >= kMaxAnchors || !known_[k] || !versioned_[k]) return false;
  *out = version_[k];
  return true;
}

bool MissionDroneRole::announced_position(uint8_t k, float out_m[3]) const {
  if (k >= kMaxAnchors || !known_[k]) return false;
  for (int a = 0; a < 3; ++a) out_m[a] = announced_[k][a];
  return true;
}

bool MissionDroneRole::anchor_position(uint8_t k, float out_m[3]) const {
  if (k >= kMaxAnchors || !known_[k]) return false;
  for (int a = 0; a < 3; ++a) out_m[a] = positions_[k][a];
  return true;
}

}  // namespace landloc::swarm

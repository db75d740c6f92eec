// SPDX-License-Identifier: MIT
#include "core/swarm/beacon/beacon_tdoa.hpp"

#include <cmath>

#include "core/uwb/device_time.hpp"

namespace landloc::swarm {

int BeaconTdoa::index_of(uint8_t id) const {
  const int i = static_cast<int>(id) - config_.first_ad_id;
  return i >= 0 && i < config_.anchors && i < kMaxBeaconAnchors ? i : -1;
}

bool BeaconTdoa::clock_ratio_ppm(uint8_t src_id, float* ppm) const {
  const int i = index_of(src_id);
  if (i < 0 || !anchors_[i].ratio_valid || ppm == nullptr) return false;
  *ppm = anchors_[i].ratio_minus_one * 1e6f;
  return true;
}

void BeaconTdoa::track_ratio(AnchorState& s, const Beacon& beacon, uint64_t rx_timestamp) {
  if (!s.valid) return;
  const int64_t dtx = uwb::diff40(beacon.tx_timestamp, s.tx);
  const int64_t drx = uwb::diff40(rx_timestamp, s.rx);
  if (dtx <= 0 || drx <= 0 || dtx > static_cast<int64_t>(config_.max_age_ticks)) return;
  // (ΔRx − ΔTx)/ΔTx: the integer difference is small, so float keeps the ratio to ≈ 1e-12.
  const float r = static_cast<float>(drx - dtx) / static_cast<float>(dtx);
  if (std::fabs(r) > config_.max_ratio_ppm * 1e-6f) {
    ++counters_.ratio_outliers;
    return;
  }
  if (!s.ratio_valid) {
    s.ratio_minus_one = r;
    s.ratio_valid = true;
  } else {
    s.ratio_minus_one += config_.ratio_smoothing * (r - s.ratio_minus_one);
  }
}

bool BeaconTdoa::on_beacon(uint8_t src_id, const Beacon& beacon, uint64_t rx_timestamp, est::TdoaMeasurement* out) {
  const int b = index_of(src_id);
  if (b < 0) return false;
  ++counters_.beacons;
  AnchorState& sb = anchors_[b];
  track_ratio(sb, beacon, rx_timestamp);

  // The references: ADs B named whose same beacon we heard, recently enough.
  int candidates[kMaxBeaconPeers];
  int count = 0;
  for (uint8_t k = 0; k < beacon.entry_count && k < kMaxBeaconPeers; ++k) {
    const BeaconEntry& e = beacon.entries[k];
    const int a = index_of(e.peer_id);
    if (a < 0 || a == b || !anchors_[a].valid || anchors_[a].seq != e.peer_seq) continue;
    const int64_t age = uwb::diff40(rx_timestamp, anchors_[a].rx);
    const int64_t delta = uwb::diff40(beacon.tx_timestamp, e.rx_timestamp);
    if (age <= 0 || age > static_cast<int64_t>(config_.max_age_ticks) || delta <= 0 || delta > static_cast<int64_t>(config_.max_age_ticks)) continue;
    candidates[count++] = k;
  }
  bool made = false;
  if (count == 0 || !sb.ratio_valid) {
    ++counters_.no_reference;
  } else {
    const BeaconEntry& e = beacon.entries[candidates[beacon.seq % count]];
    const AnchorState& sa = anchors_[index_of(e.peer_id)];
    float pos_b[3];
    position_from_mm(beacon.position_mm, pos_b);
    float d2 = 0.0f;
    for (int k = 0; k < 3; ++k) d2 += (pos_b[k] - sa.position_m[k]) * (pos_b[k] - sa.position_m[k]);
    const float baseline_m = std::sqrt(d2);
    const int64_t d_own = uwb::diff40(rx_timestamp, sa.rx);                // our ticks
    const int64_t delta_b = uwb::diff40(beacon.tx_timestamp, e.rx_timestamp);  // B's ticks
    // Δ_B in our ticks: Δ_B·(1 + r); the integer part stays exact, the correction is small.
    const float ticks = static_cast<float>(d_own - delta_b) - static_cast<float>(delta_b) * sb.ratio_minus_one;
    const float diff_m = uwb::ticks_to_metres(ticks) - baseline_m;
    if (std::fabs(diff_m) > baseline_m + 1.0f) {
      ++counters_.rejected;
    } else {
      ++counters_.tdoas;
      made = true;
      if (out != nullptr) {
        for (int k = 0; k < 3; ++k) {
          out->anchor0_m[k] = sa.position_m[k];
          out->anchor1_m[k] = pos_b[k];
        }
        out->distance_diff_m = diff_m;
        out->std_m = config_.std_m;
        out->id0 = e.peer_id;
        out->id1 = src_id;
      }
    }
  }
  sb.valid = true;
  sb.seq = beacon.seq;
  sb.tx = beacon.tx_timestamp;
  sb.rx = rx_timestamp;
  position_from_mm(beacon.position_mm, sb.position_m);
  return made;
}

}  // namespace landloc::swarm

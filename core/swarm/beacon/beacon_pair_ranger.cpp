// SPDX-License-Identifier: MIT
#include "core/swarm/beacon/beacon_pair_ranger.hpp"

#include "core/uwb/device_time.hpp"
#include "core/uwb/ranging/ds_twr.hpp"

namespace landloc::swarm {

const BeaconPairRanger::Kept* BeaconPairRanger::kept(int ad, uint8_t seq) const {
  for (const Kept& k : kept_[ad]) {
    if (k.valid && k.seq == seq) return &k;
  }
  return nullptr;
}

bool BeaconPairRanger::interval(uint64_t later, uint64_t earlier, uint32_t* out) const {
  const int64_t d = uwb::diff40(later, earlier);
  if (d <= 0 || d > static_cast<int64_t>(config_.max_interval_ticks)) return false;
  *out = static_cast<uint32_t>(d);
  return true;
}

int BeaconPairRanger::on_beacon(uint8_t src_id, const Beacon& beacon, PairRange* out) {
  const int b = static_cast<int>(src_id) - config_.first_ad_id;
  const int m = config_.anchors > kMaxBeaconAnchors ? kMaxBeaconAnchors : config_.anchors;
  if (b < 0 || b >= m) {
    ++counters_.ignored;
    return 0;
  }
  ++counters_.beacons;
  Kept b2;
  b2.valid = true;
  b2.seq = beacon.seq;
  b2.tx = beacon.tx_timestamp;
  for (uint8_t k = 0; k < beacon.entry_count && k < kMaxBeaconPeers; ++k) {
    const int a = static_cast<int>(beacon.entries[k].peer_id) - config_.first_ad_id;
    if (a < 0 || a >= m || a == b) continue;
    b2.named_mask = static_cast<uint16_t>(b2.named_mask | (1u << a));
    b2.named_seq[a] = beacon.entries[k].peer_seq;
    b2.named_rx_low[a] = static_cast<uint32_t>(beacon.entries[k].rx_timestamp);
    b2.named_rx_high[a] = static_cast<uint8_t>(beacon.entries[k].rx_timestamp >> 32);
  }
  int n = 0;
  for (int a = 0; a < m; ++a) {
    if (!b2.names(a)) continue;
    // b2 names a2; a2 names b1; b1 names a1.
    const Kept* a2 = kept(a, b2.named_seq[a]);
    const Kept* b1 = a2 != nullptr && a2->names(b) ? kept(b, a2->named_seq[b]) : nullptr;
    const Kept* a1 = b1 != nullptr && b1->names(a) ? kept(a, b1->named_seq[a]) : nullptr;
    if (a1 == nullptr) {
      ++counters_.open;
      continue;
    }
    uint32_t ra = 0, da = 0, db = 0, rb = 0;
    float tof_ticks = 0.0f;
    const bool ok = interval(a2->rx(b), a1->tx, &ra) && interval(a2->tx, a2->rx(b), &da) &&
                    interval(b1->tx, b1->rx(a), &db) && interval(b2.rx(a), b1->tx, &rb) &&
                    uwb::ds_twr_tof_ticks(ra, db, rb, da, &tof_ticks);
    const float d = uwb::ticks_to_metres(tof_ticks);
    if (!ok || !(d >= -1.0f && d <= config_.max_range_m)) {
      ++counters_.rejected;
      continue;
    }
    ++counters_.ranges;
    out[n].initiator_index = static_cast<uint8_t>(a);
    out[n].responder_index = static_cast<uint8_t>(b);
    out[n].distance_m = d;
    ++n;
  }
  kept_[b][next_[b]] = b2;
  next_[b] = static_cast<uint8_t>((next_[b] + 1) % kKept);
  return n;
}

}  // namespace landloc::swarm

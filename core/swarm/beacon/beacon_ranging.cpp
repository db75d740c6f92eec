// SPDX-License-Identifier: MIT
#include "core/swarm/beacon/beacon_ranging.hpp"

#include "core/uwb/device_time.hpp"
#include "core/uwb/ranging/ds_twr.hpp"

namespace landloc::swarm {

BeaconRanger::Heard* BeaconRanger::heard_slot(uint8_t peer_id) {
  Heard* free_slot = nullptr;
  for (Heard& h : heard_) {
    if (h.valid && h.id == peer_id) return &h;
    if (!h.valid && free_slot == nullptr) free_slot = &h;
  }
  return free_slot;
}

const BeaconRanger::Sent* BeaconRanger::sent(uint8_t seq) const {
  for (const Sent& s : sent_) {
    if (s.valid && s.seq == seq) return &s;
  }
  return nullptr;
}

bool BeaconRanger::interval(uint64_t later, uint64_t earlier, uint32_t* out) const {
  const int64_t d = uwb::diff40(later, earlier);
  if (d <= 0 || d > static_cast<int64_t>(config_.max_interval_ticks)) return false;
  *out = static_cast<uint32_t>(d);
  return true;
}

void BeaconRanger::prepare(uint8_t seq, uint64_t tx_timestamp, Beacon* beacon) {
  Sent& s = sent_[next_sent_];
  next_sent_ = (next_sent_ + 1) % kSentKept;
  s = Sent{};
  s.valid = true;
  s.seq = seq;
  s.tx = tx_timestamp;
  beacon->seq = seq;
  beacon->tx_timestamp = tx_timestamp;
  beacon->entry_count = 0;
  for (const Heard& h : heard_) {
    uint32_t age = 0;
    if (!h.valid || !interval(tx_timestamp, h.rx, &age)) continue;
    BeaconEntry& e = beacon->entries[beacon->entry_count++];
    e.peer_id = h.id;
    e.peer_seq = h.seq;
    e.rx_timestamp = h.rx;
    s.named[s.count++] = h;
  }
}

void BeaconRanger::forget_sent(uint8_t seq) {
  for (Sent& s : sent_) {
    if (s.valid && s.seq == seq) s.valid = false;
  }
}

bool BeaconRanger::on_beacon(uint8_t peer_id, const Beacon& beacon, uint64_t rx_timestamp, BeaconRange* out) {
  ++counters_.beacons_heard;
  bool closed = false;
  // The final (this beacon) names our response b1 ...
  const BeaconEntry* e = beacon.entry_for(config_.own_id);
  const Sent* b1 = e != nullptr ? sent(e->peer_seq) : nullptr;
  // ... which named the peer's poll a1.
  const Heard* a1 = nullptr;
  if (b1 != nullptr) {
    for (uint8_t i = 0; i < b1->count; ++i) {
      if (b1->named[i].id == peer_id) a1 = &b1->named[i];
    }
  }
  if (e != nullptr && b1 != nullptr && a1 != nullptr) {
    uint32_t ra = 0, da = 0, db = 0, rb = 0;
    float tof_ticks = 0.0f;
    const bool ok = interval(e->rx_timestamp, a1->tx, &ra) && interval(beacon.tx_timestamp, e->rx_timestamp, &da) &&
                    interval(b1->tx, a1->rx, &db) && interval(rx_timestamp, b1->tx, &rb) &&
                    uwb::ds_twr_tof_ticks(ra, db, rb, da, &tof_ticks);
    const float d = uwb::ticks_to_metres(tof_ticks);
    if (ok && d >= -1.0f && d <= config_.max_range_m) {
      ++counters_.ranges;
      closed = true;
      if (out != nullptr) {
        out->peer_id = peer_id;
        out->distance_m = d;
        position_from_mm(beacon.position_mm, out->peer_position_m);
        out->rx_timestamp = rx_timestamp;
        out->exchange_ticks = ra + da + db + rb;
      }
    } else {
      ++counters_.rejected;
    }
  } else {
    ++counters_.no_triple;
  }
  Heard* h = heard_slot(peer_id);
  if (h == nullptr) {
    ++counters_.peers_full;
  } else {
    h->valid = true;
    h->id = peer_id;
    h->seq = beacon.seq;
    h->tx = beacon.tx_timestamp;
    h->rx = rx_timestamp;
  }
  return closed;
}

}  // namespace landloc::swarm

// SPDX-License-Identifier: MIT
#include "loco_algorithm.hpp"

#include <new>

namespace landloc::cf {

bool same_config(const AppConfig& a, const AppConfig& b) {
  for (int i = 0; i < 3; ++i) {
    if (a.position_m[i] != b.position_m[i]) return false;
  }
  return a.role == b.role && a.id == b.id && a.first_peer == b.first_peer && a.peer_count == b.peer_count &&
         a.poll_period_ms == b.poll_period_ms && a.method == b.method && a.range_std_dev_m == b.range_std_dev_m &&
         a.radio.tx_antenna_delay_ticks == b.radio.tx_antenna_delay_ticks &&
         a.radio.rx_antenna_delay_ticks == b.radio.rx_antenna_delay_ticks &&
         a.radio.min_delay_lead_ticks == b.radio.min_delay_lead_ticks &&
         a.twr.reply_delay_uus == b.twr.reply_delay_uus && a.twr.rx_delay_uus == b.twr.rx_delay_uus &&
         a.twr.rx_timeout_uus == b.twr.rx_timeout_uus && a.twr.ss_clock_correction == b.twr.ss_clock_correction &&
         a.twr.watchdog_us == b.twr.watchdog_us;
}

void LocoAlgorithm::init(dwDevice_s* dev, const AppConfig& config, RangeSink* sink, ClockUs clock) {
  config_ = config;
  sink_ = sink;
  clock_ = clock;
  radio_.attach(dev, config_.radio);
  build();
}

void LocoAlgorithm::build() {
  // Placement construction over trivially destructible objects: nothing to destroy first.
  node_ = new (node_storage_) uwb::Node(config_.id);
  initiator_ = new (initiator_storage_) uwb::TwrInitiator(*node_, config_.twr, this);
  responder_ = new (responder_storage_) uwb::TwrResponder(*node_, config_.twr, this);
  radio_.attach(radio_.device(), config_.radio);
  deadline_armed_ = false;
  poll_index_ = 0;
  const uint64_t now = clock_();
  // Spread anchors over one period by id, so that anchors switched on together do not start in
  // lockstep (a real TDMA schedule is core/swarm's job).
  next_poll_us_ = now + uint64_t{config_.poll_period_ms} * 1000u * (config_.id % 8u + 1u) / 8u;
  arm(node_->resume(radio_));
}

void LocoAlgorithm::update_config(const AppConfig& config) {
  if (!initialized() || same_config(config, config_)) return;
  if (node_->owner() != nullptr || initiator_->busy() || responder_->busy()) return;  // after the exchange
  config_ = config;
  build();
}

void LocoAlgorithm::arm(uwb::TimeoutUs timeout_us) {
  if (timeout_us == uwb::kNoTimeout) {
    deadline_armed_ = false;
    return;
  }
  deadline_armed_ = true;
  deadline_us_ = clock_() + timeout_us;
}

void LocoAlgorithm::deliver(const uwb::RadioEvent& event) { arm(node_->on_event(radio_, event)); }

uint32_t LocoAlgorithm::on_event(LocoEvent event) {
  if (!initialized()) return kWaitForeverMs;
  uwb::RadioEvent ev;
  switch (event) {
    case LocoEvent::PacketSent: deliver(radio_.tx_done_event()); break;
    case LocoEvent::PacketReceived: deliver(radio_.rx_good_event()); break;
    case LocoEvent::ReceiveTimeout:
      ev.type = uwb::RadioEventType::RxTimeout;
      deliver(ev);
      break;
    case LocoEvent::ReceiveFailed:
      ev.type = uwb::RadioEventType::RxError;
      deliver(ev);
      break;
    case LocoEvent::Timeout:
      if (deadline_armed_ && clock_() >= deadline_us_) {
        ++counters_.software_timeouts;
        ev.type = uwb::RadioEventType::SoftwareTimeout;
        deliver(ev);
      } else {
        ++counters_.spurious_wakes;
      }
      break;
  }
  maybe_poll();
  return next_wait_ms();
}

void LocoAlgorithm::maybe_poll() {
  if (!polling()) return;
  const uint64_t now = clock_();
  if (now < next_poll_us_ || node_->owner() != nullptr) return;
  const uint8_t peer = static_cast<uint8_t>(config_.first_peer + poll_index_ % config_.peer_count);
  poll_index_ = static_cast<uint8_t>((poll_index_ + 1u) % config_.peer_count);
  const uwb::StartResult r = initiator_->start(radio_, peer, config_.method, config_.position_m);
  if (r.status == uwb::RangeStatus::Ok) {
    ++counters_.polls_started;
    arm(r.timeout_us);
  } else {
    ++counters_.polls_refused;
  }
  const uint64_t period_us = uint64_t{config_.poll_period_ms} * 1000u;
  next_poll_us_ += period_us;
  if (next_poll_us_ <= now) next_poll_us_ = now + period_us;  // late: skip, never burst
}

uint32_t LocoAlgorithm::next_wait_ms() const {
  bool any = false;
  uint64_t until = 0;
  if (deadline_armed_) {
    any = true;
    until = deadline_us_;
  }
  if (polling() && (!any || next_poll_us_ < until)) {
    any = true;
    until = next_poll_us_;
  }
  if (!any) return kWaitForeverMs;
  const uint64_t now = clock_();
  if (until <= now) return 1;
  const uint64_t ms = (until - now + 999u) / 1000u;
  return ms >= kWaitForeverMs ? kWaitForeverMs - 1 : static_cast<uint32_t>(ms);
}

void LocoAlgorithm::on_range(const uwb::RangeResult& result) {
  if (result.status != uwb::RangeStatus::Ok) {
    ++counters_.ranges_failed;
    return;
  }
  ++counters_.ranges_ok;
  if (result.local_is_initiator || !result.has_range || !result.has_peer_position) return;
  remember_anchor(result.peer_id, result.peer_position_m);
  if (sink_ != nullptr && config_.role == UwbRole::Tag) {
    sink_->on_distance(result.peer_id, result.peer_position_m, result.range_m, config_.range_std_dev_m);
    ++counters_.distances_out;
  }
}

void LocoAlgorithm::remember_anchor(uint8_t id, const float position_m[3]) {
  KnownAnchor* slot = nullptr;
  for (KnownAnchor& a : anchors_) {
    if (a.valid && a.id == id) {
      slot = &a;
      break;
    }
    if (!a.valid && slot == nullptr) slot = &a;
  }
  if (slot == nullptr) return;  // table full: the first kMaxAnchors anchors heard are kept
  slot->id = id;
  slot->valid = true;
  for (int i = 0; i < 3; ++i) slot->position_m[i] = position_m[i];
}

bool LocoAlgorithm::anchor_position(uint8_t anchor_id, float out_m[3]) const {
  for (const KnownAnchor& a : anchors_) {
    if (a.valid && a.id == anchor_id) {
      for (int i = 0; i < 3; ++i) out_m[i] = a.position_m[i];
      return true;
    }
  }
  return false;
}

uint8_t LocoAlgorithm::anchor_ids(uint8_t* out, int max_count) const {
  uint8_t n = 0;
  for (const KnownAnchor& a : anchors_) {
    if (a.valid && n < max_count) out[n++] = a.id;
  }
  return n;
}

}  // namespace landloc::cf

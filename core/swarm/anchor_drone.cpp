// SPDX-License-Identifier: MIT
#include "core/swarm/anchor_drone.hpp"

#include "core/swarm/role_clock.hpp"
#include "core/swarm/swarm_messages.hpp"
#include "core/uwb/device_time.hpp"

namespace landloc::swarm {
AnchorDroneRole::AnchorDroneRole(uwb::Node& node, uwb::TwrInitiator& initiator, uwb::Messenger& messenger,
                                 const AnchorDroneConfig& config)
    : node_(node), initiator_(initiator), messenger_(messenger), config_(config) {
  node_.set_monitor(this);
}

void AnchorDroneRole::set_position(const float position_m[3]) {
  for (int i = 0; i < 3; ++i) position_m_[i] = position_m[i];
}

void AnchorDroneRole::set_position(const float position_m[3], uint8_t version) {
  set_position(position_m);
  has_version_ = true;
  version_ = version;
}

void AnchorDroneRole::listen(uwb::Radio& radio, bool on) {
  awake_ = on;
  node_.set_listening(on);
  if (node_.owner() == nullptr) node_.resume(radio);
}

uwb::TimeoutUs AnchorDroneRole::start(uwb::Radio& radio) {
  running_ = true;
  const uint64_t now = radio.device_time_ticks();
  poll_pending_ = leader();
  next_poll_ticks_ = now;
  next_md_ = 0;
  synced_ = heard_this_cycle_ = timed_by_leader_ = false;
  heard_timing_poll_ = false;
  // A follower listens until it hears AD0; the leader only needs its radio for its exchanges.
  listen(radio, !leader() || !config_.radio_off_between_slots);
  return act(radio);
}

void AnchorDroneRole::stop(uwb::Radio& radio) {
  running_ = false;
  poll_pending_ = false;
  listen(radio, true);  // back to a plain USL responder
}

void AnchorDroneRole::announce_mission_drones(uint8_t n) {
  if (!leader() || n == 0) return;
  config_.mission_drones = n;
  announce_pending_ = true;
}

void AnchorDroneRole::poll(uwb::Radio& radio, uint8_t md) {
  const uint8_t dst = static_cast<uint8_t>(config_.first_md_id + md);
  const uwb::StartResult r = has_version_ ? initiator_.start(radio, dst, uwb::TwrMethod::DoubleSided3, position_m_, version_)
                                          : initiator_.start(radio, dst, uwb::TwrMethod::DoubleSided3, position_m_);
  if (r.status == uwb::RangeStatus::Ok) {
    ++counters_.polls_started;
    node_timer_.note(radio, r.timeout_us);
  } else {
    ++counters_.polls_refused;
  }
}

void AnchorDroneRole::on_frame_heard(const uwb::Frame& frame, const uwb::RadioEvent& event) {
  if (!running_) return;
  uint8_t n = 0;
  if (frame.src == ad_id(0) && decode_md_count(frame, &n)) {
    config_.mission_drones = n;
    ++counters_.md_count_broadcasts_heard;
    return;
  }
  const bool poll = frame.type == uwb::FrameType::RangeInitCoords || frame.type == uwb::FrameType::RangeInit;
  const int k = static_cast<int>(frame.src) - config_.first_ad_id;  // index of the polling AD
  if (leader() || !poll || !is_md(frame.dst) || k < 0 || k >= config_.index) return;
  // AD0 times the cycle. A lower follower's poll re-times it only when AD0's was not heard, so
  // the followers stay in step with each other if AD0 dies (free-running, their crystals would
  // drift apart by up to 2 × 10 ppm: a 3 ms slot is lost within a few minutes).
  if (k != 0 && heard_this_cycle_) return;
  if (k == 0) {
    ++counters_.leader_polls_heard;
  } else {
    ++counters_.lower_polls_heard;
  }
  learn_md_count(static_cast<uint8_t>(k), static_cast<uint8_t>(frame.dst - config_.first_md_id), event.timestamp_ticks);
  synced_ = true;
  heard_this_cycle_ = true;
  timed_by_leader_ = true;
  // AD_k's poll RMARKER left at about event.timestamp (ToF ≪ slot): our slot starts (i−k)·slot later.
  next_poll_ticks_ = uwb::add40(event.timestamp_ticks, static_cast<int64_t>(us_to_ticks(uint64_t(config_.index - k) * config_.slot_us)));
  next_md_ = static_cast<uint8_t>(frame.dst - config_.first_md_id);
  poll_pending_ = true;
}

// AD0 announces a changed MD count once, in a broadcast a follower can lose (then it would serve
// the old count's MDs on every cycle it misses AD0's poll, and after AD0's death for good). The
// polls that time the follower say it as well: AD_k polls MD 0 … N−1 in turn, one MD per cycle,
// so a poll of MD j ≥ N means N > j, and a poll of MD 0 exactly one cycle after AD_k's poll of
// MD k' means N = k' + 1 (a cycle without AD_k's poll — lost, refused, or AD0's broadcast in its
// slot — tells nothing). With security on, these polls are sealed and counter-protected.
void AnchorDroneRole::learn_md_count(uint8_t k, uint8_t md, uint64_t rx_ticks) {
  uint8_t n = config_.mission_drones;
  if (md >= n) {
    n = static_cast<uint8_t>(md + 1);
  } else if (md == 0 && heard_timing_poll_ && timing_poll_ad_ == k && timing_poll_md_ + 1u < n) {
    const int64_t cycle = static_cast<int64_t>(us_to_ticks(uint64_t{config_.anchors} * config_.slot_us));
    const int64_t off = uwb::diff40(rx_ticks, timing_poll_ticks_) - cycle;
    const int64_t half_slot = static_cast<int64_t>(us_to_ticks(config_.slot_us / 2));
    if (off > -half_slot && off < half_slot) n = static_cast<uint8_t>(timing_poll_md_ + 1);
  }
  if (n != config_.mission_drones) {
    config_.mission_drones = n;
    ++counters_.md_count_from_polls;
  }
  heard_timing_poll_ = true;
  timing_poll_ad_ = k;
  timing_poll_md_ = md;
  timing_poll_ticks_ = rx_ticks;
}

uwb::TimeoutUs AnchorDroneRole::on_event(uwb::Radio& radio, const uwb::RadioEvent& event) {
  node_timer_.forward(node_, radio, event);
  return node_timer_.merge(radio, act(radio));
}

uwb::TimeoutUs AnchorDroneRole::act(uwb::Radio& radio) {
  if (!running_) return uwb::kNoTimeout;
  const uint64_t now = radio.device_time_ticks();
  const uint64_t cycle = us_to_ticks(uint64_t{config_.anchors} * config_.slot_us);
  const bool exchange_running = initiator_.busy() || node_.owner() != nullptr;

  if (poll_pending_ && !exchange_running && uwb::diff40(next_poll_ticks_, now) <= kDueTicks) {
    if (leader() && announce_pending_) {
      // The broadcast takes AD0's slot this cycle.
      uint8_t payload[2];
      const uint8_t n = encode_md_count(config_.mission_drones, payload);
      if (messenger_.send_msg(radio, uwb::kBroadcastId, payload, n) == uwb::MessageStatus::Ok) announce_pending_ = false;
    } else {
      if (!leader() && !timed_by_leader_) ++counters_.leader_polls_missed;
      poll(radio, next_md_);
    }
    const uint8_t n_md = config_.mission_drones == 0 ? 1 : config_.mission_drones;
    next_md_ = static_cast<uint8_t>((next_md_ + 1) % n_md);
    next_poll_ticks_ = uwb::add40(next_poll_ticks_, static_cast<int64_t>(cycle));
    if (!leader()) {
      // Predict AD0's next poll (one cycle on) and keep that slot unless a heard poll re-times it.
      const int64_t back = static_cast<int64_t>(us_to_ticks(uint64_t{config_.index} * config_.slot_us + config_.wake_guard_us));
      wake_ticks_ = uwb::add40(next_poll_ticks_, -back);
      heard_this_cycle_ = timed_by_leader_ = false;
    }
  }

  if (config_.radio_off_between_slots && !initiator_.busy() && node_.owner() == nullptr) {
    const bool should_listen = !leader() && (!synced_ || (!heard_this_cycle_ && uwb::diff40(now, wake_ticks_) >= 0));
    if (should_listen != awake_) listen(radio, should_listen);
  }

  // Next action: the pending poll, or (follower) the wake-up.
  int64_t next = poll_pending_ ? uwb::diff40(next_poll_ticks_, now) : INT64_MAX;
  if (!leader() && !awake_) {
    const int64_t w = uwb::diff40(wake_ticks_, now);
    if (w > 0 && w < next) next = w;
  }
  if (next == INT64_MAX) return uwb::kNoTimeout;
  return timeout_until(uwb::add40(now, next), now);
}

}  // namespace landloc::swarm

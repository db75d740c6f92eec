// SPDX-License-Identifier: MIT
// A landed anchor-drone answering chained broadcast DS-TWR (issue 14, item 3;
// broadcast_schedule.hpp). On a mission-drone's poll, AD_i answers `response_offset_us(i)` after it
// (its own clock). The poll is also the final of the MD's previous round, so the response carries
// the AD's two intervals of that round (Db, Rb: broadcast_frames.hpp) and the MD ranges. The AD
// keeps, per MD, its last response's TX time and reply interval (16 B × 128 MDs), nothing else.
// Power (issue 14, item 5): the receiver is off from a poll to guard_us before the next MD's poll
// is due (W4R after the response, hardware-timed), and on from then until a poll comes.
#pragma once

#include <cstdint>

#include "core/swarm/broadcast_twr/broadcast_auth.hpp"
#include "core/swarm/broadcast_twr/broadcast_frames.hpp"
#include "core/swarm/broadcast_twr/broadcast_schedule.hpp"
#include "core/uwb/node.hpp"
#include "core/uwb/radio.hpp"

namespace landloc::swarm {

struct BroadcastResponderConfig {
  uint8_t index = 0;        // i: the i-th response of every round
  uint8_t first_ad_id = 0;  // UWB id of AD_i = first_ad_id + i
  uint8_t first_md_id = 10; // MD_j = first_md_id + j, j < schedule.mission_drones
  BroadcastSchedule schedule{};
  uint32_t guard_us = 40;   // receiver on this long before the next poll's preamble is due
};

struct BroadcastResponderCounters {
  uint32_t polls = 0;
  uint32_t responses_sent = 0;
  uint32_t tx_refused = 0;      // the delayed TX was late or the radio busy
  uint32_t intervals_sent = 0;  // responses that carried the MD's previous round (Db, Rb)
  uint32_t frames_ignored = 0;  // foreign, malformed, or from outside the swarm
  uint32_t frames_used = 0;     // polls answered (what the AD acted on)
  uint32_t frames_rejected = 0; // polls that failed authentication (reasons: the FrameAuth's counters)
};

class BroadcastResponderRole final : public uwb::EventHandler {
 public:
  explicit BroadcastResponderRole(const BroadcastResponderConfig& config) : config_(config) {}

  bool set_position(const float position_m[3]);
  // Frame authentication (broadcast_auth.hpp; nullptr: off): only verified polls are answered, and
  // responses go out sealed. The schedule must then be sealed_broadcast_schedule().
  void set_auth(uwb::FrameAuth* auth) { auth_ = auth; }
  uwb::TimeoutUs start(uwb::Radio& radio);
  void stop(uwb::Radio& radio);
  bool running() const { return running_; }
  uwb::TimeoutUs on_event(uwb::Radio& radio, const uwb::RadioEvent& event) override;

  const BroadcastResponderCounters& counters() const { return counters_; }
  uint8_t id() const { return static_cast<uint8_t>(config_.first_ad_id + config_.index); }

 private:
  enum class Phase : uint8_t { Listening, Responding };
  void on_poll(uwb::Radio& radio, uint64_t poll_rx, const BroadcastPoll& poll, uint8_t md);
  uwb::TimeoutUs listen(uwb::Radio& radio);
  int md_index(uint8_t id) const;

  BroadcastResponderConfig config_;
  uwb::FrameAuth* auth_ = nullptr;
  bool running_ = false;
  Phase phase_ = Phase::Listening;
  int16_t position_mm_[3] = {0, 0, 0};
  uint8_t round_md_ = 0;         // the MD index of the response in flight
  uint64_t round_deadline_ = 0;  // a TxDone that never comes is given up after this instant (own ticks)
  // Per MD, this AD's last response: what its next poll closes.
  struct LastResponse {
    uint64_t resp_tx = 0;
    uint32_t db = 0;
    uint8_t seq = 0;
    bool valid = false;
  };
  LastResponse last_[kMaxMissionDrones] = {};
  BroadcastResponderCounters counters_{};
};

}  // namespace landloc::swarm

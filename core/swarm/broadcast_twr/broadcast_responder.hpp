// SPDX-License-Identifier: MIT
// A landed anchor-drone answering broadcast DS-TWR (issue 14, item 3; broadcast_schedule.hpp).
// On a mission-drone's poll, AD_i answers `response_offset_us(i)` after it (its own clock) and
// opens its receiver for the final only around the instant it is due; the final carries the MD's
// poll TX, final TX and the RX time of every response it heard, so AD_i ranges (broadcast_ranging)
// and returns the range to the MD in its response to the MD's next poll.
// Why the AD computes and the range comes back one round later: the MD's final is one frame
// whatever M, and the MD's MCU, which also flies the drone and runs the EKF, does no ranging
// arithmetic; the AD holds the only instant the MD lacks (its final RX time), so the
// alternative — the MD computing — also needs a later AD frame: the latency (one cycle, 15 ms with
// 8 MDs) is the same either way, and the AD's response has a fixed length (10 bytes).
// Power (issue 14, item 5): the receiver is off from a poll to the final's window (guard_us
// before its preamble), and on between a final and the next MD's poll.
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
  uint32_t guard_us = 40;   // receiver on this long before the final's preamble is due
};

struct BroadcastResponderCounters {
  uint32_t polls = 0;
  uint32_t responses_sent = 0;
  uint32_t tx_refused = 0;      // the delayed TX was late or the radio busy
  uint32_t ranges = 0;          // finals that gave a range
  uint32_t finals_missed = 0;   // no final (or none naming us) after our response
  uint32_t bad_timestamps = 0;  // a final whose intervals cannot belong to the round
  uint32_t frames_ignored = 0;  // foreign, malformed, or from outside the swarm
  uint32_t frames_used = 0;     // polls answered and finals ranged from (what the AD acted on)
  uint32_t frames_rejected = 0; // finals that failed authentication (reasons: the FrameAuth's counters)
};

class BroadcastResponderRole final : public uwb::EventHandler {
 public:
  explicit BroadcastResponderRole(const BroadcastResponderConfig& config) : config_(config) {}

  bool set_position(const float position_m[3]);
  // Frame authentication (broadcast_auth.hpp; nullptr: off): responses go out sealed, only
  // verified finals are ranged from. The schedule must then be sealed_broadcast_schedule().
  void set_auth(uwb::FrameAuth* auth) { auth_ = auth; }
  uwb::TimeoutUs start(uwb::Radio& radio);
  void stop(uwb::Radio& radio);
  bool running() const { return running_; }
  uwb::TimeoutUs on_event(uwb::Radio& radio, const uwb::RadioEvent& event) override;

  const BroadcastResponderCounters& counters() const { return counters_; }
  uint8_t id() const { return static_cast<uint8_t>(config_.first_ad_id + config_.index); }
  // The range to MD_j from its last round (mm; kNoRangeMm when none).
  uint16_t last_range_mm(uint8_t j) const { return j < kMaxMissionDrones ? last_range_mm_[j] : kNoRangeMm; }

 private:
  enum class Phase : uint8_t { Listening, Responding, AwaitingFinal };
  void on_poll(uwb::Radio& radio, const uwb::RadioEvent& event, uint8_t md);
  void on_final(const uwb::RadioEvent& event, const BroadcastFinal& final_msg, uint8_t md);
  uwb::TimeoutUs listen(uwb::Radio& radio);
  int md_index(uint8_t id) const;

  BroadcastResponderConfig config_;
  uwb::FrameAuth* auth_ = nullptr;
  bool running_ = false;
  Phase phase_ = Phase::Listening;
  int16_t position_mm_[3] = {0, 0, 0};
  // The round in progress.
  uint8_t round_md_ = 0;
  uint8_t round_seq_ = 0;
  uint64_t poll_rx_ = 0;
  uint64_t resp_tx_ = 0;
  uint64_t round_deadline_ = 0;  // the round is abandoned after this instant (own ticks)
  // What goes back to each MD in its next round.
  uint8_t last_seq_[kMaxMissionDrones] = {};
  uint16_t last_range_mm_[kMaxMissionDrones] = {};
  BroadcastResponderCounters counters_{};
};

}  // namespace landloc::swarm

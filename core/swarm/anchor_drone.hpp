// SPDX-License-Identifier: MIT
// Anchor-drone ranging role (paper §IV): once landed, an AD serves the mission-drones. AD0 leads:
// it polls MD_j every M·slot (DS-TWR 3-way, the poll carrying its position, so the MD gets the
// range and learns where the anchor is). AD_i overhears AD0's poll of MD_j and polls the same MD
// i·slot later. Between its own exchanges an AD turns its receiver off, and a follower wakes
// just before AD0's next poll; if it misses that poll it takes its timing from a lower
// follower's poll of the same MD, or else keeps the predicted schedule.
#pragma once

#include <cstdint>

#include "core/uwb/messaging.hpp"
#include "core/uwb/node.hpp"
#include "core/swarm/role_clock.hpp"
#include "core/swarm/tdma_schedule.hpp"
#include "core/uwb/ranging/twr_initiator.hpp"

namespace landloc::swarm {

struct AnchorDroneConfig {
  uint8_t index = 0;           // i: 0 leads
  uint8_t anchors = 4;         // M
  uint8_t mission_drones = 4;  // N (AD0 uses it; changeable by broadcast)
  uint8_t first_ad_id = 0;     // UWB id of AD_i = first_ad_id + i
  uint8_t first_md_id = 10;    // UWB id of MD_j = first_md_id + j
  uint32_t slot_us = 3000;     // paper §V-C
  bool radio_off_between_slots = true;
  uint32_t wake_guard_us = 800;  // a follower listens from this long before AD0's expected poll
};

struct AnchorDroneCounters {
  uint32_t polls_started = 0;
  uint32_t polls_refused = 0;      // the initiator was busy or the radio refused
  uint32_t leader_polls_heard = 0;
  uint32_t leader_polls_missed = 0;  // a follower polled on its predicted schedule
  uint32_t lower_polls_heard = 0;    // follower: cycles timed by a lower follower (AD0 unheard)
  uint32_t md_count_broadcasts_heard = 0;  // follower: AD0's MD-count broadcasts taken
  uint32_t md_count_from_polls = 0;        // follower: MD-count changes read from the timing polls
};

class AnchorDroneRole final : public uwb::EventHandler, public uwb::FrameMonitor {
 public:
  AnchorDroneRole(uwb::Node& node, uwb::TwrInitiator& initiator, uwb::Messenger& messenger,
                  const AnchorDroneConfig& config);

  // The position this AD announces in its polls: its landing estimate, or the ASL result.
  void set_position(const float position_m[3]);
  // The same, as solution `version` of a survey that keeps running (issue 15, item 4): the polls
  // carry the version, and an MD that sees it change slews to the changed position smoothly.
  void set_position(const float position_m[3], uint8_t version);
  const float* position() const { return position_m_; }

  // Begin serving mission-drones (after landing); returns the timeout to arm.
  uwb::TimeoutUs start(uwb::Radio& radio);
  void stop(uwb::Radio& radio);
  bool running() const { return running_; }

  // AD0 only: tell every AD the changed number of mission-drones (a broadcast in AD0's next slot).
  // A follower that loses the broadcast still learns the count from AD0's polls (on_frame_heard):
  // they go to MD 0 … N−1 in turn, one per cycle, and are sealed with security on.
  void announce_mission_drones(uint8_t n);
  uint8_t mission_drones() const { return config_.mission_drones; }

  uwb::TimeoutUs on_event(uwb::Radio& radio, const uwb::RadioEvent& event) override;
  void on_frame_heard(const uwb::Frame& frame, const uwb::RadioEvent& event) override;

  const AnchorDroneCounters& counters() const { return counters_; }
  const AnchorDroneConfig& config() const { return config_; }

 private:
  bool leader() const { return config_.index == 0; }
  uint8_t ad_id(uint8_t i) const { return static_cast<uint8_t>(config_.first_ad_id + i); }
  bool is_md(uint8_t id) const { return id >= config_.first_md_id && id - config_.first_md_id < kMaxMissionDrones; }
  uwb::TimeoutUs act(uwb::Radio& radio);
  void poll(uwb::Radio& radio, uint8_t md);
  void listen(uwb::Radio& radio, bool on);

  uwb::Node& node_;
  uwb::TwrInitiator& initiator_;
  uwb::Messenger& messenger_;
  AnchorDroneConfig config_;
  float position_m_[3] = {0, 0, 0};
  bool has_version_ = false;
  uint8_t version_ = 0;
  bool running_ = false;
  AnchorDroneCounters counters_{};

  // Everything in device ticks (40-bit), compared with wrap-safe differences.
  uint64_t next_poll_ticks_ = 0;  // leader: next poll; follower: its pending poll
  bool poll_pending_ = false;
  uint8_t next_md_ = 0;           // index j of the MD of the pending/next poll
  uint64_t wake_ticks_ = 0;       // follower: listen from here
  bool awake_ = true;
  bool synced_ = false;            // follower: has heard AD0 at least once
  bool heard_this_cycle_ = false;  // follower: AD0's poll of this cycle was heard
  bool timed_by_leader_ = false;   // follower: the pending poll was timed from a heard poll
  NodeTimer node_timer_;
  bool announce_pending_ = false;
  // Follower: the last poll that timed it (for the MD count read from the polls).
  bool heard_timing_poll_ = false;
  uint8_t timing_poll_ad_ = 0, timing_poll_md_ = 0;
  uint64_t timing_poll_ticks_ = 0;
  void learn_md_count(uint8_t k, uint8_t md, uint64_t rx_ticks);
};

}  // namespace landloc::swarm

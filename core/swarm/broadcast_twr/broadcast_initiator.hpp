// SPDX-License-Identifier: MIT
// A mission-drone ranging by chained broadcast DS-TWR (issue 14, item 3; broadcast_schedule.hpp):
// once per cycle, in its round, it polls all ADs at once and collects their staggered responses.
// Its next poll is the final of that round: each AD's response to it carries the AD's two
// intervals (Db, Rb), and the MD, which holds the other two (its poll TX, that AD's response RX,
// its next poll TX), ranges (broadcast_ranging.hpp). A missing response costs that AD's range only.
// Why the MD computes: the alternative, the AD computing as in the unchained form, needs the MD's
// timestamps in a frame after the responses — the final (one more frame, 2.07 instead of 1.71 ms
// per round) or the next poll (M × 6 bytes longer, its MAC verified by every AD inside the reply
// turnaround when security is on); a range is ≈ 200 instructions (mcu_instructions →
// broadcast_range), four per round, nothing for an MCU that also flies. The latency is one cycle
// either way.
// Timing: MD0 keeps the schedule; MD_j polls one round after MD_{j−1}'s poll, which it hears in a
// short window before its own round (a dead or absent predecessor leaves it on its own cycle;
// after `resync_after_cycles` cycles without it, the MD listens one whole cycle and follows the
// lowest MD it hears). An MD that has not polled yet listens one cycle first and takes its round
// from any MD it hears, so a late MD falls into the schedule without disturbing it.
// Power (issue 14, item 5): the receiver is on only in the predecessor's window and for the
// responses of its own round; the radio sleeps from the end of its round to `wake_up_us` before
// the next window.
#pragma once

#include <cstdint>

#include "core/swarm/broadcast_twr/broadcast_auth.hpp"
#include "core/swarm/broadcast_twr/broadcast_frames.hpp"
#include "core/swarm/broadcast_twr/broadcast_schedule.hpp"
#include "core/uwb/node.hpp"
#include "core/uwb/radio.hpp"
#include "core/uwb/ranging/twr_types.hpp"

namespace landloc::swarm {

struct BroadcastInitiatorConfig {
  uint8_t index = 0;         // j: round j of the cycle
  uint8_t first_md_id = 10;  // UWB id of MD_j = first_md_id + j
  uint8_t first_ad_id = 0;   // AD_i = first_ad_id + i answers i-th
  BroadcastSchedule schedule{};
  bool duty_cycled = true;          // false: the receiver is on whenever the MD is not transmitting
  uint32_t program_lead_us = 300;   // a delayed TX is programmed this long before its RMARKER (≥ 139 µs)
  uint32_t guard_us = 40;           // receiver on this long before a frame's preamble is due
  uint32_t wake_up_us = 600;        // REFERENCE.md §3: ≈ 0.5 ms from sleep
  // The predecessor's window opens this much earlier still: for a host whose software timers fire
  // late (the Crazyflie's Loco deck task waits in whole ms: 1000); 0 where they fire on time.
  uint32_t early_us = 0;
  uint8_t resync_after_cycles = 3;
};

struct BroadcastInitiatorCounters {
  uint32_t polls_sent = 0;
  uint32_t responses = 0;          // responses of our rounds heard
  uint32_t missing_responses = 0;  // ADs not heard in a round we polled
  uint32_t ranges = 0;             // ranges handed to the observer
  uint32_t bad_timestamps = 0;     // returned intervals that cannot belong to our previous round
  uint32_t tx_refused = 0;         // a delayed poll late or refused
  uint32_t retimed = 0;            // rounds timed from another MD's poll
  uint32_t resyncs = 0;            // whole cycles listened to find the schedule again
  uint32_t frames_ignored = 0;     // foreign, malformed, other MDs' responses
  uint32_t frames_used = 0;        // responses taken into a round (what the MD acted on)
  uint32_t frames_rejected = 0;    // responses and polls that failed authentication (reasons: the FrameAuth's counters)
};

class BroadcastInitiatorRole final : public uwb::EventHandler {
 public:
  explicit BroadcastInitiatorRole(const BroadcastInitiatorConfig& config) : config_(config) {}
  // Each range arrives as a RangeResult with the AD's announced position. local_is_initiator is
  // false although the MD polled: the MD's range handler (MissionDroneRole) takes anchor ranges as
  // the ones it did not initiate, the paper's TDMA convention, where the AD polls.
  void set_observer(uwb::RangingObserver* observer) { observer_ = observer; }

  // Frame authentication (broadcast_auth.hpp; nullptr: off): the poll goes out sealed, only verified
  // responses are taken (their RX time into the round, their intervals into a range), and only a
  // verified poll of another MD re-times us. The schedule must then be sealed_broadcast_schedule().
  void set_auth(uwb::FrameAuth* auth) { auth_ = auth; }

  uwb::TimeoutUs start(uwb::Radio& radio);
  void stop(uwb::Radio& radio);
  bool running() const { return running_; }
  uwb::TimeoutUs on_event(uwb::Radio& radio, const uwb::RadioEvent& event) override;

  const BroadcastInitiatorCounters& counters() const { return counters_; }
  uint8_t id() const { return static_cast<uint8_t>(config_.first_md_id + config_.index); }
  // The RMARKER of the next poll, own device time (for tests of the schedule).
  uint64_t planned_poll_ticks() const { return planned_; }

 private:
  enum class Phase : uint8_t { Listening, Asleep, Waking, PredecessorWindow, Idle, PollProgrammed, Collecting };
  uwb::TimeoutUs advance(uwb::Radio& radio);
  uwb::TimeoutUs between_rounds(uwb::Radio& radio);
  uwb::TimeoutUs program_poll(uwb::Radio& radio);
  uwb::TimeoutUs end_round(uwb::Radio& radio, bool polled);
  uwb::TimeoutUs collect(uwb::Radio& radio);
  void on_response(const uwb::RadioEvent& event);
  void on_other_poll(const uint8_t* frame, uint64_t rx_ticks, uint64_t now);
  void plan_from(uint8_t k, uint64_t rx_ticks, uint64_t now);
  uwb::TimeoutUs until(uint64_t target, uint64_t now) const;
  uint64_t window_end() const;

  BroadcastInitiatorConfig config_;
  uwb::RangingObserver* observer_ = nullptr;
  uwb::FrameAuth* auth_ = nullptr;
  bool running_ = false;
  bool ever_polled_ = false;
  Phase phase_ = Phase::Listening;
  uint64_t phase_until_ = 0;  // when the current phase ends (own ticks)
  uint64_t planned_ = 0;      // RMARKER of the next (or current) poll
  uint8_t seq_ = 0;
  uint64_t poll_tx_ = 0;
  struct Heard {
    uint8_t ad_id = 0;
    uint64_t resp_rx = 0;  // MD device time
  };
  uint8_t heard_count_ = 0;
  Heard heard_[kMaxBroadcastAnchors] = {};
  // The previous round, which this round's poll closed.
  bool prev_polled_ = false;
  uint8_t prev_seq_ = 0;
  uint64_t prev_poll_tx_ = 0;
  uint8_t prev_heard_count_ = 0;
  Heard prev_heard_[kMaxBroadcastAnchors] = {};
  uint8_t timing_index_ = 0xFF;   // the MD whose poll timed our next round (0xFF: none)
  bool heard_predecessor_ = false;
  bool resync_ = false;
  uint8_t silent_cycles_ = 0;
  BroadcastInitiatorCounters counters_{};
};

}  // namespace landloc::swarm

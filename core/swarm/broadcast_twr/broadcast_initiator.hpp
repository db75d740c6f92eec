// SPDX-License-Identifier: MIT
// A mission-drone ranging by broadcast DS-TWR (issue 14, item 3; broadcast_schedule.hpp): once
// per cycle, in its round, it polls all ADs at once, collects their staggered responses, and
// sends one final with the RX time of each response it heard. Each AD ranges from the final and
// returns the range in its response to the MD's next poll (broadcast_responder.hpp says why);
// a missing response costs that AD's range only, never the others'.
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
  uint8_t resync_after_cycles = 3;
};

struct BroadcastInitiatorCounters {
  uint32_t polls_sent = 0;
  uint32_t finals_sent = 0;
  uint32_t responses = 0;          // responses of our rounds heard
  uint32_t missing_responses = 0;  // ADs not heard in a round we polled
  uint32_t ranges = 0;             // ranges handed to the observer
  uint32_t tx_refused = 0;         // a delayed TX late or refused (poll or final)
  uint32_t retimed = 0;            // rounds timed from another MD's poll
  uint32_t resyncs = 0;            // whole cycles listened to find the schedule again
  uint32_t frames_ignored = 0;     // foreign, malformed, other MDs' responses/finals
  uint32_t frames_used = 0;        // responses taken into a round (what the MD acted on)
  uint32_t frames_rejected = 0;    // responses that failed authentication (reasons: the FrameAuth's counters)
};

class BroadcastInitiatorRole final : public uwb::EventHandler {
 public:
  explicit BroadcastInitiatorRole(const BroadcastInitiatorConfig& config) : config_(config) {}
  // Each range arrives as a RangeResult with the AD's announced position; local_is_initiator is
  // false because the AD measured it (the MD only receives it), as in the paper's TDMA mode.
  void set_observer(uwb::RangingObserver* observer) { observer_ = observer; }

  // Frame authentication (broadcast_auth.hpp; nullptr: off): the final goes out sealed, only
  // verified responses are taken (their RX time into the final, their range to the observer).
  // The schedule must then be sealed_broadcast_schedule().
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
  enum class Phase : uint8_t { Listening, Asleep, Waking, PredecessorWindow, Idle, PollProgrammed, Collecting, FinalProgrammed };
  uwb::TimeoutUs advance(uwb::Radio& radio);
  uwb::TimeoutUs between_rounds(uwb::Radio& radio);
  uwb::TimeoutUs program_poll(uwb::Radio& radio);
  uwb::TimeoutUs program_final(uwb::Radio& radio);
  uwb::TimeoutUs end_round(uwb::Radio& radio, bool final_sent);
  uwb::TimeoutUs collect(uwb::Radio& radio);
  void on_response(const uwb::RadioEvent& event);
  void on_other_poll(const uwb::RadioEvent& event, uint64_t now);
  void plan_from(uint8_t k, uint64_t rx_ticks, uint64_t now);
  uwb::TimeoutUs until(uint64_t target, uint64_t now) const;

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
  uint8_t heard_count_ = 0;
  BroadcastFinalEntry heard_[kMaxBroadcastAnchors] = {};
  bool prev_final_sent_ = false;
  uint8_t prev_seq_ = 0;
  uint8_t timing_index_ = 0xFF;   // the MD whose poll timed our next round (0xFF: none)
  bool heard_predecessor_ = false;
  bool resync_ = false;
  uint8_t silent_cycles_ = 0;
  BroadcastInitiatorCounters counters_{};
};

}  // namespace landloc::swarm

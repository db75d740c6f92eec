// SPDX-License-Identifier: MIT
#include "core/swarm/broadcast_twr/broadcast_initiator.hpp"

#include "core/swarm/beacon/beacon_frame.hpp"
#include "core/swarm/broadcast_twr/broadcast_ranging.hpp"
#include "core/swarm/role_clock.hpp"
#include "core/uwb/device_time.hpp"
#include "core/uwb/frame.hpp"

namespace landloc::swarm {
namespace {
constexpr uint8_t kNone = 0xFF;
constexpr uint32_t kPollBytes = uwb::kHeaderLength + kBroadcastPollPayload + uwb::kFcsLength;
constexpr uint32_t kResponseBytes = uwb::kHeaderLength + kBroadcastResponsePayload + uwb::kFcsLength;
// A programmed TX whose TxDone has not come this long after its RMARKER is abandoned.
constexpr uint32_t kTxWatchdogUs = 1000;
constexpr uint32_t kHandlerLatencyUs = 150;
int64_t ticks(uint64_t us) { return static_cast<int64_t>(us_to_ticks(us)); }
}  // namespace

uwb::TimeoutUs BroadcastInitiatorRole::until(uint64_t target, uint64_t now) const { return timeout_until(target, now); }

// The end of our round's response window: the last response's end + guard.
uint64_t BroadcastInitiatorRole::window_end() const {
  const BroadcastSchedule& s = config_.schedule;
  return uwb::add40(planned_, ticks(s.last_response_offset_us() +
                                    frame_tail_us(broadcast_air_bytes(kResponseBytes, auth_ != nullptr)) + config_.guard_us));
}

uwb::TimeoutUs BroadcastInitiatorRole::start(uwb::Radio& radio) {
  const BroadcastSchedule& s = config_.schedule;
  if (!s.valid() || config_.index >= s.mission_drones || config_.program_lead_us < kPreambleAndSfdUs + 20) return uwb::kNoTimeout;
  running_ = true;
  ever_polled_ = prev_polled_ = heard_predecessor_ = resync_ = false;
  timing_index_ = kNone;
  silent_cycles_ = 0;
  const uint64_t now = radio.device_time_ticks();
  // Listen one whole cycle before the first poll: another MD's poll tells us our round.
  planned_ = uwb::add40(now, ticks(uint64_t{s.cycle_us()} + s.round_offset_us(config_.index)));
  phase_ = Phase::Listening;
  phase_until_ = uwb::add40(planned_, -ticks(config_.program_lead_us));
  radio.receive(0);
  return until(phase_until_, now);
}

void BroadcastInitiatorRole::stop(uwb::Radio& radio) {
  running_ = false;
  radio.idle();
}

void BroadcastInitiatorRole::plan_from(uint8_t k, uint64_t rx_ticks, uint64_t now) {
  const BroadcastSchedule& s = config_.schedule;
  const int64_t offset_us = static_cast<int64_t>(s.round_offset_us(config_.index)) - static_cast<int64_t>(s.round_offset_us(k));
  uint64_t t = uwb::add40(rx_ticks, offset_us >= 0 ? ticks(static_cast<uint64_t>(offset_us)) : -ticks(static_cast<uint64_t>(-offset_us)));
  while (uwb::diff40(t, now) < ticks(config_.program_lead_us) + kDueTicks) t = uwb::add40(t, ticks(s.cycle_us()));
  planned_ = t;
  timing_index_ = k;
}

void BroadcastInitiatorRole::on_other_poll(const uint8_t* frame, uint64_t rx_ticks, uint64_t now) {
  const int k = static_cast<int>(frame[1]) - config_.first_md_id;
  if (k < 0 || k >= config_.schedule.mission_drones || k == config_.index) {
    ++counters_.frames_ignored;
    return;
  }
  const auto kk = static_cast<uint8_t>(k);
  // Before our first poll any MD's round tells us ours (the lowest heard wins); afterwards only
  // our predecessor re-times us, or, while resynchronizing, the lowest MD below us.
  bool takes = false;
  if (!ever_polled_) {
    takes = timing_index_ == kNone || kk < timing_index_;
  } else if (kk < config_.index) {
    takes = kk + 1 == config_.index || (resync_ && (timing_index_ == kNone || kk < timing_index_));
  }
  if (kk + 1 == config_.index) heard_predecessor_ = true;
  if (takes) plan_from(kk, rx_ticks, now);
}

void BroadcastInitiatorRole::on_response(const uwb::RadioEvent& event) {
  uint8_t src = 0, dst = 0;
  BroadcastResponse r;
  uint8_t plain[uwb::kMaxFrameLength];
  size_t plain_length = 0;
  const BroadcastOpen opened = open_broadcast(auth_, kBroadcastResponseType, event.data, event.frame_length, plain, &plain_length);
  if (opened == BroadcastOpen::Rejected) {
    ++counters_.frames_rejected;
    return;
  }
  if (opened != BroadcastOpen::Ok ||
      decode_broadcast_response(plain, plain_length, &src, &dst, &r) != BroadcastDecodeStatus::Ok || dst != id() ||
      r.seq != seq_) {
    ++counters_.frames_ignored;
    return;
  }
  const int i = static_cast<int>(src) - config_.first_ad_id;
  if (i < 0 || i >= config_.schedule.anchors) {
    ++counters_.frames_ignored;
    return;
  }
  for (uint8_t h = 0; h < heard_count_; ++h) {
    if (heard_[h].ad_id == src) return;  // a duplicate
  }
  heard_[heard_count_].ad_id = src;
  heard_[heard_count_].resp_rx = event.timestamp_ticks;
  ++heard_count_;
  ++counters_.responses;
  ++counters_.frames_used;
  // The intervals of our previous round with this AD, closed by this round's poll.
  if (r.last_rb == 0 || !prev_polled_ || r.last_seq != prev_seq_) return;
  const Heard* before = nullptr;
  for (uint8_t h = 0; h < prev_heard_count_; ++h) {
    if (prev_heard_[h].ad_id == src) before = &prev_heard_[h];
  }
  if (before == nullptr) return;  // we did not hear it then
  const BroadcastSchedule& s = config_.schedule;
  BroadcastRoundTimes t;
  t.poll_tx = prev_poll_tx_;
  t.resp_rx = before->resp_rx;
  t.next_poll_tx = poll_tx_;
  t.db = r.last_db;
  t.rb = r.last_rb;
  // A reply is at most the last response's offset; the poll-to-poll interval one cycle, or a
  // little less or more when a predecessor's poll re-timed it (half a cycle either way).
  const int64_t max_reply = ticks(s.last_response_offset_us() + 100u);
  const int64_t max_cycle = ticks(uint64_t{s.cycle_us()} * 3u / 2u + s.round_us());
  float tof = 0.0f;
  if (!broadcast_tof_ticks(t, max_reply, max_cycle, &tof)) {
    ++counters_.bad_timestamps;
    return;
  }
  uwb::RangeResult out;
  out.status = uwb::RangeStatus::Ok;
  out.method = uwb::TwrMethod::DoubleSided3;
  out.local_is_initiator = false;  // see set_observer
  out.peer_id = src;
  out.sequence = r.last_seq;
  out.has_range = true;
  out.range_m = uwb::ticks_to_metres(tof);
  out.tof_ticks = tof;
  out.has_peer_position = true;
  position_from_mm(r.position_mm, out.peer_position_m);
  out.last_rx_ticks = event.timestamp_ticks;
  ++counters_.ranges;
  if (observer_ != nullptr) observer_->on_range(out);
}

uwb::TimeoutUs BroadcastInitiatorRole::program_poll(uwb::Radio& radio) {
  const uint64_t now = radio.device_time_ticks();
  // A round that came too close (a late event) is skipped rather than sent late.
  if (uwb::diff40(planned_, now) < ticks(kPreambleAndSfdUs + 10)) {
    ++counters_.tx_refused;
    return end_round(radio, false);
  }
  radio.idle();
  BroadcastPoll poll;
  poll.seq = seq_;
  uint8_t bytes[uwb::kMaxFrameLength];
  const size_t length = seal_broadcast(auth_, bytes, encode_broadcast_poll(poll, id(), bytes, sizeof bytes), sizeof bytes);
  uwb::TxRequest tx;
  tx.data = bytes;
  tx.length = static_cast<uint16_t>(length);
  tx.delayed = true;
  tx.tx_time_ticks = planned_;
  // The receiver comes on in hardware right after the poll (W4R), before AD0's preamble, and stays
  // on to the end of the response window (re-armed after each response).
  const BroadcastSchedule& s = config_.schedule;
  tx.wait_for_response = true;
  tx.rx_delay_uus = 0;
  tx.rx_timeout_uus = static_cast<uint16_t>(
      (s.last_response_offset_us() + frame_tail_us(broadcast_air_bytes(kResponseBytes, auth_ != nullptr)) + config_.guard_us) *
      1000u / 1026u);
  if (length == 0 || radio.transmit(tx) != uwb::RadioStatus::Ok) {
    ++counters_.tx_refused;
    return end_round(radio, false);
  }
  ++counters_.polls_sent;
  if (timing_index_ != kNone) ++counters_.retimed;
  ever_polled_ = true;
  heard_count_ = 0;
  phase_ = Phase::PollProgrammed;
  phase_until_ = uwb::add40(planned_, ticks(kTxWatchdogUs));
  return until(phase_until_, now);
}

// Receiver on for what is left of the response window (the last response's end + guard).
uwb::TimeoutUs BroadcastInitiatorRole::collect(uwb::Radio& radio) {
  const BroadcastSchedule& s = config_.schedule;
  const uint64_t now = radio.device_time_ticks();
  const int64_t left_us = ticks_to_us(uwb::diff40(window_end(), now));
  if (heard_count_ < s.anchors && left_us > 1) {
    radio.receive(static_cast<uint16_t>(left_us > 0xFFFF ? 0xFFFF : left_us));
  } else {
    radio.idle();
  }
  return until(phase_until_, now);
}

uwb::TimeoutUs BroadcastInitiatorRole::end_round(uwb::Radio& radio, bool polled) {
  const BroadcastSchedule& s = config_.schedule;
  radio.idle();
  if (polled) counters_.missing_responses += static_cast<uint32_t>(s.anchors - heard_count_);
  // This round becomes the one our next poll closes (a round not polled closes nothing).
  prev_polled_ = polled && heard_count_ > 0;
  prev_seq_ = seq_;
  prev_poll_tx_ = poll_tx_;
  prev_heard_count_ = heard_count_;
  for (uint8_t h = 0; h < heard_count_; ++h) prev_heard_[h] = heard_[h];
  ++seq_;
  // Our next round, one cycle on, unless our predecessor's poll re-times it.
  const uint64_t now = radio.device_time_ticks();
  planned_ = uwb::add40(planned_, ticks(s.cycle_us()));
  while (uwb::diff40(planned_, now) < ticks(config_.program_lead_us) + kDueTicks) planned_ = uwb::add40(planned_, ticks(s.cycle_us()));
  timing_index_ = kNone;
  if (config_.index > 0 && ever_polled_) {
    if (resync_) {
      resync_ = false;
      silent_cycles_ = 0;
    } else if (!heard_predecessor_ && ++silent_cycles_ >= config_.resync_after_cycles) {
      resync_ = true;
      ++counters_.resyncs;
    } else if (heard_predecessor_) {
      silent_cycles_ = 0;
    }
  }
  heard_predecessor_ = false;
  return between_rounds(radio);
}

// From the end of a round to the next poll: sleep, wake, listen for the predecessor, idle.
uwb::TimeoutUs BroadcastInitiatorRole::between_rounds(uwb::Radio& radio) {
  const BroadcastSchedule& s = config_.schedule;
  const uint64_t now = radio.device_time_ticks();
  const uint64_t program_at = uwb::add40(planned_, -ticks(config_.program_lead_us));
  if (!config_.duty_cycled || resync_ || !ever_polled_) {
    radio.receive(0);
    phase_ = Phase::Listening;
    phase_until_ = program_at;
    return until(phase_until_, now);
  }
  const bool window = config_.index > 0;
  const uint64_t window_from =
      uwb::add40(planned_, -ticks(uint64_t{s.round_us()} + kPreambleAndSfdUs + config_.guard_us + config_.early_us));
  const uint64_t awake_from = window ? window_from : program_at;
  const uint64_t wake_at = uwb::add40(awake_from, -ticks(config_.wake_up_us));
  if (uwb::diff40(wake_at, now) > kDueTicks) {
    radio.sleep();
    phase_ = Phase::Asleep;
    phase_until_ = wake_at;
  } else {
    phase_ = Phase::Waking;  // too close to sleep: stay awake, transceiver off
    radio.idle();
    phase_until_ = uwb::diff40(awake_from, now) > 0 ? awake_from : now;
  }
  return until(phase_until_, now);
}

uwb::TimeoutUs BroadcastInitiatorRole::advance(uwb::Radio& radio) {
  const BroadcastSchedule& s = config_.schedule;
  const uint64_t now = radio.device_time_ticks();
  switch (phase_) {
    case Phase::Listening:
    case Phase::Idle:
      return program_poll(radio);
    case Phase::Asleep: {
      radio.wake();
      phase_ = Phase::Waking;
      const uint64_t program_at = uwb::add40(planned_, -ticks(config_.program_lead_us));
      phase_until_ = config_.index > 0
                         ? uwb::add40(planned_, -ticks(uint64_t{s.round_us()} + kPreambleAndSfdUs + config_.guard_us + config_.early_us))
                         : program_at;
      return until(phase_until_, now);
    }
    case Phase::Waking:
      if (config_.index == 0) return program_poll(radio);
      if (radio.receive(0) != uwb::RadioStatus::Ok) return 20;  // still waking: try again shortly
      phase_ = Phase::PredecessorWindow;
      // The predecessor's poll: its preamble, the RMARKER, its 37-µs tail, and a guard either side.
      phase_until_ = uwb::add40(planned_, -ticks(s.round_us()) + ticks(2 * config_.guard_us + frame_tail_us(kPollBytes)));
      return until(phase_until_, now);
    case Phase::PredecessorWindow:
      radio.idle();
      phase_ = Phase::Idle;
      phase_until_ = uwb::add40(planned_, -ticks(config_.program_lead_us));
      return until(phase_until_, now);
    case Phase::PollProgrammed:
      radio.idle();  // the watchdog: no TxDone
      ++counters_.tx_refused;
      return end_round(radio, false);
    case Phase::Collecting:
      return end_round(radio, true);
  }
  return uwb::kNoTimeout;
}

uwb::TimeoutUs BroadcastInitiatorRole::on_event(uwb::Radio& radio, const uwb::RadioEvent& event) {
  if (!running_) return uwb::kNoTimeout;
  const uint64_t now = radio.device_time_ticks();
  const BroadcastSchedule& s = config_.schedule;
  switch (event.type) {
    case uwb::RadioEventType::TxDone:
      if (phase_ == Phase::PollProgrammed) {
        poll_tx_ = event.timestamp_ticks;
        phase_ = Phase::Collecting;
        // The round ends when every AD has answered, or at the latest when the window has closed
        // and a response received at its end has reached us (the 150-µs worst interrupt-to-handler
        // latency, REFERENCE.md §3).
        phase_until_ = uwb::add40(window_end(), ticks(kHandlerLatencyUs));
        return until(phase_until_, now);  // the receiver is on already (W4R)
      }
      return until(phase_until_, now);
    case uwb::RadioEventType::RxGood: {
      const uint8_t type = usl_type_of(event.data, event.frame_length);
      if (phase_ == Phase::Collecting) {
        if ((type & static_cast<uint8_t>(~uwb::kAuthFlag)) == kBroadcastResponseType) {
          on_response(event);
        } else {
          ++counters_.frames_ignored;
        }
        if (heard_count_ >= s.anchors) return end_round(radio, true);
        return collect(radio);
      }
      uint8_t plain[uwb::kMaxFrameLength];
      size_t plain_length = 0;
      BroadcastPoll p;
      const BroadcastOpen opened = open_broadcast(auth_, kBroadcastPollType, event.data, event.frame_length, plain, &plain_length);
      if (opened == BroadcastOpen::Ok && decode_broadcast_poll(plain, plain_length, nullptr, &p) == BroadcastDecodeStatus::Ok) {
        on_other_poll(plain, event.timestamp_ticks, now);
      } else {
        ++(opened == BroadcastOpen::Rejected ? counters_.frames_rejected : counters_.frames_ignored);
      }
      if (phase_ == Phase::PredecessorWindow && heard_predecessor_) {
        radio.idle();
        phase_ = Phase::Idle;
        phase_until_ = uwb::add40(planned_, -ticks(config_.program_lead_us));
        return until(phase_until_, now);
      }
      if (phase_ == Phase::Listening) {
        phase_until_ = uwb::add40(planned_, -ticks(config_.program_lead_us));  // perhaps re-timed
        radio.receive(0);
      } else if (phase_ == Phase::PredecessorWindow) {
        radio.receive(0);
      }
      return until(phase_until_, now);
    }
    case uwb::RadioEventType::RxTimeout:
    case uwb::RadioEventType::RxError:
      if (phase_ == Phase::Collecting) return collect(radio);
      if (phase_ == Phase::Listening || phase_ == Phase::PredecessorWindow) radio.receive(0);
      return until(phase_until_, now);
    case uwb::RadioEventType::SoftwareTimeout:
      if (uwb::diff40(now, phase_until_) >= -kDueTicks) return advance(radio);
      return until(phase_until_, now);
  }
  return uwb::kNoTimeout;
}

}  // namespace landloc::swarm

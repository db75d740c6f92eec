// SPDX-License-Identifier: MIT
#include "core/swarm/broadcast_twr/broadcast_responder.hpp"

#include "core/swarm/broadcast_twr/broadcast_ranging.hpp"
#include "core/swarm/role_clock.hpp"
#include "core/uwb/device_time.hpp"
#include "core/uwb/frame.hpp"
#include "core/uwb/ranging/twr_payloads.hpp"

namespace landloc::swarm {
namespace {
constexpr uint32_t kResponseBytes = uwb::kHeaderLength + kBroadcastResponsePayload + uwb::kFcsLength;
constexpr uint32_t kFinalBytesMax = uwb::kHeaderLength + kBroadcastFinalFixed + kMaxBroadcastAnchors * kBroadcastFinalEntry +
                                    uwb::kFcsLength;
// A sealed final of 16 ADs: 4 + 12 + 96 + 12 (trailer) + 2 = 126 bytes, within the 127 of a frame.
static_assert(kFinalBytesMax + uwb::kAuthTrailerLength <= uwb::kMaxFrameLength, "a sealed final of 16 ADs fits a frame");
// A round left hanging (no TxDone, no final, no receiver timeout) is abandoned this long after
// the final was due: every wait has a bound.
constexpr uint32_t kRoundWatchdogUs = 1000;
}  // namespace

bool BroadcastResponderRole::set_position(const float position_m[3]) {
  int16_t mm[3];
  if (!uwb::position_to_mm(position_m, mm)) return false;
  for (int k = 0; k < 3; ++k) position_mm_[k] = mm[k];
  return true;
}

int BroadcastResponderRole::md_index(uint8_t id) const {
  const int j = static_cast<int>(id) - config_.first_md_id;
  return j >= 0 && j < config_.schedule.mission_drones ? j : -1;
}

uwb::TimeoutUs BroadcastResponderRole::start(uwb::Radio& radio) {
  if (!config_.schedule.valid() || config_.index >= config_.schedule.anchors) return uwb::kNoTimeout;
  for (uint16_t& r : last_range_mm_) r = kNoRangeMm;
  running_ = true;
  return listen(radio);
}

void BroadcastResponderRole::stop(uwb::Radio& radio) {
  running_ = false;
  phase_ = Phase::Listening;
  radio.idle();
}

uwb::TimeoutUs BroadcastResponderRole::listen(uwb::Radio& radio) {
  phase_ = Phase::Listening;
  // Between rounds the next poll may come at any time (an MD joins, one is gone): listen.
  if (radio.receive(0) != uwb::RadioStatus::Ok) return 100;  // busy: try again shortly
  return uwb::kNoTimeout;
}

void BroadcastResponderRole::on_poll(uwb::Radio& radio, const uwb::RadioEvent& event, uint8_t md) {
  BroadcastPoll poll;
  decode_broadcast_poll(event.data, event.frame_length, nullptr, &poll);
  ++counters_.polls;
  const BroadcastSchedule& s = config_.schedule;
  const uint64_t planned = uwb::add40(event.timestamp_ticks, static_cast<int64_t>(us_to_ticks(s.response_offset_us(config_.index))));
  const int j = md_index(md);
  BroadcastResponse r;
  r.seq = poll.seq;
  for (int k = 0; k < 3; ++k) r.position_mm[k] = position_mm_[k];
  r.last_seq = last_seq_[j];
  r.last_range_mm = last_range_mm_[j];
  uint8_t bytes[uwb::kMaxFrameLength];
  const size_t length = seal_broadcast(auth_, bytes, encode_broadcast_response(r, id(), md, bytes, sizeof bytes), sizeof bytes);
  const bool sealed = auth_ != nullptr;
  // The receiver comes back (hardware-timed, W4R) guard_us before the final's preamble.
  const int64_t to_final_us = static_cast<int64_t>(s.final_offset_us()) - s.response_offset_us(config_.index) -
                              frame_tail_us(broadcast_air_bytes(kResponseBytes, sealed)) - kPreambleAndSfdUs - config_.guard_us;
  uwb::TxRequest tx;
  tx.data = bytes;
  tx.length = static_cast<uint16_t>(length);
  tx.delayed = true;
  tx.tx_time_ticks = planned;
  tx.wait_for_response = true;
  tx.rx_delay_uus = to_final_us > 0 ? static_cast<uint32_t>(to_final_us * 1000 / 1026) : 0;  // 1 uus ≈ 1.026 µs
  tx.rx_timeout_uus = static_cast<uint16_t>(2 * config_.guard_us + kPreambleAndSfdUs +
                                            frame_tail_us(broadcast_air_bytes(kFinalBytesMax, sealed)));
  if (length == 0 || radio.transmit(tx) != uwb::RadioStatus::Ok) {
    ++counters_.tx_refused;
    return;
  }
  ++counters_.frames_used;
  phase_ = Phase::Responding;
  round_md_ = md;
  round_seq_ = poll.seq;
  poll_rx_ = event.timestamp_ticks;
  resp_tx_ = uwb::predicted_tx_timestamp(planned, radio.tx_antenna_delay_ticks());
  // What we had for this MD has gone out; the next final brings its successor.
  last_range_mm_[j] = kNoRangeMm;
  round_deadline_ = uwb::add40(event.timestamp_ticks, static_cast<int64_t>(us_to_ticks(s.final_offset_us() + kRoundWatchdogUs)));
}

void BroadcastResponderRole::on_final(const uwb::RadioEvent& event, const BroadcastFinal& f, uint8_t md) {
  const BroadcastFinalEntry* e = f.entry_for(id());
  if (md != round_md_ || f.seq != round_seq_ || e == nullptr) {
    ++counters_.finals_missed;  // another round's final, or the MD never heard our response
    return;
  }
  ++counters_.frames_used;
  BroadcastRoundTimes t;
  t.poll_tx = f.poll_tx;
  t.resp_rx = e->resp_rx;
  t.final_tx = f.final_tx;
  t.poll_rx = poll_rx_;
  t.resp_tx = resp_tx_;
  t.final_rx = event.timestamp_ticks;
  float tof = 0.0f;
  const int64_t max_round = static_cast<int64_t>(us_to_ticks(config_.schedule.round_us()));
  if (!broadcast_tof_ticks(t, max_round, &tof)) {
    ++counters_.bad_timestamps;
    return;
  }
  const float mm = uwb::ticks_to_metres(tof) * 1000.0f;
  const int j = md_index(md);
  // A range a little below zero (noise at contact) is sent as 0; beyond 65.5 m it is no range.
  last_range_mm_[j] = mm < 0.0f ? uint16_t{0} : (mm < 65534.5f ? static_cast<uint16_t>(mm + 0.5f) : kNoRangeMm);
  last_seq_[j] = f.seq;
  if (last_range_mm_[j] != kNoRangeMm) ++counters_.ranges;
}

uwb::TimeoutUs BroadcastResponderRole::on_event(uwb::Radio& radio, const uwb::RadioEvent& event) {
  if (!running_) return uwb::kNoTimeout;
  const uint64_t now = radio.device_time_ticks();
  switch (event.type) {
    case uwb::RadioEventType::TxDone:
      if (phase_ == Phase::Responding) {
        ++counters_.responses_sent;
        phase_ = Phase::AwaitingFinal;  // W4R turns the receiver on for the final
        return timeout_until(round_deadline_, now);
      }
      return listen(radio);
    case uwb::RadioEventType::RxGood: {
      const uint8_t type = usl_type_of(event.data, event.frame_length);
      const int j = event.frame_length >= uwb::kMinFrameLength && event.data != nullptr ? md_index(event.data[1]) : -1;
      BroadcastPoll p;
      if (type == kBroadcastPollType && j >= 0 &&
          decode_broadcast_poll(event.data, event.frame_length, nullptr, &p) == BroadcastDecodeStatus::Ok) {
        if (phase_ == Phase::AwaitingFinal) ++counters_.finals_missed;
        on_poll(radio, event, event.data[1]);
        if (phase_ == Phase::Responding) return timeout_until(round_deadline_, now);
        return listen(radio);
      }
      bool rejected = false;
      if ((type & static_cast<uint8_t>(~uwb::kAuthFlag)) == kBroadcastFinalType && j >= 0 && phase_ == Phase::AwaitingFinal) {
        uint8_t plain[uwb::kMaxFrameLength];
        size_t plain_length = 0;
        const BroadcastOpen opened = open_broadcast(auth_, kBroadcastFinalType, event.data, event.frame_length, plain, &plain_length);
        rejected = opened == BroadcastOpen::Rejected;
        BroadcastFinal f;
        if (opened == BroadcastOpen::Ok && decode_broadcast_final(plain, plain_length, nullptr, &f) == BroadcastDecodeStatus::Ok) {
          on_final(event, f, plain[1]);
          return listen(radio);
        }
      }
      ++(rejected ? counters_.frames_rejected : counters_.frames_ignored);
      // A frame in the final's window that is not the final: the window continues to its end.
      if (phase_ == Phase::AwaitingFinal && uwb::diff40(round_deadline_, now) > 0) {
        radio.receive(static_cast<uint16_t>(2 * config_.guard_us + kPreambleAndSfdUs +
                                            frame_tail_us(broadcast_air_bytes(kFinalBytesMax, auth_ != nullptr))));
        return timeout_until(round_deadline_, now);
      }
      return listen(radio);
    }
    case uwb::RadioEventType::RxTimeout:
    case uwb::RadioEventType::RxError:
      if (phase_ == Phase::AwaitingFinal) ++counters_.finals_missed;
      return listen(radio);
    case uwb::RadioEventType::SoftwareTimeout:
      if (phase_ != Phase::Listening && uwb::diff40(now, round_deadline_) >= -kDueTicks) {
        // The watchdog: a TX that never completed or a window that never closed.
        radio.idle();
        if (phase_ == Phase::Responding) ++counters_.tx_refused;
        if (phase_ == Phase::AwaitingFinal) ++counters_.finals_missed;
        return listen(radio);
      }
      if (phase_ == Phase::Listening) return listen(radio);
      return timeout_until(round_deadline_, now);
  }
  return uwb::kNoTimeout;
}

}  // namespace landloc::swarm

// SPDX-License-Identifier: MIT
#include "core/swarm/broadcast_twr/broadcast_responder.hpp"

#include "core/swarm/role_clock.hpp"
#include "core/uwb/device_time.hpp"
#include "core/uwb/frame.hpp"
#include "core/uwb/ranging/twr_payloads.hpp"

namespace landloc::swarm {
namespace {
constexpr uint32_t kResponseBytes = uwb::kHeaderLength + kBroadcastResponsePayload + uwb::kFcsLength;
// A response whose TxDone has not come this long after its RMARKER is given up: every wait has a bound.
constexpr uint32_t kTxWatchdogUs = 1000;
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
  for (LastResponse& l : last_) l = LastResponse{};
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

void BroadcastResponderRole::on_poll(uwb::Radio& radio, uint64_t poll_rx, const BroadcastPoll& poll, uint8_t md) {
  ++counters_.polls;
  const BroadcastSchedule& s = config_.schedule;
  const uint64_t planned = uwb::add40(poll_rx, static_cast<int64_t>(us_to_ticks(s.response_offset_us(config_.index))));
  const int j = md_index(md);
  LastResponse& last = last_[j];
  BroadcastResponse r;
  r.seq = poll.seq;
  for (int k = 0; k < 3; ++k) r.position_mm[k] = position_mm_[k];
  // This poll is the final of the MD's previous round: its RX time closes our interval Rb.
  if (last.valid) {
    const int64_t rb = uwb::diff40(poll_rx, last.resp_tx);
    if (rb > 0) {
      r.last_seq = last.seq;
      r.last_db = last.db;
      r.last_rb = static_cast<uint64_t>(rb);
    }
  }
  last.valid = false;
  uint8_t bytes[uwb::kMaxFrameLength];
  const size_t length = seal_broadcast(auth_, bytes, encode_broadcast_response(r, id(), md, bytes, sizeof bytes), sizeof bytes);
  // The receiver comes back (hardware-timed, W4R) guard_us before the next MD's poll is due, and
  // stays on until a poll comes.
  const int64_t to_next_us = static_cast<int64_t>(s.round_us()) - s.response_offset_us(config_.index) -
                             frame_tail_us(broadcast_air_bytes(kResponseBytes, auth_ != nullptr)) - kPreambleAndSfdUs - config_.guard_us;
  uwb::TxRequest tx;
  tx.data = bytes;
  tx.length = static_cast<uint16_t>(length);
  tx.delayed = true;
  tx.tx_time_ticks = planned;
  tx.wait_for_response = true;
  tx.rx_delay_uus = to_next_us > 0 ? static_cast<uint32_t>(to_next_us * 1000 / 1026) : 0;  // 1 uus ≈ 1.026 µs
  tx.rx_timeout_uus = 0;
  if (length == 0 || radio.transmit(tx) != uwb::RadioStatus::Ok) {
    ++counters_.tx_refused;
    return;
  }
  ++counters_.frames_used;
  if (r.last_rb != 0) ++counters_.intervals_sent;
  phase_ = Phase::Responding;
  round_md_ = static_cast<uint8_t>(j);
  last.resp_tx = uwb::predicted_tx_timestamp(planned, radio.tx_antenna_delay_ticks());
  last.db = static_cast<uint32_t>(uwb::diff40(last.resp_tx, poll_rx));
  last.seq = poll.seq;
  last.valid = true;
  round_deadline_ = uwb::add40(planned, static_cast<int64_t>(us_to_ticks(kTxWatchdogUs)));
}

uwb::TimeoutUs BroadcastResponderRole::on_event(uwb::Radio& radio, const uwb::RadioEvent& event) {
  if (!running_) return uwb::kNoTimeout;
  const uint64_t now = radio.device_time_ticks();
  switch (event.type) {
    case uwb::RadioEventType::TxDone:
      if (phase_ == Phase::Responding) {
        ++counters_.responses_sent;
        phase_ = Phase::Listening;  // W4R turns the receiver on before the next poll
        return uwb::kNoTimeout;
      }
      return listen(radio);
    case uwb::RadioEventType::RxGood: {
      const int j = event.frame_length >= uwb::kMinFrameLength && event.data != nullptr ? md_index(event.data[1]) : -1;
      uint8_t plain[uwb::kMaxFrameLength];
      size_t plain_length = 0;
      BroadcastPoll p;
      const BroadcastOpen opened =
          j >= 0 ? open_broadcast(auth_, kBroadcastPollType, event.data, event.frame_length, plain, &plain_length) : BroadcastOpen::NotOurs;
      if (opened == BroadcastOpen::Ok && decode_broadcast_poll(plain, plain_length, nullptr, &p) == BroadcastDecodeStatus::Ok) {
        on_poll(radio, event.timestamp_ticks, p, plain[1]);
        if (phase_ == Phase::Responding) return timeout_until(round_deadline_, now);
        return listen(radio);
      }
      ++(opened == BroadcastOpen::Rejected ? counters_.frames_rejected : counters_.frames_ignored);
      if (phase_ == Phase::Responding) return timeout_until(round_deadline_, now);
      return listen(radio);
    }
    case uwb::RadioEventType::RxTimeout:
    case uwb::RadioEventType::RxError:
      if (phase_ == Phase::Responding) return timeout_until(round_deadline_, now);
      return listen(radio);
    case uwb::RadioEventType::SoftwareTimeout:
      if (phase_ == Phase::Responding && uwb::diff40(now, round_deadline_) >= -kDueTicks) {
        // The watchdog: a TX that never completed; the MD cannot have heard it.
        radio.idle();
        ++counters_.tx_refused;
        last_[round_md_].valid = false;
        return listen(radio);
      }
      if (phase_ == Phase::Listening) return listen(radio);
      return timeout_until(round_deadline_, now);
  }
  return uwb::kNoTimeout;
}

}  // namespace landloc::swarm

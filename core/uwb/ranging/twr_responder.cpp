// SPDX-License-Identifier: MIT
#include "core/uwb/ranging/twr_responder.hpp"

#include "core/uwb/device_time.hpp"
#include "core/uwb/send_frame.hpp"
#include "core/uwb/ranging/ds_twr.hpp"
#include "core/uwb/ranging/twr_payloads.hpp"

namespace landloc::uwb {
namespace {

RadioStatus send_delayed(Radio& radio, const Frame& frame, uint64_t programmed, bool wait, const TwrConfig& config,
                         FrameAuth* auth) {
  return send_frame(radio, frame, tx_options(true, programmed, wait, config.rx_delay_uus, config.rx_timeout_uus), auth);
}

}  // namespace

TwrResponder::TwrResponder(Node& node, const TwrConfig& config, RangingObserver* observer)
    : node_(node), config_(config), observer_(observer) {
  node_.attach(FrameType::RangeInit, this);
  node_.attach(FrameType::RangeInitCoords, this);
  node_.attach(FrameType::Final3, this);
  node_.attach(FrameType::Final4, this);
}

TimeoutUs TwrResponder::on_frame(Radio& radio, const Frame& frame, const RadioEvent& event) {
  const bool is_poll = frame.type == FrameType::RangeInit || frame.type == FrameType::RangeInitCoords;
  if (is_poll && state_ == State::Idle && node_.role() == Role::Responder) return on_poll(radio, frame, event);
  if (!is_poll && state_ == State::AwaitFinal) return on_final(radio, frame, event);
  ++counters_.stray_frames;
  return on_ignored_frame(radio);
}

TimeoutUs TwrResponder::on_poll(Radio& radio, const Frame& frame, const RadioEvent& event) {
  PollPayload poll;
  if (decode_poll(frame, &poll) != PayloadStatus::Ok) return drop(radio);
  if (!node_.acquire(this)) return drop(radio);
  ++counters_.polls;
  result_ = RangeResult{};
  result_.method = poll.method;
  result_.peer_id = frame.src;
  result_.sequence = poll.sequence;
  result_.has_peer_position = poll.has_position;
  for (int i = 0; i < 3; ++i) result_.peer_position_m[i] = static_cast<float>(poll.position_mm[i]) * 1e-3f;
  result_.has_peer_version = poll.has_version;
  result_.peer_version = poll.version;
  poll_rx_ = event.timestamp_ticks;
  result_.last_rx_ticks = poll_rx_;
  clock_.start(radio, config_.watchdog_us);

  const uint64_t programmed = add40(poll_rx_, static_cast<int64_t>(uus_to_ticks(config_.reply_delay_uus)));
  resp_tx_ = predicted_tx_timestamp(programmed, radio.tx_antenna_delay_ticks());
  ResponsePayload response;
  response.sequence = poll.sequence;
  response.poll_rx = low32(poll_rx_);
  response.resp_tx = low32(resp_tx_);
  Frame out;
  out.src = node_.id();
  out.dst = frame.src;
  encode_response(response, &out);
  const bool double_sided = poll.method != TwrMethod::SingleSided;
  if (send_delayed(radio, out, programmed, double_sided, config_, node_.auth()) != RadioStatus::Ok) {
    return finish(radio, RangeStatus::TxLate);
  }
  state_ = State::AwaitResponseTx;
  return clock_.remaining_us(radio);
}

TimeoutUs TwrResponder::on_final(Radio& radio, const Frame& frame, const RadioEvent& event) {
  const bool expected_type = frame.type == (result_.method == TwrMethod::DoubleSided4 ? FrameType::Final4 : FrameType::Final3);
  if (frame.src != result_.peer_id || !expected_type) {
    ++counters_.stray_frames;
    return on_ignored_frame(radio);
  }
  FinalPayload final_msg;
  if (decode_final(frame, &final_msg) != PayloadStatus::Ok) {
    ++counters_.bad_payloads;
    return finish(radio, RangeStatus::BadPayload);
  }
  if (final_msg.sequence != result_.sequence) {
    ++counters_.stray_frames;
    return on_ignored_frame(radio);
  }
  const uint64_t final_rx = event.timestamp_ticks;
  result_.last_rx_ticks = final_rx;
  const uint32_t ra = interval32(final_msg.resp_rx, final_msg.poll_tx);
  const uint32_t da = interval32(final_msg.final_tx, final_msg.resp_rx);
  const uint32_t rb = interval32(low32(final_rx), low32(resp_tx_));
  const uint32_t db = interval32(low32(resp_tx_), low32(poll_rx_));
  float tof = 0.0f;
  if (!ds_twr_tof_ticks(ra, db, rb, da, &tof)) return finish(radio, RangeStatus::BadTimestamps);
  result_.has_range = true;
  result_.tof_ticks = tof;
  result_.range_m = ticks_to_metres(tof);
  if (result_.method == TwrMethod::DoubleSided3) return finish(radio, RangeStatus::Ok);

  ResultPayload payload;
  payload.sequence = result_.sequence;
  payload.range_m = result_.range_m;
  Frame out;
  out.src = node_.id();
  out.dst = result_.peer_id;
  encode_result(payload, &out);
  const uint64_t programmed = add40(final_rx, static_cast<int64_t>(uus_to_ticks(config_.reply_delay_uus)));
  if (send_delayed(radio, out, programmed, false, config_, node_.auth()) != RadioStatus::Ok) return finish(radio, RangeStatus::TxLate);
  state_ = State::AwaitResultTx;
  return clock_.remaining_us(radio);
}

TimeoutUs TwrResponder::on_radio_event(Radio& radio, const RadioEvent& event) {
  switch (event.type) {
    case RadioEventType::TxDone:
      if (state_ == State::AwaitResponseTx) {
        if (result_.method == TwrMethod::SingleSided) return finish(radio, RangeStatus::Ok);
        state_ = State::AwaitFinal;  // the receiver turns on by itself (wait for response)
        clock_.open_rx_window(event.timestamp_ticks, config_.rx_delay_uus, config_.rx_timeout_uus);
      } else if (state_ == State::AwaitResultTx) {
        return finish(radio, RangeStatus::Ok);
      }
      return clock_.remaining_us(radio);
    case RadioEventType::RxTimeout: return finish(radio, RangeStatus::RxTimeout);
    case RadioEventType::RxError: return finish(radio, RangeStatus::RxError);
    case RadioEventType::SoftwareTimeout: return finish(radio, RangeStatus::Aborted);
    case RadioEventType::RxGood: break;
  }
  return clock_.remaining_us(radio);
}

TimeoutUs TwrResponder::on_ignored_frame(Radio& radio) {
  if (state_ == State::AwaitFinal) {
    if (!clock_.rearm_rx(radio)) return finish(radio, RangeStatus::RxTimeout);
    return clock_.remaining_us(radio);
  }
  if (state_ == State::Idle) return node_.resume(radio);
  return clock_.remaining_us(radio);  // a TX is pending; the receiver is not ours to touch
}

TimeoutUs TwrResponder::drop(Radio& radio) {
  ++counters_.bad_payloads;
  return on_ignored_frame(radio);
}

TimeoutUs TwrResponder::finish(Radio& radio, RangeStatus status) {
  state_ = State::Idle;
  node_.release(this);
  const TimeoutUs next = node_.resume(radio);
  result_.status = status;
  if (status != RangeStatus::Ok) result_.has_range = false;
  if (observer_ != nullptr) observer_->on_range(result_);
  return next;
}

}  // namespace landloc::uwb

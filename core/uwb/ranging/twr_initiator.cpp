// SPDX-License-Identifier: MIT
#include "core/uwb/ranging/twr_initiator.hpp"

#include "core/uwb/device_time.hpp"
#include "core/uwb/send_frame.hpp"
#include "core/uwb/ranging/ds_twr.hpp"
#include "core/uwb/ranging/ss_twr.hpp"
#include "core/uwb/ranging/twr_payloads.hpp"

namespace landloc::uwb {

TwrInitiator::TwrInitiator(Node& node, const TwrConfig& config, RangingObserver* observer)
    : node_(node), config_(config), observer_(observer) {
  node_.attach(FrameType::Response, this);
  node_.attach(FrameType::Result4, this);
}

StartResult TwrInitiator::start(Radio& radio, uint8_t peer, TwrMethod method, const float* position_m) {
  return start_poll(radio, peer, method, position_m, false, 0);
}

StartResult TwrInitiator::start(Radio& radio, uint8_t peer, TwrMethod method, const float* position_m, uint8_t position_version) {
  return start_poll(radio, peer, method, position_m, position_m != nullptr, position_version);
}

StartResult TwrInitiator::start_poll(Radio& radio, uint8_t peer, TwrMethod method, const float* position_m, bool has_version,
                                     uint8_t version) {
  if (state_ != State::Idle || !node_.acquire(this)) return {RangeStatus::Busy, kNoTimeout};
  PollPayload poll;
  poll.sequence = static_cast<uint8_t>(sequence_ + 1);
  poll.method = method;
  if (position_m != nullptr) {
    poll.has_position = true;
    poll.has_version = has_version;
    poll.version = version;
    if (!position_to_mm(position_m, poll.position_mm)) {
      node_.release(this);
      return {RangeStatus::InvalidArgument, kNoTimeout};
    }
  }
  Frame frame;
  frame.src = node_.id();
  frame.dst = peer;
  encode_poll(poll, &frame);
  radio.idle();  // leave listening mode before transmitting
  if (send_frame(radio, frame, tx_options(false, 0, true, config_.rx_delay_uus, config_.rx_timeout_uus),
                 node_.auth()) !=
      RadioStatus::Ok) {
    node_.release(this);
    node_.resume(radio);
    return {RangeStatus::Busy, kNoTimeout};
  }
  sequence_ = poll.sequence;
  peer_ = peer;
  method_ = method;
  poll_tx_known_ = false;
  state_ = State::AwaitResponse;
  node_.set_role(Role::Initiator);
  clock_.start(radio, config_.watchdog_us);
  return {RangeStatus::Ok, clock_.remaining_us(radio)};
}

TimeoutUs TwrInitiator::on_frame(Radio& radio, const Frame& frame, const RadioEvent& event) {
  if (frame.src != peer_) return on_ignored_frame(radio);
  if (state_ == State::AwaitResponse && frame.type == FrameType::Response) {
    return on_response(radio, frame, event);
  }
  if (state_ == State::AwaitResult && frame.type == FrameType::Result4) {
    ResultPayload result;
    if (decode_result(frame, &result) != PayloadStatus::Ok) return finish(radio, RangeStatus::BadPayload, false, 0, 0);
    if (result.sequence != sequence_) return on_ignored_frame(radio);
    last_rx_ = event.timestamp_ticks;
    return finish(radio, RangeStatus::Ok, true, result.range_m / kMetresPerTickF, result.range_m);
  }
  return on_ignored_frame(radio);
}

TimeoutUs TwrInitiator::on_response(Radio& radio, const Frame& frame, const RadioEvent& event) {
  ResponsePayload response;
  if (decode_response(frame, &response) != PayloadStatus::Ok) return finish(radio, RangeStatus::BadPayload, false, 0, 0);
  if (response.sequence != sequence_) return on_ignored_frame(radio);
  if (!poll_tx_known_) return finish(radio, RangeStatus::BadTimestamps, false, 0, 0);
  const uint64_t resp_rx = event.timestamp_ticks;
  last_rx_ = resp_rx;
  const uint32_t round_a = interval32(low32(resp_rx), low32(poll_tx_));

  if (method_ == TwrMethod::SingleSided) {
    const uint32_t reply_b = interval32(response.resp_tx, response.poll_rx);
    const float offset_ppm = config_.ss_clock_correction ? event.quality.clock_offset_ppm : 0.0f;
    float tof = 0.0f;
    if (!ss_twr_tof_ticks(round_a, reply_b, offset_ppm, &tof)) return finish(radio, RangeStatus::BadTimestamps, false, 0, 0);
    return finish(radio, RangeStatus::Ok, true, tof, ticks_to_metres(tof));
  }

  // DS-TWR: the final leaves exactly one reply delay after the response arrived, and carries its
  // own (predicted) TX timestamp.
  const uint64_t programmed = add40(resp_rx, static_cast<int64_t>(uus_to_ticks(config_.reply_delay_uus)));
  FinalPayload final_msg;
  final_msg.sequence = sequence_;
  final_msg.poll_tx = low32(poll_tx_);
  final_msg.resp_rx = low32(resp_rx);
  final_msg.final_tx = low32(predicted_tx_timestamp(programmed, radio.tx_antenna_delay_ticks()));
  Frame out;
  out.src = node_.id();
  out.dst = peer_;
  const bool report_back = method_ == TwrMethod::DoubleSided4;
  encode_final(final_msg, report_back, &out);
  const TxRequest tx = tx_options(true, programmed, report_back, config_.rx_delay_uus, config_.rx_timeout_uus);
  if (send_frame(radio, out, tx, node_.auth()) != RadioStatus::Ok) return finish(radio, RangeStatus::TxLate, false, 0, 0);
  state_ = State::AwaitFinalTx;
  return clock_.remaining_us(radio);
}

TimeoutUs TwrInitiator::on_radio_event(Radio& radio, const RadioEvent& event) {
  switch (event.type) {
    case RadioEventType::TxDone:
      if (state_ == State::AwaitResponse && !poll_tx_known_) {
        poll_tx_ = event.timestamp_ticks;
        poll_tx_known_ = true;
        clock_.open_rx_window(poll_tx_, config_.rx_delay_uus, config_.rx_timeout_uus);
      } else if (state_ == State::AwaitFinalTx) {
        if (method_ == TwrMethod::DoubleSided3) return finish(radio, RangeStatus::Ok, false, 0, 0);
        state_ = State::AwaitResult;  // the receiver turns on by itself (wait for response)
        clock_.open_rx_window(event.timestamp_ticks, config_.rx_delay_uus, config_.rx_timeout_uus);
      }
      return clock_.remaining_us(radio);
    case RadioEventType::RxTimeout: return finish(radio, RangeStatus::RxTimeout, false, 0, 0);
    case RadioEventType::RxError: return finish(radio, RangeStatus::RxError, false, 0, 0);
    case RadioEventType::SoftwareTimeout: return finish(radio, RangeStatus::Aborted, false, 0, 0);
    case RadioEventType::RxGood: break;  // frames come through on_frame
  }
  return clock_.remaining_us(radio);
}

TimeoutUs TwrInitiator::on_ignored_frame(Radio& radio) {
  // A stray Response/Result while no exchange runs: back to what the node does when idle.
  if (state_ == State::Idle) return node_.resume(radio);
  // The receiver stopped on the foreign frame; listen again for what this exchange awaits, but
  // only for what is left of the window.
  if ((state_ == State::AwaitResponse && poll_tx_known_) || state_ == State::AwaitResult) {
    if (!clock_.rearm_rx(radio)) return finish(radio, RangeStatus::RxTimeout, false, 0, 0);
  } else if (state_ == State::AwaitResponse) {
    radio.receive(config_.rx_timeout_uus);  // before TxDone (not on a DW1000; kept safe)
  }
  return clock_.remaining_us(radio);
}

TimeoutUs TwrInitiator::finish(Radio& radio, RangeStatus status, bool has_range, float tof_ticks, float range_m) {
  state_ = State::Idle;
  node_.release(this);
  node_.set_role(Role::Responder);
  const TimeoutUs next = node_.resume(radio);
  if (observer_ != nullptr) {
    RangeResult r;
    r.status = status;
    r.method = method_;
    r.local_is_initiator = true;
    r.peer_id = peer_;
    r.sequence = sequence_;
    r.has_range = has_range;
    r.tof_ticks = tof_ticks;
    r.range_m = range_m;
    r.last_rx_ticks = last_rx_;
    observer_->on_range(r);
  }
  return next;
}

}  // namespace landloc::uwb

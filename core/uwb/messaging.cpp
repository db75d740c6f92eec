// SPDX-License-Identifier: MIT
#include "core/uwb/messaging.hpp"

#include "core/uwb/send_frame.hpp"

namespace landloc::uwb {

const char* to_string(MessageStatus status) {
  switch (status) {
    case MessageStatus::Ok: return "ok";
    case MessageStatus::Busy: return "node busy with another exchange";
    case MessageStatus::InvalidArgument: return "invalid argument (payload over 121 bytes or null)";
    case MessageStatus::TxLate: return "delayed transmission too late";
    case MessageStatus::Timeout: return "no message before the timeout";
    case MessageStatus::RxError: return "receive error";
  }
  return "invalid status";
}

Messenger::Messenger(Node& node, MessageObserver* observer) : node_(node), observer_(observer) {
  node_.attach(FrameType::UserMessage, this);
}

MessageStatus Messenger::transmit(Radio& radio, uint8_t dst, const uint8_t* payload, uint8_t length, bool delayed,
                                  uint64_t tx_time_ticks, bool wait, uint16_t timeout_uus, uint32_t rx_delay_uus) {
  if (length > kMaxPayloadLength || (payload == nullptr && length > 0)) return MessageStatus::InvalidArgument;
  if (node_.owner() != nullptr) return MessageStatus::Busy;
  Frame frame;
  frame.src = node_.id();
  frame.dst = dst;
  frame.type = FrameType::UserMessage;
  frame.payload_length = length;
  for (uint8_t i = 0; i < length; ++i) frame.payload[i] = payload[i];
  radio.idle();
  const RadioStatus status = send_frame(radio, frame, tx_options(delayed, tx_time_ticks, wait, rx_delay_uus, timeout_uus),
                                        node_.auth());
  if (status == RadioStatus::Late) {
    node_.resume(radio);
    return MessageStatus::TxLate;
  }
  if (status != RadioStatus::Ok) {
    node_.resume(radio);
    return MessageStatus::Busy;
  }
  if (wait) {
    node_.acquire(this);
    waiting_ = true;
    timeout_uus_ = timeout_uus;
  }
  return MessageStatus::Ok;
}

MessageStatus Messenger::send_msg(Radio& radio, uint8_t dst, const uint8_t* payload, uint8_t length, bool delayed,
                                  uint64_t tx_time_ticks) {
  return transmit(radio, dst, payload, length, delayed, tx_time_ticks, false, 0, 0);
}

MessageStatus Messenger::send_msg_wait_rsp(Radio& radio, uint8_t dst, const uint8_t* payload, uint8_t length,
                                           uint16_t timeout_uus, uint32_t rx_delay_uus) {
  return transmit(radio, dst, payload, length, false, 0, true, timeout_uus, rx_delay_uus);
}

MessageStatus Messenger::wait_msg(Radio& radio, uint16_t timeout_uus) {
  if (waiting_ || !node_.acquire(this)) return MessageStatus::Busy;
  waiting_ = true;
  timeout_uus_ = timeout_uus;
  radio.idle();
  radio.receive(timeout_uus);
  return MessageStatus::Ok;
}

TimeoutUs Messenger::on_frame(Radio& radio, const Frame& frame, const RadioEvent& event) {
  if (observer_ != nullptr) observer_->on_message(frame, event);
  if (waiting_) return end_wait(radio, MessageStatus::Ok);
  return node_.resume(radio);
}

TimeoutUs Messenger::on_radio_event(Radio& radio, const RadioEvent& event) {
  switch (event.type) {
    case RadioEventType::RxTimeout:
    case RadioEventType::SoftwareTimeout: return end_wait(radio, MessageStatus::Timeout);
    case RadioEventType::RxError: return end_wait(radio, MessageStatus::RxError);
    case RadioEventType::TxDone:
    case RadioEventType::RxGood: break;
  }
  return kNoTimeout;
}

TimeoutUs Messenger::on_ignored_frame(Radio& radio) {
  if (!waiting_) return node_.resume(radio);
  radio.receive(timeout_uus_);
  return kNoTimeout;
}

TimeoutUs Messenger::end_wait(Radio& radio, MessageStatus status) {
  waiting_ = false;
  node_.release(this);
  const TimeoutUs next = node_.resume(radio);
  if (observer_ != nullptr) observer_->on_wait_done(status);
  return next;
}

}  // namespace landloc::uwb

// SPDX-License-Identifier: MIT
#include "core/uwb/node.hpp"

namespace landloc::uwb {

bool Node::attach(FrameType type, Protocol* protocol) {
  const auto t = static_cast<uint8_t>(type);
  if (!is_known_frame_type(t)) return false;
  handlers_[t] = protocol;
  return true;
}

Protocol* Node::handler(FrameType type) const {
  const auto t = static_cast<uint8_t>(type);
  return is_known_frame_type(t) ? handlers_[t] : nullptr;
}

bool Node::acquire(Protocol* protocol) {
  if (owner_ != nullptr && owner_ != protocol) return false;
  owner_ = protocol;
  return true;
}

void Node::release(const Protocol* protocol) {
  if (owner_ == protocol) owner_ = nullptr;
}

TimeoutUs Node::resume(Radio& radio) const {
  if (listening_) {
    radio.receive(0);
  } else {
    radio.idle();
  }
  return kNoTimeout;
}

TimeoutUs Node::ignore_frame(Radio& radio) {
  return owner_ != nullptr ? owner_->on_ignored_frame(radio) : resume(radio);
}

TimeoutUs Node::on_event(Radio& radio, const RadioEvent& event) {
  if (event.type == RadioEventType::RxGood) {
    ++counters_.rx_frames;
    Frame frame;
    if (auth_ != nullptr) {
      const OpenResult opened = auth_->open(event.data, event.frame_length, &frame);
      if (opened.status == OpenStatus::DecodeError) ++counters_.decode_errors[static_cast<uint8_t>(opened.decode)];
      if (opened.status != OpenStatus::Ok) return ignore_frame(radio);  // rejections: auth_->counters()
    } else {
      const DecodeStatus status = decode_frame(event.data, event.frame_length, &frame);
      if (status != DecodeStatus::Ok) {
        ++counters_.decode_errors[static_cast<uint8_t>(status)];
        return ignore_frame(radio);
      }
    }
    if (monitor_ != nullptr) monitor_->on_frame_heard(frame, event);
    if (!is_for(frame, id_)) {
      ++counters_.not_for_us;
      return ignore_frame(radio);
    }
    Protocol* target = handlers_[static_cast<uint8_t>(frame.type)];
    // While an exchange runs, only its owner may take frames.
    if (target == nullptr || (owner_ != nullptr && target != owner_)) {
      ++counters_.no_handler;
      return ignore_frame(radio);
    }
    ++counters_.dispatched;
    return target->on_frame(radio, frame, event);
  }
  if (event.type == RadioEventType::RxError) ++counters_.rx_errors;
  if (event.type == RadioEventType::RxTimeout) ++counters_.rx_timeouts;
  if (owner_ != nullptr) return owner_->on_radio_event(radio, event);
  // Nobody owns the node: after a send_msg, a lost frame or a stray timeout, listen again.
  return resume(radio);
}

}  // namespace landloc::uwb

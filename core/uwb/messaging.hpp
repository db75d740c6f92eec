// SPDX-License-Identifier: MIT
// Plain messaging, in the paper's words (§III-B): send_msg, send_msg_wait_rsp and wait_msg.
// User messages carry up to 121 bytes of application payload in a UserMessage frame.
#pragma once

#include <cstdint>

#include "core/uwb/node.hpp"

namespace landloc::uwb {

enum class MessageStatus : uint8_t { Ok = 0, Busy, InvalidArgument, TxLate, Timeout, RxError };
const char* to_string(MessageStatus status);

class MessageObserver {
 public:
  // A UserMessage for this node (or broadcast), whether awaited or heard while listening.
  virtual void on_message(const Frame& frame, const RadioEvent& event) = 0;
  // The end of a send_msg_wait_rsp / wait_msg: Ok after a message, Timeout or RxError otherwise.
  virtual void on_wait_done(MessageStatus status) = 0;

 protected:
  ~MessageObserver() = default;
};

class Messenger final : public Protocol {
 public:
  // Attaches itself to UserMessage frames of `node`.
  Messenger(Node& node, MessageObserver* observer);

  // Transmit now, or at `tx_time_ticks` when `delayed`; the node listens again afterwards.
  MessageStatus send_msg(Radio& radio, uint8_t dst, const uint8_t* payload, uint8_t length, bool delayed = false,
                         uint64_t tx_time_ticks = 0);
  // Transmit, then receive for `timeout_uus` starting `rx_delay_uus` after the frame.
  MessageStatus send_msg_wait_rsp(Radio& radio, uint8_t dst, const uint8_t* payload, uint8_t length,
                                  uint16_t timeout_uus, uint32_t rx_delay_uus = 0);
  // Receiver on until a message arrives or `timeout_uus` passes (0: no radio timeout).
  MessageStatus wait_msg(Radio& radio, uint16_t timeout_uus);

  bool waiting() const { return waiting_; }

  TimeoutUs on_frame(Radio& radio, const Frame& frame, const RadioEvent& event) override;
  TimeoutUs on_radio_event(Radio& radio, const RadioEvent& event) override;
  TimeoutUs on_ignored_frame(Radio& radio) override;

 private:
  MessageStatus transmit(Radio& radio, uint8_t dst, const uint8_t* payload, uint8_t length, bool delayed,
                         uint64_t tx_time_ticks, bool wait, uint16_t timeout_uus, uint32_t rx_delay_uus);
  TimeoutUs end_wait(Radio& radio, MessageStatus status);

  Node& node_;
  MessageObserver* observer_;
  bool waiting_ = false;
  uint16_t timeout_uus_ = 0;
};

}  // namespace landloc::uwb

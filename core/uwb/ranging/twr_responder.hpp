// SPDX-License-Identifier: MIT
// Responder side of SS-TWR, DS-TWR 3-way and 4-way. A node in the responder role answers any
// poll addressed to it; for DS-TWR it computes the range from the final (paper §III-A), and for
// the 4-way variant sends it back.
#pragma once

#include <cstdint>

#include "core/uwb/node.hpp"
#include "core/uwb/ranging/exchange_clock.hpp"
#include "core/uwb/ranging/twr_types.hpp"

namespace landloc::uwb {

struct ResponderCounters {
  uint32_t polls = 0;         // polls answered
  uint32_t bad_payloads = 0;  // ranging frames with a malformed payload, dropped
  uint32_t stray_frames = 0;  // finals/polls that belong to no exchange of ours
};

class TwrResponder final : public Protocol {
 public:
  // Attaches itself to RangeInit, RangeInitCoords, Final3 and Final4 frames of `node`.
  TwrResponder(Node& node, const TwrConfig& config, RangingObserver* observer);

  bool busy() const { return state_ != State::Idle; }
  const ResponderCounters& counters() const { return counters_; }

  TimeoutUs on_frame(Radio& radio, const Frame& frame, const RadioEvent& event) override;
  TimeoutUs on_radio_event(Radio& radio, const RadioEvent& event) override;
  TimeoutUs on_ignored_frame(Radio& radio) override;

 private:
  enum class State : uint8_t { Idle, AwaitResponseTx, AwaitFinal, AwaitResultTx };

  TimeoutUs on_poll(Radio& radio, const Frame& frame, const RadioEvent& event);
  TimeoutUs on_final(Radio& radio, const Frame& frame, const RadioEvent& event);
  TimeoutUs finish(Radio& radio, RangeStatus status);
  TimeoutUs drop(Radio& radio);

  Node& node_;
  TwrConfig config_;
  RangingObserver* observer_;
  ExchangeClock clock_;
  ResponderCounters counters_{};
  State state_ = State::Idle;
  RangeResult result_{};  // the exchange in progress
  uint64_t poll_rx_ = 0;
  uint64_t resp_tx_ = 0;
};

}  // namespace landloc::uwb

// SPDX-License-Identifier: MIT
// Initiator side of SS-TWR, DS-TWR 3-way and 4-way: "3way_ranging_with_node" /
// "4way_ranging_with_node" of the paper's USL (§III-B), as a non-blocking state machine.
#pragma once

#include <cstdint>

#include "core/uwb/node.hpp"
#include "core/uwb/ranging/exchange_clock.hpp"
#include "core/uwb/ranging/twr_types.hpp"

namespace landloc::uwb {

struct StartResult {
  RangeStatus status = RangeStatus::Ok;
  TimeoutUs timeout_us = kNoTimeout;  // the software timeout the caller's loop must arm
};

class TwrInitiator final : public Protocol {
 public:
  // Attaches itself to Response and Result4 frames of `node`.
  TwrInitiator(Node& node, const TwrConfig& config, RangingObserver* observer);

  // Starts an exchange with `peer`: switches the node to the initiator role and sends the poll.
  // With `position_m` the poll is a RangeInitCoords carrying it. On anything but Ok nothing was
  // sent and no result will be reported.
  StartResult start(Radio& radio, uint8_t peer, TwrMethod method, const float* position_m = nullptr);
  // The same, the position tagged with `position_version` (a 9-byte RangeInitCoords).
  StartResult start(Radio& radio, uint8_t peer, TwrMethod method, const float* position_m, uint8_t position_version);

  bool busy() const { return state_ != State::Idle; }
  const TwrConfig& config() const { return config_; }

  TimeoutUs on_frame(Radio& radio, const Frame& frame, const RadioEvent& event) override;
  TimeoutUs on_radio_event(Radio& radio, const RadioEvent& event) override;
  TimeoutUs on_ignored_frame(Radio& radio) override;

 private:
  enum class State : uint8_t { Idle, AwaitResponse, AwaitFinalTx, AwaitResult };

  StartResult start_poll(Radio& radio, uint8_t peer, TwrMethod method, const float* position_m, bool has_version, uint8_t version);
  TimeoutUs on_response(Radio& radio, const Frame& frame, const RadioEvent& event);
  TimeoutUs finish(Radio& radio, RangeStatus status, bool has_range, float tof_ticks, float range_m);

  Node& node_;
  TwrConfig config_;
  RangingObserver* observer_;
  ExchangeClock clock_;
  State state_ = State::Idle;
  TwrMethod method_ = TwrMethod::DoubleSided3;
  uint8_t peer_ = 0;
  uint8_t sequence_ = 0;
  bool poll_tx_known_ = false;
  uint64_t poll_tx_ = 0;
  uint64_t last_rx_ = 0;
};

}  // namespace landloc::uwb

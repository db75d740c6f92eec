// SPDX-License-Identifier: MIT
// The watchdog of one exchange and the deadline of its current receive window, both kept in
// device time, so that re-arming the receiver after a foreign frame never extends either: a flood
// of foreign traffic cannot keep an exchange alive.
#pragma once

#include <cstdint>

#include "core/uwb/device_time.hpp"
#include "core/uwb/radio.hpp"

namespace landloc::uwb {

class ExchangeClock {
 public:
  void start(Radio& radio, TimeoutUs budget_us) {
    start_ticks_ = radio.device_time_ticks();
    budget_us_ = budget_us;
  }
  // Microseconds left (at least 1, so an expired watchdog fires at once).
  TimeoutUs remaining_us(Radio& radio) const {
    const int64_t elapsed_ticks = diff40(radio.device_time_ticks(), start_ticks_);
    const int64_t elapsed_us = elapsed_ticks / kTicksPerMicrosecond;
    const int64_t left = static_cast<int64_t>(budget_us_) - elapsed_us;
    return left < 1 ? TimeoutUs{1} : static_cast<TimeoutUs>(left);
  }

  // The receive window that a wait-for-response TX opened: from `tx_timestamp` it spans the rest
  // of the frame (at most 127 bytes ≈ 180 µs after the RMARKER, REFERENCE.md §3), the RX delay
  // and the RX timeout.
  void open_rx_window(uint64_t tx_timestamp, uint32_t rx_delay_uus, uint16_t rx_timeout_uus) {
    rx_deadline_ = add40(tx_timestamp, static_cast<int64_t>(uus_to_ticks(kFrameTailUus + rx_delay_uus + rx_timeout_uus)));
  }
  // Receiver on for what is left of the window; false (receiver untouched) once it has closed.
  bool rearm_rx(Radio& radio) const {
    const int64_t left_uus = diff40(rx_deadline_, radio.device_time_ticks()) / static_cast<int64_t>(kTicksPerUus);
    if (left_uus < 1) return false;
    radio.receive(static_cast<uint16_t>(left_uus > 0xFFFF ? 0xFFFF : left_uus));
    return true;
  }

 private:
  static constexpr int64_t kTicksPerMicrosecond = 63898;  // 63897.6 rounded: the watchdog is coarse
  static constexpr uint32_t kFrameTailUus = 180;
  uint64_t start_ticks_ = 0;
  TimeoutUs budget_us_ = 0;
  uint64_t rx_deadline_ = 0;
};

}  // namespace landloc::uwb

// SPDX-License-Identifier: MIT
// Encode a USL frame and hand it to the radio with the given timing options.
#pragma once

#include "core/uwb/frame.hpp"
#include "core/uwb/frame_auth.hpp"
#include "core/uwb/radio.hpp"

namespace landloc::uwb {

// `options` gives delayed TX / wait-for-response settings; its data and length are ignored.
// With `auth` (the node's Node::auth()), a trusted frame goes out authenticated.
RadioStatus send_frame(Radio& radio, const Frame& frame, TxRequest options, FrameAuth* auth = nullptr);

// Options for a TX at `tx_time_ticks` (when `delayed`) that optionally opens a receive window.
inline TxRequest tx_options(bool delayed, uint64_t tx_time_ticks, bool wait_for_response, uint32_t rx_delay_uus,
                            uint16_t rx_timeout_uus) {
  TxRequest r;
  r.delayed = delayed;
  r.tx_time_ticks = tx_time_ticks;
  r.wait_for_response = wait_for_response;
  r.rx_delay_uus = rx_delay_uus;
  r.rx_timeout_uus = rx_timeout_uus;
  return r;
}

}  // namespace landloc::uwb

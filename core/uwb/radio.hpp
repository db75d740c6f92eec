// SPDX-License-Identifier: MIT
// The seam between firmware and hardware: the operations a DW1000 driver offers (libdw1000 /
// Decawave API shape). The Crazyflie port adapts the Loco deck's driver to it; sim/uwb/SimRadio
// turns it into physics. Nothing above this interface knows which one it runs on.
#pragma once

#include <cstdint>

namespace landloc::uwb {

enum class RadioStatus : uint8_t {
  Ok = 0,
  Late,             // delayed TX/RX time already passed (DW1000 HPDWARN): nothing is sent
  Busy,             // a transmission is in progress
  InvalidArgument,  // empty or oversize frame, null data
};

struct TxRequest {
  const uint8_t* data = nullptr;  // header + payload, without the FCS the radio appends
  uint16_t length = 0;
  // Delayed TX: the RMARKER leaves at `tx_time_ticks` with its low 9 bits cleared; the reported
  // TX timestamp is that instant plus the TX antenna delay (see predicted_tx_timestamp()).
  bool delayed = false;
  uint64_t tx_time_ticks = 0;
  // Wait for response: turn the receiver on `rx_delay_uus` after the end of the frame, and time
  // out `rx_timeout_uus` after that (0 = no timeout), as DW1000 W4R_TIM / RX_FWTO do.
  bool wait_for_response = false;
  uint32_t rx_delay_uus = 0;
  uint16_t rx_timeout_uus = 0;
};

struct RxQuality {
  float rx_power_dbm = 0.0f;
  float first_path_power_dbm = 0.0f;
  // Carrier-integrator estimate of the sender's clock relative to ours: (f_remote − f_local) /
  // f_local, in ppm. Used by SS-TWR's clock-offset correction.
  float clock_offset_ppm = 0.0f;
};

enum class RadioEventType : uint8_t {
  TxDone,           // frame sent; timestamp_ticks = TX timestamp (antenna delay applied)
  RxGood,           // frame received; data/frame_length valid during the call only
  RxTimeout,        // receiver timed out without a frame
  RxError,          // a frame was detected but lost (collision, PHR/FCS error)
  SoftwareTimeout,  // the timeout a handler returned elapsed with no radio event
};

struct RadioEvent {
  RadioEventType type = RadioEventType::SoftwareTimeout;
  uint64_t timestamp_ticks = 0;   // TX or RX timestamp, 40-bit device time
  const uint8_t* data = nullptr;  // RxGood only
  uint16_t frame_length = 0;      // RxGood only: bytes received including the 2-byte FCS
  RxQuality quality{};
};

// Handlers return the next software timeout in microseconds; kNoTimeout when none is needed.
using TimeoutUs = uint32_t;
inline constexpr TimeoutUs kNoTimeout = 0xFFFFFFFFu;

class Radio {
 public:
  // 40-bit device clock, now.
  virtual uint64_t device_time_ticks() = 0;
  virtual RadioStatus transmit(const TxRequest& request) = 0;
  // Receiver on now, or at `rx_time_ticks` when `delayed`; times out after `timeout_uus` (0: never).
  virtual RadioStatus receive(uint16_t timeout_uus, bool delayed = false, uint64_t rx_time_ticks = 0) = 0;
  // Transceiver off (TRXOFF): abandons a reception or a pending delayed TX.
  virtual void idle() = 0;
  virtual void sleep() = 0;
  virtual void wake() = 0;
  virtual uint16_t tx_antenna_delay_ticks() const = 0;

 protected:
  ~Radio() = default;
};

}  // namespace landloc::uwb

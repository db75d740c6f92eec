// SPDX-License-Identifier: MIT
// What a TWR exchange is configured with and what it reports, on both sides.
#pragma once

#include <cstdint>

#include "core/uwb/radio.hpp"

namespace landloc::uwb {

enum class TwrMethod : uint8_t {
  SingleSided = 0,   // poll, response; initiator gets the range
  DoubleSided3 = 1,  // poll, response, final; responder gets the range
  DoubleSided4 = 2,  // + result; both sides get it
};
inline constexpr uint8_t kTwrMethodCount = 3;

enum class RangeStatus : uint8_t {
  Ok = 0,
  Busy,             // the node already runs an exchange
  InvalidArgument,  // e.g. a position outside the int16-mm frame field
  TxLate,           // a delayed reply could not be sent in time (HPDWARN)
  RxTimeout,        // the expected frame never came
  RxError,          // a frame was lost at this receiver (collision, PHR/FCS error)
  BadPayload,       // the expected frame type arrived with a malformed payload
  BadTimestamps,    // the intervals cannot belong to one exchange
  Aborted,          // the watchdog expired
};
const char* to_string(RangeStatus status);

struct TwrConfig {
  // REFERENCE.md §2 (USL defaults): reply 850 uus, RX on 300 uus after TX, RX timeout 800 uus.
  uint32_t reply_delay_uus = 850;
  uint32_t rx_delay_uus = 300;
  uint16_t rx_timeout_uus = 800;
  bool ss_clock_correction = true;  // SS-TWR: use the receiver's clock-offset estimate
  // Upper bound on one exchange, as a software watchdog; a 4-way exchange lasts < 3 ms.
  TimeoutUs watchdog_us = 10000;
};

struct RangeResult {
  RangeStatus status = RangeStatus::Ok;
  TwrMethod method = TwrMethod::DoubleSided3;
  bool local_is_initiator = false;
  uint8_t peer_id = 0;
  uint8_t sequence = 0;
  bool has_range = false;  // this side holds a range (see TwrMethod)
  float range_m = 0.0f;
  float tof_ticks = 0.0f;
  bool has_peer_position = false;  // the poll carried the initiator's position (RangeInitCoords)
  float peer_position_m[3] = {0.0f, 0.0f, 0.0f};
  bool has_peer_version = false;  // the position carried a version (a survey's solution, issue 15 item 4)
  uint8_t peer_version = 0;
  uint64_t last_rx_ticks = 0;  // local RX timestamp of the last frame of the exchange
};

class RangingObserver {
 public:
  virtual void on_range(const RangeResult& result) = 0;

 protected:
  ~RangingObserver() = default;
};

}  // namespace landloc::uwb

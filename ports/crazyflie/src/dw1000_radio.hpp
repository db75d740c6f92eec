// SPDX-License-Identifier: MIT
// landloc::uwb::Radio over the Loco deck's DW1000, through the libdw1000 driver that
// crazyflie-firmware ships. The deck driver owns the chip (SPI, IRQ line, its task); this adapter
// only issues driver calls from inside the Loco deck's event callbacks, where the deck holds its
// algorithm lock, so it never races the deck's own use of the device.
//
// What the chip is left with by the deck (locodeck.c dwm1000Init): channel 2, PRF 64 MHz, preamble
// code 9, 6.8 Mb/s, frame check on, frame filtering off, antenna delay registers 0, receiver
// auto-re-enable on, interrupts on TX done / RX good / RX timeout (not on RX failure).
#pragma once

#include <cstdint>

#include "core/uwb/frame.hpp"
#include "core/uwb/radio.hpp"

struct dwDevice_s;

namespace landloc::cf {

// DW1000 register facts the driver's dw1000.h does not name (DW1000 User Manual v2.x, §7.2).
namespace dw1000_reg {
inline constexpr uint8_t kAckRespT = 0x1A;        // ACK_RESP_T: W4R_TIM in bits 0..19, ~1 uus units
inline constexpr uint32_t kW4rTimMax = 0xFFFFF;
inline constexpr uint8_t kDrxConf = 0x27;         // DRX_CONF
inline constexpr uint32_t kDrxCarIntSub = 0x28;   // DRX_CAR_INT: 21-bit signed carrier integrator
inline constexpr uint32_t kSysStatusByte3 = 3;    // SYS_STATUS byte holding bit 27
inline constexpr uint8_t kHpdwarnInByte3 = 0x08;  // HPDWARN (bit 27): delayed TX/RX time already passed
}  // namespace dw1000_reg

// Carrier-integrator reading → (f_remote − f_local)/f_local in ppm, channel 2 at 6.8 Mb/s.
// One LSB is 998.4 MHz / 2 / 1024 / 131072 Hz of carrier offset, and the carrier is 3993.6 MHz.
// The raw integrator is positive when our clock runs faster than the sender's; the conversion
// flips the sign (Decawave DW1000 API: the converted value is "positive [when] the local RX clock
// is running slower than the remote TX device"), which is core's (f_remote − f_local)/f_local.
inline constexpr double kCarrierIntHz = 998.4e6 / 2.0 / 1024.0 / 131072.0;
inline constexpr double kChannel2CarrierHz = 3993.6e6;
inline constexpr float kCarrierIntToPpm = static_cast<float>(-kCarrierIntHz / kChannel2CarrierHz * 1e6);

// Sign-extends the 21-bit DRX_CAR_INT field from the three little-endian bytes read.
constexpr int32_t carrier_integrator_from_bytes(uint8_t b0, uint8_t b1, uint8_t b2) {
  const uint32_t raw = (uint32_t{b0} | (uint32_t{b1} << 8) | (uint32_t{b2} << 16)) & 0x1FFFFFu;
  return (raw & 0x100000u) != 0 ? static_cast<int32_t>(raw) - (int32_t{1} << 21) : static_cast<int32_t>(raw);
}

struct Dw1000RadioConfig {
  // The deck programs 0 into the chip's antenna-delay registers, so the adapter applies them:
  // reported TX timestamps are the chip's + TX delay, RX timestamps the chip's − RX delay.
  // REFERENCE.md §2: 16436 ticks each.
  uint16_t tx_antenna_delay_ticks = 16436;
  uint16_t rx_antenna_delay_ticks = 16436;
  // A delayed TX/RX programmed less than this ahead of the device clock is refused as Late before
  // any register is touched (the SPI writes that follow take a few µs at 21 MHz).
  uint32_t min_delay_lead_ticks = 64 * 63898;  // ≈ 64 µs
};

class Dw1000Radio final : public uwb::Radio {
 public:
  // Trivially constructible: lives in static storage without a global constructor (the
  // Crazyflie startup code runs none). attach() must come before any other call.
  Dw1000Radio() = default;
  void attach(dwDevice_s* dev, const Dw1000RadioConfig& config);
  dwDevice_s* device() const { return dev_; }

  uint64_t device_time_ticks() override;
  uwb::RadioStatus transmit(const uwb::TxRequest& request) override;
  uwb::RadioStatus receive(uint16_t timeout_uus, bool delayed = false, uint64_t rx_time_ticks = 0) override;
  void idle() override;
  // libdw1000 offers no SLEEP/DEEPSLEEP control: sleep() leaves the transceiver idle (TRXOFF)
  // and wake() does nothing. The energy figures of SLEEP do not apply to this port.
  void sleep() override;
  void wake() override;
  uint16_t tx_antenna_delay_ticks() const override { return config_.tx_antenna_delay_ticks; }

  // The Loco deck's callbacks, turned into core events. The RxGood event points into this
  // object's receive buffer, valid until the next call.
  uwb::RadioEvent tx_done_event();
  uwb::RadioEvent rx_good_event();

 private:
  void set_rx_timeout(uint16_t timeout_uus);
  void set_w4r_delay(uint32_t rx_delay_uus);
  bool too_late(uint64_t programmed_ticks);
  // Clears HPDWARN before a delayed start; after it, reports (and abandons) a missed instant.
  void clear_hpdwarn();
  bool hpdwarn_then_idle();
  float read_clock_offset_ppm();

  dwDevice_s* dev_ = nullptr;
  Dw1000RadioConfig config_{};
  bool rx_timeout_known_ = false;
  uint16_t rx_timeout_uus_ = 0;
  bool w4r_known_ = false;
  uint32_t w4r_uus_ = 0;
  uint8_t tx_buffer_[uwb::kMaxFrameLength] = {};
  uint8_t rx_buffer_[uwb::kMaxFrameLength] = {};
};

}  // namespace landloc::cf

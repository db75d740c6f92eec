// SPDX-License-Identifier: MIT
#include "dw1000_radio.hpp"

#include <cstring>

#include "cf_firmware.h"
#include "core/uwb/device_time.hpp"

namespace landloc::cf {
namespace {

dwTime_t to_dw_time(uint64_t ticks) {
  dwTime_t t;
  t.full = uwb::wrap40(ticks);
  return t;
}

}  // namespace

void Dw1000Radio::attach(dwDevice_s* dev, const Dw1000RadioConfig& config) {
  dev_ = dev;
  config_ = config;
  rx_timeout_known_ = false;  // the deck left RX_FWTO at its own value
  w4r_known_ = false;
}

uint64_t Dw1000Radio::device_time_ticks() {
  dwTime_t t;
  t.full = 0;  // the driver fills the low 5 bytes only
  dwGetSystemTimestamp(dev_, &t);
  return uwb::wrap40(t.full);
}

bool Dw1000Radio::too_late(uint64_t programmed_ticks) {
  const int64_t lead = uwb::diff40(uwb::delayed_tx_instant(programmed_ticks), device_time_ticks());
  return lead < static_cast<int64_t>(config_.min_delay_lead_ticks);
}

void Dw1000Radio::clear_hpdwarn() {
  dwSpiWrite8(dev_, SYS_STATUS, dw1000_reg::kSysStatusByte3, dw1000_reg::kHpdwarnInByte3);  // write-1-to-clear
}

bool Dw1000Radio::hpdwarn_then_idle() {
  uint8_t status = 0;
  dwSpiRead(dev_, SYS_STATUS, dw1000_reg::kSysStatusByte3, &status, 1);
  if ((status & dw1000_reg::kHpdwarnInByte3) == 0) return false;
  // The programmed instant had passed: the chip would wait a whole counter period (17 s).
  dwIdle(dev_);
  clear_hpdwarn();
  return true;
}

void Dw1000Radio::set_rx_timeout(uint16_t timeout_uus) {
  if (rx_timeout_known_ && timeout_uus == rx_timeout_uus_) return;
  // RX_FWTO is written at once; the enable bit (SYS_CFG RXWTOE) only lives in the driver's copy
  // until SYS_CFG is written back.
  dwSetReceiveWaitTimeout(dev_, timeout_uus);
  dwWriteSystemConfigurationRegister(dev_);
  rx_timeout_known_ = true;
  rx_timeout_uus_ = timeout_uus;
}

void Dw1000Radio::set_w4r_delay(uint32_t rx_delay_uus) {
  const uint32_t w4r = rx_delay_uus > dw1000_reg::kW4rTimMax ? dw1000_reg::kW4rTimMax : rx_delay_uus;
  if (w4r_known_ && w4r == w4r_uus_) return;
  // Bytes 0..2 of ACK_RESP_T; bits 20..23 are reserved (0), ACK_TIM in byte 3 stays untouched.
  const uint8_t bytes[3] = {static_cast<uint8_t>(w4r & 0xFFu), static_cast<uint8_t>((w4r >> 8) & 0xFFu),
                            static_cast<uint8_t>((w4r >> 16) & 0x0Fu)};
  dwSpiWrite(dev_, dw1000_reg::kAckRespT, NO_SUB, bytes, sizeof bytes);
  w4r_known_ = true;
  w4r_uus_ = w4r;
}

uwb::RadioStatus Dw1000Radio::transmit(const uwb::TxRequest& request) {
  // libdw1000 silently drops frames longer than 127 bytes with the FCS it appends.
  if (request.data == nullptr || request.length == 0 || request.length > uwb::kMaxFrameLength - uwb::kFcsLength) {
    return uwb::RadioStatus::InvalidArgument;
  }
  if (request.delayed && too_late(request.tx_time_ticks)) {
    dwIdle(dev_);
    return uwb::RadioStatus::Late;
  }
  std::memcpy(tx_buffer_, request.data, request.length);
  dwNewTransmit(dev_);  // TRXOFF, clears the TX status, TX mode
  dwSetData(dev_, tx_buffer_, request.length);
  if (request.wait_for_response) {
    set_w4r_delay(request.rx_delay_uus);
    set_rx_timeout(request.rx_timeout_uus);
  }
  dwWaitForResponse(dev_, request.wait_for_response);  // sticky in the driver: always set
  if (request.delayed) {
    dwSetTxRxTime(dev_, to_dw_time(request.tx_time_ticks));  // the chip ignores the low 9 bits
    clear_hpdwarn();
  }
  dwStartTransmit(dev_);
  if (request.delayed && hpdwarn_then_idle()) return uwb::RadioStatus::Late;
  return uwb::RadioStatus::Ok;
}

uwb::RadioStatus Dw1000Radio::receive(uint16_t timeout_uus, bool delayed, uint64_t rx_time_ticks) {
  if (delayed && too_late(rx_time_ticks)) {
    dwIdle(dev_);
    return uwb::RadioStatus::Late;
  }
  dwNewReceive(dev_);  // TRXOFF, clears the RX status, RX mode
  set_rx_timeout(timeout_uus);
  if (delayed) {
    dwSetTxRxTime(dev_, to_dw_time(rx_time_ticks));
    clear_hpdwarn();
  }
  dwStartReceive(dev_);
  if (delayed && hpdwarn_then_idle()) return uwb::RadioStatus::Late;
  return uwb::RadioStatus::Ok;
}

void Dw1000Radio::idle() { dwIdle(dev_); }

void Dw1000Radio::sleep() { dwIdle(dev_); }

void Dw1000Radio::wake() {}

float Dw1000Radio::read_clock_offset_ppm() {
  uint8_t b[3] = {0, 0, 0};
  dwSpiRead(dev_, dw1000_reg::kDrxConf, dw1000_reg::kDrxCarIntSub, b, sizeof b);
  return static_cast<float>(carrier_integrator_from_bytes(b[0], b[1], b[2])) * kCarrierIntToPpm;
}

uwb::RadioEvent Dw1000Radio::tx_done_event() {
  dwTime_t t;
  t.full = 0;
  dwGetTransmitTimestamp(dev_, &t);
  uwb::RadioEvent ev;
  ev.type = uwb::RadioEventType::TxDone;
  ev.timestamp_ticks = uwb::add40(t.full, config_.tx_antenna_delay_ticks);
  return ev;
}

uwb::RadioEvent Dw1000Radio::rx_good_event() {
  uwb::RadioEvent ev;
  // The driver's length excludes the FCS (frame check on); core counts it.
  unsigned int n = dwGetDataLength(dev_);
  if (n > uwb::kMaxFrameLength - uwb::kFcsLength) n = uwb::kMaxFrameLength - uwb::kFcsLength;
  dwGetData(dev_, rx_buffer_, n);
  dwTime_t t;
  t.full = 0;
  dwGetReceiveTimestamp(dev_, &t);  // includes the driver's received-power range-bias correction
  ev.type = uwb::RadioEventType::RxGood;
  ev.timestamp_ticks = uwb::add40(t.full, -static_cast<int64_t>(config_.rx_antenna_delay_ticks));
  ev.data = rx_buffer_;
  ev.frame_length = static_cast<uint16_t>(n + uwb::kFcsLength);
  ev.quality.rx_power_dbm = dwGetReceivePower(dev_);
  ev.quality.first_path_power_dbm = dwGetFirstPathPower(dev_);
  ev.quality.clock_offset_ppm = read_clock_offset_ppm();
  return ev;
}

}  // namespace landloc::cf

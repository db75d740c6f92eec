// SPDX-License-Identifier: MIT
// The DW1000 adapter's translation of core's radio requests into libdw1000 calls, and of the
// driver's registers back into core events, against a fake device.
#include "dw1000_radio.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/uwb/device_time.hpp"
#include "fake_firmware.hpp"

namespace landloc::cf {
namespace {

using Calls = std::vector<std::string>;

class Dw1000RadioTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fake::reset();
    radio.attach(&dev, Dw1000RadioConfig{});
  }
  uwb::TxRequest request(uint16_t length) {
    uwb::TxRequest r;
    r.data = frame;
    r.length = length;
    return r;
  }
  dwDevice_t dev;
  Dw1000Radio radio;
  uint8_t frame[127] = {0xDE, 1, 2, 3};
};

TEST_F(Dw1000RadioTest, DelayedTxWithResponseWindowBecomesDriverCalls) {
  uwb::TxRequest r = request(20);
  r.delayed = true;
  r.tx_time_ticks = uwb::add40(radio.device_time_ticks(), static_cast<int64_t>(uwb::uus_to_ticks(850)));
  r.wait_for_response = true;
  r.rx_delay_uus = 300;
  r.rx_timeout_uus = 800;
  ASSERT_EQ(radio.transmit(r), uwb::RadioStatus::Ok);
  const Calls expected = {"newTransmit",
                          "setData(20)",
                          "spiWrite(0x1a:0)",  // ACK_RESP_T.W4R_TIM
                          "setReceiveWaitTimeout(800)",
                          "writeSysCfg",
                          "waitForResponse(1)",
                          "setTxRxTime(" + std::to_string(r.tx_time_ticks) + ")",
                          "spiWrite8(0xf:3)",  // clear HPDWARN
                          "startTransmit",
                          "spiRead(0xf:3)"};  // HPDWARN?
  EXPECT_EQ(dev.calls, expected);
  EXPECT_EQ(dev.w4r_tim, 300u);
  EXPECT_TRUE(dev.rxwtoe_on_chip);
  EXPECT_EQ(dev.rx_fwto, 800);
  EXPECT_EQ(dev.tx_data.size(), 20u);  // the driver appends the FCS itself
}

TEST_F(Dw1000RadioTest, ImmediateTxClearsTheStickyWaitForResponse) {
  dev.wait4resp = true;
  ASSERT_EQ(radio.transmit(request(8)), uwb::RadioStatus::Ok);
  EXPECT_EQ(dev.calls, (Calls{"newTransmit", "setData(8)", "waitForResponse(0)", "startTransmit"}));
  EXPECT_FALSE(dev.wait4resp);
}

TEST_F(Dw1000RadioTest, RegistersAreWrittenOnlyWhenTheyChange) {
  uwb::TxRequest r = request(8);
  r.wait_for_response = true;
  r.rx_delay_uus = 300;
  r.rx_timeout_uus = 800;
  ASSERT_EQ(radio.transmit(r), uwb::RadioStatus::Ok);
  dev.calls.clear();
  ASSERT_EQ(radio.transmit(r), uwb::RadioStatus::Ok);
  EXPECT_EQ(dev.calls, (Calls{"newTransmit", "setData(8)", "waitForResponse(1)", "startTransmit"}));
  dev.calls.clear();
  ASSERT_EQ(radio.receive(0), uwb::RadioStatus::Ok);  // listening: timeout off
  EXPECT_EQ(dev.calls, (Calls{"newReceive", "setReceiveWaitTimeout(0)", "writeSysCfg", "startReceive"}));
  EXPECT_FALSE(dev.rxwtoe_on_chip);
}

TEST_F(Dw1000RadioTest, OversizeOrEmptyFramesNeverReachTheDriver) {
  EXPECT_EQ(radio.transmit(request(126)), uwb::RadioStatus::InvalidArgument);  // + FCS > 127
  EXPECT_EQ(radio.transmit(request(0)), uwb::RadioStatus::InvalidArgument);
  EXPECT_TRUE(dev.calls.empty());
  EXPECT_EQ(radio.transmit(request(125)), uwb::RadioStatus::Ok);
}

TEST_F(Dw1000RadioTest, DelayedTxTooCloseIsLateWithoutTouchingTheTransmitter) {
  uwb::TxRequest r = request(16);
  r.delayed = true;
  r.tx_time_ticks = uwb::add40(radio.device_time_ticks(), 10 * 63898);  // 10 µs ahead
  EXPECT_EQ(radio.transmit(r), uwb::RadioStatus::Late);
  EXPECT_EQ(dev.calls, (Calls{"idle"}));
}

TEST_F(Dw1000RadioTest, HpdwarnAfterTheStartAbandonsTheTransmission) {
  Dw1000RadioConfig c;
  c.min_delay_lead_ticks = 0;
  radio.attach(&dev, c);
  uwb::TxRequest r = request(16);
  r.delayed = true;
  r.tx_time_ticks = uwb::add40(radio.device_time_ticks(), 1024);  // just ahead at the check
  dev.set_data_takes_s = 1e-6;  // the instant passes while the frame is written
  dev.sys_status3 = 0x08;       // a stale HPDWARN from an earlier late TX must not count
  EXPECT_EQ(radio.transmit(r), uwb::RadioStatus::Late);
  ASSERT_GE(dev.calls.size(), 2u);
  EXPECT_EQ(dev.calls[dev.calls.size() - 2], "idle");
  EXPECT_EQ(dev.calls.back(), "spiWrite8(0xf:3)");
  EXPECT_EQ(dev.sys_status3 & 0x08, 0);  // cleared for the next delayed TX
  EXPECT_FALSE(dev.tx_pending);

  dev.set_data_takes_s = 0.0;
  r.tx_time_ticks = uwb::add40(radio.device_time_ticks(), static_cast<int64_t>(uwb::uus_to_ticks(500)));
  EXPECT_EQ(radio.transmit(r), uwb::RadioStatus::Ok);
  EXPECT_TRUE(dev.tx_pending);
}

TEST_F(Dw1000RadioTest, DelayedReceiveProgramsTheRxTime) {
  const uint64_t at = uwb::add40(radio.device_time_ticks(), static_cast<int64_t>(uwb::uus_to_ticks(500)));
  ASSERT_EQ(radio.receive(300, true, at), uwb::RadioStatus::Ok);
  EXPECT_EQ(dev.calls, (Calls{"newReceive", "setReceiveWaitTimeout(300)", "writeSysCfg",
                              "setTxRxTime(" + std::to_string(at) + ")", "spiWrite8(0xf:3)", "startReceive",
                              "spiRead(0xf:3)"}));
}

TEST_F(Dw1000RadioTest, TimestampsCarryTheAntennaDelays) {
  dev.tx_stamp = (uint64_t{1} << 40) - 100;  // wraps once the TX delay is added
  const uwb::RadioEvent tx = radio.tx_done_event();
  EXPECT_EQ(tx.type, uwb::RadioEventType::TxDone);
  EXPECT_EQ(tx.timestamp_ticks, 16436u - 100u);
  dev.rx_stamp = 1000;
  dev.rx_data = {0xDE, 7, 1, 3, 9, 9};
  const uwb::RadioEvent rx = radio.rx_good_event();
  EXPECT_EQ(rx.type, uwb::RadioEventType::RxGood);
  EXPECT_EQ(rx.timestamp_ticks, uwb::add40(1000, -16436));
  EXPECT_EQ(rx.frame_length, 8);  // driver length without FCS + 2
  EXPECT_EQ(rx.data[1], 7);
  EXPECT_FLOAT_EQ(rx.quality.rx_power_dbm, -80.0f);
  EXPECT_FLOAT_EQ(rx.quality.first_path_power_dbm, -82.0f);
}

TEST_F(Dw1000RadioTest, CarrierIntegratorIsSignExtendedAndConverted) {
  EXPECT_EQ(carrier_integrator_from_bytes(0xFF, 0xFF, 0x1F), -1);
  EXPECT_EQ(carrier_integrator_from_bytes(0x00, 0x00, 0x10), -(1 << 20));
  EXPECT_EQ(carrier_integrator_from_bytes(0xFF, 0xFF, 0x0F), (1 << 20) - 1);
  EXPECT_EQ(carrier_integrator_from_bytes(0xFF, 0xFF, 0xFF), -1);  // bits above 20 ignored
  // 1 LSB = 3.7193 Hz of a 3993.6 MHz carrier = 9.3132e-4 ppm, sign flipped.
  EXPECT_NEAR(kCarrierIntToPpm, -9.3132e-4f, 1e-7f);
  dev.carrier_int[0] = 0x00;
  dev.carrier_int[1] = 0xF0;
  dev.carrier_int[2] = 0x1F;  // −4096
  dev.rx_data = {0xDE, 1, 2, 3};
  EXPECT_NEAR(radio.rx_good_event().quality.clock_offset_ppm, 4096 * 9.3132e-4f, 1e-4f);
}

}  // namespace
}  // namespace landloc::cf

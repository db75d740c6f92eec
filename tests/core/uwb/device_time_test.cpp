// SPDX-License-Identifier: MIT
#include "core/uwb/device_time.hpp"

#include <gtest/gtest.h>

namespace landloc::uwb {
namespace {

TEST(DeviceTime, TickIsAbout15_65ps) {
  EXPECT_NEAR(kTickSeconds, 15.65e-12, 0.01e-12);
  EXPECT_NEAR(kMetresPerTickF, 0.0046904f, 1e-7f);  // in air; 4.692 mm in vacuum
}

TEST(DeviceTime, Diff40IsSignedAndWrapSafe) {
  EXPECT_EQ(diff40(100, 40), 60);
  EXPECT_EQ(diff40(40, 100), -60);
  // 10 ticks before the wrap to 5 ticks after it.
  EXPECT_EQ(diff40(5, kDeviceTimeMask - 9), 15);
  EXPECT_EQ(diff40(kDeviceTimeMask - 9, 5), -15);
  EXPECT_EQ(add40(kDeviceTimeMask, 1), 0u);
  EXPECT_EQ(add40(0, -1), kDeviceTimeMask);
}

TEST(DeviceTime, Interval32SurvivesACounterWrap) {
  const uint64_t before = (uint64_t{1} << 32) - 1000;  // just below a 32-bit wrap
  const uint64_t after = before + 5000;
  EXPECT_EQ(interval32(low32(after), low32(before)), 5000u);
}

TEST(DeviceTime, DelayedTxDropsLowNineBitsAndAddsAntennaDelay) {
  EXPECT_EQ(delayed_tx_instant(0x12345), 0x12200u);
  EXPECT_EQ(predicted_tx_timestamp(0x12345, 16436), 0x12200u + 16436u);
  // Across the 40-bit wrap.
  EXPECT_EQ(predicted_tx_timestamp(kDeviceTimeMask, 1000), wrap40((kDeviceTimeMask & ~uint64_t{511}) + 1000));
}

TEST(DeviceTime, Conversions) {
  EXPECT_EQ(uus_to_ticks(850), 850u * 65536u);
  EXPECT_EQ(seconds_to_ticks(1.0), 63'897'600'000u);
  EXPECT_NEAR(ticks_to_seconds(63897.6f), 1e-6f, 1e-12f);
}

}  // namespace
}  // namespace landloc::uwb

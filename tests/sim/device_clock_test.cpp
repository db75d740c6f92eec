// SPDX-License-Identifier: MIT
#include "sim/uwb/device_clock.hpp"

#include <gtest/gtest.h>

#include "core/uwb/device_time.hpp"

namespace landloc::sim {
namespace {

TEST(DeviceClock, RunsFastOrSlowByItsPpm) {
  const DeviceClock nominal(0.0), fast(20.0), slow(-20.0);
  const SimTime one_s = from_seconds(1.0);
  EXPECT_EQ(nominal.ticks_floor(one_s), 63'897'600'000u);
  EXPECT_NEAR(fast.elapsed_ticks(one_s) - nominal.elapsed_ticks(one_s), 63.8976e9 * 20e-6, 1.0);
  EXPECT_NEAR(slow.elapsed_ticks(one_s) - nominal.elapsed_ticks(one_s), -63.8976e9 * 20e-6, 1.0);
}

TEST(DeviceClock, WrapsAt40Bits) {
  const DeviceClock c(0.0, uwb::kDeviceTimeMask - 100);
  EXPECT_EQ(c.ticks_floor(0), uwb::kDeviceTimeMask - 100);
  EXPECT_LT(c.ticks_floor(from_microseconds(1.0)), 63'898u);
}

TEST(DeviceClock, TrueTimeOfIsTheFirstPicosecondOfATick) {
  for (double ppm : {-40.0, -3.3, 0.0, 17.0, 40.0}) {
    const DeviceClock c(ppm, uwb::kDeviceTimeMask - 5'000'000);  // wraps during the test
    const SimTime near = from_seconds(0.25);
    for (int64_t k : {0, 1, 512, 54'000'000, 300'000'000}) {
      const uint64_t target = uwb::add40(c.ticks_floor(near), k);
      const SimTime t = c.true_time_of(target, near);
      EXPECT_EQ(c.ticks_floor(t), target) << ppm << " " << k;
      EXPECT_NE(c.ticks_floor(t - 1), target) << ppm << " " << k;
    }
  }
}

}  // namespace
}  // namespace landloc::sim

// SPDX-License-Identifier: MIT
#include "sim/uwb/dw1000_timing.hpp"

#include <gtest/gtest.h>

namespace landloc::sim {
namespace {

double airtime_us(uint32_t bytes) { return to_seconds(frame_timing(PhyConfig{}, bytes).total()) * 1e6; }

TEST(Dw1000Timing, AirtimesOfReference3) {
  // REFERENCE.md §3 (PLEN 128, SFD 8, PRF 64, 6.8 Mb/s): 12 B → 178 µs, 20 B → 187 µs, 127 B → 316 µs.
  EXPECT_NEAR(airtime_us(12), 178.0, 1.0);
  EXPECT_NEAR(airtime_us(20), 187.0, 1.0);
  EXPECT_NEAR(airtime_us(127), 316.0, 1.5);
}

TEST(Dw1000Timing, RmarkerFollowsPreambleAndSfd) {
  const FrameTiming t = frame_timing(PhyConfig{}, 12);
  EXPECT_NEAR(to_seconds(t.preamble_and_sfd) * 1e6, 136 * 1.01763, 0.01);
  PhyConfig slow;
  slow.data_rate = DataRate::Kbps110;
  slow.preamble_symbols = 1024;
  slow.sfd_symbols = 64;
  EXPECT_GT(frame_timing(slow, 12).total(), 10 * t.total());
}

}  // namespace
}  // namespace landloc::sim

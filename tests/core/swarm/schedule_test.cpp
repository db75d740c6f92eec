// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "core/swarm/tdma_schedule.hpp"

namespace landloc::swarm {
namespace {

TEST(TdmaSchedule, RoundPeriodOfThePaper) {
  TdmaSchedule s;
  EXPECT_EQ(s.round_period_us(), 48000u);  // 4 ADs × 4 MDs × 3 ms
  s.mission_drones = 8;
  EXPECT_EQ(s.round_period_us(), 96000u);
}

TEST(TdmaSchedule, EveryPairOnceAndNoSlotTwice) {
  TdmaSchedule s;
  s.mission_drones = 8;
  bool used[32] = {};
  for (uint8_t md = 0; md < 8; ++md) {
    for (uint8_t ad = 0; ad < 4; ++ad) {
      const uint32_t slot = s.slot_offset_us(ad, md) / s.slot_us;
      ASSERT_LT(slot, 32u);
      EXPECT_FALSE(used[slot]);
      used[slot] = true;
      // AD_i follows AD0's poll of the same MD by i slots.
      EXPECT_EQ(s.slot_offset_us(ad, md) - s.slot_offset_us(0, md), s.follow_delay_us(ad));
    }
  }
}

TEST(AslSchedule, StartOffsetsFollowThePaperFormulaAndNeverOverlap) {
  AslSchedule a;  // M = 4, n = 100, Δt = 4 ms
  EXPECT_EQ(a.start_offset_us(0), 0u);
  EXPECT_EQ(a.start_offset_us(1), 1u * 6 / 2 * 4000 * 100);  // 1.2 s
  EXPECT_EQ(a.start_offset_us(2), 2u * 5 / 2 * 4000 * 100);  // 2.0 s
  EXPECT_EQ(a.start_offset_us(3), 3u * 4 / 2 * 4000 * 100);  // 2.4 s
  for (uint8_t i = 0; i + 1 < 4; ++i) EXPECT_EQ(a.start_offset_us(i) + a.duration_us(i), a.start_offset_us(i + 1));
  EXPECT_EQ(a.peers_of(3), 0u);
  // 6 pairs × 100 × 4 ms: AD0 alone needs 3 pairs = 1.2 s (the paper measured 0.89 s at AD0).
  EXPECT_EQ(a.total_ranging_us(), 2'400'000u);
  EXPECT_EQ(a.duration_us(0), 1'200'000u);
}

}  // namespace
}  // namespace landloc::swarm

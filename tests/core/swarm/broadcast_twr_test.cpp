// SPDX-License-Identifier: MIT
// Broadcast DS-TWR in core alone: its frames (round trip, malformed input), its range arithmetic
// with ±20 ppm clocks and across the 40-bit wrap, and its schedule.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "core/swarm/broadcast_twr/broadcast_frames.hpp"
#include "core/swarm/broadcast_twr/broadcast_ranging.hpp"
#include "core/swarm/broadcast_twr/broadcast_schedule.hpp"
#include "core/uwb/device_time.hpp"
#include "core/uwb/frame.hpp"

namespace landloc::swarm {
namespace {

TEST(BroadcastTwrFrames, RoundTrip) {
  uint8_t buf[uwb::kMaxFrameLength + 2] = {};
  size_t n = encode_broadcast_poll(BroadcastPoll{77}, 12, buf, sizeof buf);
  ASSERT_EQ(n, 5u);
  uint8_t src = 0, dst = 0;
  BroadcastPoll p;
  EXPECT_EQ(decode_broadcast_poll(buf, n + 2, &src, &p), BroadcastDecodeStatus::Ok);
  EXPECT_EQ(src, 12);
  EXPECT_EQ(p.seq, 77);

  BroadcastResponse r;
  r.seq = 5;
  r.position_mm[0] = -2000;
  r.position_mm[2] = 30;
  r.last_seq = 4;
  r.last_range_mm = 3456;
  n = encode_broadcast_response(r, 2, 12, buf, sizeof buf);
  ASSERT_EQ(n, 14u);
  BroadcastResponse r2;
  ASSERT_EQ(decode_broadcast_response(buf, n + 2, &src, &dst, &r2), BroadcastDecodeStatus::Ok);
  EXPECT_EQ(src, 2);
  EXPECT_EQ(dst, 12);
  EXPECT_EQ(r2.position_mm[0], -2000);
  EXPECT_EQ(r2.position_mm[2], 30);
  EXPECT_EQ(r2.last_seq, 4);
  EXPECT_EQ(r2.last_range_mm, 3456);

  BroadcastFinal f;
  f.seq = 9;
  f.poll_tx = uwb::kDeviceTimeMask - 5;  // all 40 bits survive
  f.final_tx = 123456789;
  f.entry_count = 3;
  for (uint8_t i = 0; i < 3; ++i) f.entries[i] = {static_cast<uint8_t>(i + 1), uwb::kDeviceTimeMask - i};
  n = encode_broadcast_final(f, 12, buf, sizeof buf);
  ASSERT_EQ(n, 4u + 12u + 18u);
  BroadcastFinal f2;
  ASSERT_EQ(decode_broadcast_final(buf, n + 2, &src, &f2), BroadcastDecodeStatus::Ok);
  EXPECT_EQ(f2.poll_tx, f.poll_tx);
  EXPECT_EQ(f2.final_tx, f.final_tx);
  ASSERT_NE(f2.entry_for(3), nullptr);
  EXPECT_EQ(f2.entry_for(3)->resp_rx, uwb::kDeviceTimeMask - 2);
  EXPECT_EQ(f2.entry_for(4), nullptr);
  // The largest final fits a DW1000 frame.
  f.entry_count = kMaxBroadcastAnchors;
  EXPECT_LE(encode_broadcast_final(f, 12, buf, uwb::kMaxFrameLength - uwb::kFcsLength), uwb::kMaxFrameLength - uwb::kFcsLength);
  EXPECT_GT(encode_broadcast_final(f, 12, buf, uwb::kMaxFrameLength - uwb::kFcsLength), 0u);
}

TEST(BroadcastTwrFrames, MalformedInputIsRefusedNeverRead) {
  uint8_t buf[uwb::kMaxFrameLength + 2] = {};
  BroadcastPoll p;
  BroadcastResponse r;
  BroadcastFinal f;
  EXPECT_EQ(decode_broadcast_poll(nullptr, 7, nullptr, &p), BroadcastDecodeStatus::NullInput);
  size_t n = encode_broadcast_poll(BroadcastPoll{1}, 12, buf, sizeof buf);
  EXPECT_EQ(decode_broadcast_poll(buf, n + 3, nullptr, &p), BroadcastDecodeStatus::BadLength);  // a byte too many
  EXPECT_EQ(decode_broadcast_response(buf, n + 2, nullptr, nullptr, &r), BroadcastDecodeStatus::NotOurs);  // a poll
  buf[0] = 0x41;  // foreign control byte
  EXPECT_EQ(decode_broadcast_poll(buf, n + 2, nullptr, &p), BroadcastDecodeStatus::NotOurs);
  EXPECT_EQ(decode_broadcast_poll(buf, 3, nullptr, &p), BroadcastDecodeStatus::NotOurs);  // shorter than a header
  EXPECT_EQ(encode_broadcast_poll(BroadcastPoll{1}, 12, buf, 4), 0u);                    // no room

  BroadcastFinal ok;
  ok.entry_count = 2;
  n = encode_broadcast_final(ok, 12, buf, sizeof buf);
  EXPECT_EQ(decode_broadcast_final(buf, n + 1, nullptr, &f), BroadcastDecodeStatus::BadLength);  // truncated
  buf[4 + 11] = 17;  // claims more entries than a final can carry
  EXPECT_EQ(decode_broadcast_final(buf, n + 2, nullptr, &f), BroadcastDecodeStatus::TooManyEntries);
  buf[4 + 11] = 3;   // claims more than it holds
  EXPECT_EQ(decode_broadcast_final(buf, n + 2, nullptr, &f), BroadcastDecodeStatus::BadLength);
  ok.entry_count = kMaxBroadcastAnchors + 1;
  EXPECT_EQ(encode_broadcast_final(ok, 12, buf, sizeof buf), 0u);
}

// Every length and random content: each decoder returns a status, never reads past the frame
// (the buffer is exactly the frame, so ASan sees an overrun), and what it accepts re-encodes to
// the same bytes.
TEST(BroadcastTwrFrames, EveryLengthDecodesOrIsRejectedWithoutOverrun) {
  std::mt19937 rng(14);
  for (size_t len = 0; len <= uwb::kMaxFrameLength + 2; ++len) {
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<uint8_t> frame(len);
      for (uint8_t& b : frame) b = static_cast<uint8_t>(rng());
      if (len >= 4 && trial % 2 == 0) {
        frame[0] = uwb::kControlByte;
        frame[3] = static_cast<uint8_t>(kBroadcastPollType + trial % 3);
      }
      if (len >= 16 && trial % 4 == 0) frame[4 + 11] = static_cast<uint8_t>((len - 18) / 6);  // a plausible count
      const uint8_t* data = len ? frame.data() : nullptr;
      uint8_t src = 0, dst = 0, out[uwb::kMaxFrameLength];
      BroadcastPoll p;
      BroadcastResponse r;
      BroadcastFinal f;
      if (decode_broadcast_poll(data, len, &src, &p) == BroadcastDecodeStatus::Ok) {
        ASSERT_EQ(encode_broadcast_poll(p, src, out, sizeof out), len - 2);
        EXPECT_EQ(std::memcmp(out + 4, data + 4, len - 6), 0);
      }
      if (decode_broadcast_response(data, len, &src, &dst, &r) == BroadcastDecodeStatus::Ok) {
        ASSERT_EQ(encode_broadcast_response(r, src, dst, out, sizeof out), len - 2);
        EXPECT_EQ(std::memcmp(out + 4, data + 4, len - 6), 0);
      }
      if (decode_broadcast_final(data, len, &src, &f) == BroadcastDecodeStatus::Ok) {
        ASSERT_EQ(encode_broadcast_final(f, src, out, sizeof out), len - 2);
        EXPECT_EQ(std::memcmp(out + 4, data + 4, len - 6), 0);
      }
    }
  }
}

// Two crystals, a true ToF, the round's instants in each clock.
BroadcastRoundTimes round_times(double tof_s, double ppm_md, double ppm_ad, uint64_t md_start, uint64_t ad_start,
                                double resp_offset_s, double final_offset_s) {
  const auto clk = [](uint64_t start, double ppm, double t) {
    return uwb::wrap40(start + static_cast<uint64_t>(std::llround(t * uwb::kTickRateHz * (1.0 + ppm * 1e-6))));
  };
  BroadcastRoundTimes t;
  const double poll = 0.001;
  t.poll_tx = clk(md_start, ppm_md, poll);
  t.poll_rx = clk(ad_start, ppm_ad, poll + tof_s);
  t.resp_tx = clk(ad_start, ppm_ad, poll + tof_s + resp_offset_s);
  t.resp_rx = clk(md_start, ppm_md, poll + 2 * tof_s + resp_offset_s);
  t.final_tx = clk(md_start, ppm_md, poll + final_offset_s);
  t.final_rx = clk(ad_start, ppm_ad, poll + final_offset_s + tof_s);
  return t;
}

TEST(BroadcastTwrRanging, TrueDistanceWithTwentyPpmAndAcrossTheWrap) {
  const BroadcastSchedule s;
  const int64_t max_round = static_cast<int64_t>(uwb::seconds_to_ticks(s.round_us() * 1e-6));
  for (double d : {0.5, 3.0, 12.0}) {
    const double tof = d / uwb::kSpeedOfLightAirMps;
    for (uint8_t i = 0; i < s.anchors; ++i) {
      for (const uint64_t start : {uint64_t{12345}, uwb::kDeviceTimeModulus - uwb::seconds_to_ticks(0.0015)}) {
        const BroadcastRoundTimes t = round_times(tof, 20.0, -20.0, start, start + 999, s.response_offset_us(i) * 1e-6,
                                                  s.final_offset_us() * 1e-6);
        float tof_ticks = 0;
        ASSERT_TRUE(broadcast_tof_ticks(t, max_round, &tof_ticks));
        // Asymmetric DS-TWR: tick rounding and ToF·(e_A + e_B)/2 only.
        EXPECT_NEAR(uwb::ticks_to_metres(tof_ticks), d, 0.005) << "d " << d << " AD" << int(i) << " start " << start;
      }
    }
  }
}

TEST(BroadcastTwrRanging, IntervalsThatCannotBelongToOneRoundAreRefused) {
  const BroadcastSchedule s;
  const int64_t max_round = static_cast<int64_t>(uwb::seconds_to_ticks(s.round_us() * 1e-6));
  BroadcastRoundTimes t = round_times(1e-8, 0, 0, 1000, 2000, 330e-6, 1700e-6);
  float tof = 0;
  ASSERT_TRUE(broadcast_tof_ticks(t, max_round, &tof));
  BroadcastRoundTimes late = t;
  late.final_rx = uwb::add40(t.final_rx, static_cast<int64_t>(uwb::seconds_to_ticks(0.05)));  // another round's final
  EXPECT_FALSE(broadcast_tof_ticks(late, max_round, &tof));
  BroadcastRoundTimes swapped = t;
  std::swap(swapped.poll_tx, swapped.resp_rx);
  EXPECT_FALSE(broadcast_tof_ticks(swapped, max_round, &tof));
}

TEST(BroadcastTwrSchedule, RoundsAsShortAsTheAirtimesAllow) {
  BroadcastSchedule s;
  EXPECT_TRUE(s.valid());
  EXPECT_EQ(s.round_us(), 2070u);
  // 8 MDs: ≥ 240 ranges per second per MD with 4 ADs (issue 14 target).
  s.mission_drones = 8;
  EXPECT_GE(4.0 * 1e6 / s.cycle_us(), 240.0);
  // The frames' tails, REFERENCE.md §3 (12 B → 178 µs total with the 139-µs preamble).
  EXPECT_NEAR(frame_tail_us(12) + kPreambleAndSfdUs, 178.0, 2.0);
  EXPECT_NEAR(frame_tail_us(20) + kPreambleAndSfdUs, 187.0, 2.0);
  s.anchors = 0;
  EXPECT_FALSE(s.valid());
  s.anchors = kMaxBroadcastAnchors + 1;
  EXPECT_FALSE(s.valid());
  s.anchors = 4;
  s.stagger_us = 300;  // shorter than a response + the MD's turnaround + a preamble
  EXPECT_FALSE(s.valid());
}

}  // namespace
}  // namespace landloc::swarm

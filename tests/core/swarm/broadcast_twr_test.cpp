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
  r.last_db = 0xFEDCBA98u;
  r.last_rb = uwb::kDeviceTimeMask - 5;  // all 40 bits survive
  n = encode_broadcast_response(r, 2, 12, buf, sizeof buf);
  ASSERT_EQ(n, 4u + 17u);
  BroadcastResponse r2;
  ASSERT_EQ(decode_broadcast_response(buf, n + 2, &src, &dst, &r2), BroadcastDecodeStatus::Ok);
  EXPECT_EQ(src, 2);
  EXPECT_EQ(dst, 12);
  EXPECT_EQ(r2.seq, 5);
  EXPECT_EQ(r2.position_mm[0], -2000);
  EXPECT_EQ(r2.position_mm[2], 30);
  EXPECT_EQ(r2.last_seq, 4);
  EXPECT_EQ(r2.last_db, 0xFEDCBA98u);
  EXPECT_EQ(r2.last_rb, uwb::kDeviceTimeMask - 5);
}

TEST(BroadcastTwrFrames, MalformedInputIsRefusedNeverRead) {
  uint8_t buf[uwb::kMaxFrameLength + 2] = {};
  BroadcastPoll p;
  BroadcastResponse r;
  EXPECT_EQ(decode_broadcast_poll(nullptr, 7, nullptr, &p), BroadcastDecodeStatus::NullInput);
  size_t n = encode_broadcast_poll(BroadcastPoll{1}, 12, buf, sizeof buf);
  EXPECT_EQ(decode_broadcast_poll(buf, n + 3, nullptr, &p), BroadcastDecodeStatus::BadLength);  // a byte too many
  EXPECT_EQ(decode_broadcast_response(buf, n + 2, nullptr, nullptr, &r), BroadcastDecodeStatus::NotOurs);  // a poll
  buf[0] = 0x41;  // foreign control byte
  EXPECT_EQ(decode_broadcast_poll(buf, n + 2, nullptr, &p), BroadcastDecodeStatus::NotOurs);
  EXPECT_EQ(decode_broadcast_poll(buf, 3, nullptr, &p), BroadcastDecodeStatus::NotOurs);  // shorter than a header
  EXPECT_EQ(encode_broadcast_poll(BroadcastPoll{1}, 12, buf, 4), 0u);                    // no room

  BroadcastResponse ok;
  n = encode_broadcast_response(ok, 2, 12, buf, sizeof buf);
  EXPECT_EQ(decode_broadcast_response(buf, n + 1, nullptr, nullptr, &r), BroadcastDecodeStatus::BadLength);  // truncated
  EXPECT_EQ(decode_broadcast_response(buf, n + 3, nullptr, nullptr, &r), BroadcastDecodeStatus::BadLength);  // too long
  EXPECT_EQ(decode_broadcast_response(buf, n + 2, nullptr, nullptr, nullptr), BroadcastDecodeStatus::BadLength);
  EXPECT_EQ(encode_broadcast_response(ok, 2, 12, buf, n - 1), 0u);  // no room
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
        frame[3] = static_cast<uint8_t>(kBroadcastPollType + trial % 2);
      }
      const uint8_t* data = len ? frame.data() : nullptr;
      uint8_t src = 0, dst = 0, out[uwb::kMaxFrameLength];
      BroadcastPoll p;
      BroadcastResponse r;
      if (decode_broadcast_poll(data, len, &src, &p) == BroadcastDecodeStatus::Ok) {
        ASSERT_EQ(encode_broadcast_poll(p, src, out, sizeof out), len - 2);
        EXPECT_EQ(std::memcmp(out + 4, data + 4, len - 6), 0);
      }
      if (decode_broadcast_response(data, len, &src, &dst, &r) == BroadcastDecodeStatus::Ok) {
        ASSERT_EQ(encode_broadcast_response(r, src, dst, out, sizeof out), len - 2);
        EXPECT_EQ(std::memcmp(out + 4, data + 4, len - 6), 0);
      }
    }
  }
}

// Two crystals, a true ToF, one AD's round in each clock: the MD polls at 1 ms, the AD answers
// `resp_offset_s` after its RX, the MD's next poll (the final) comes `cycle_s` after the first.
// `speed_mps`: the MD moves away from the AD at that speed (the ToF grows over the cycle).
BroadcastRoundTimes round_times(double tof_s, double ppm_md, double ppm_ad, uint64_t md_start, uint64_t ad_start,
                                double resp_offset_s, double cycle_s, double speed_mps = 0.0) {
  const auto clk = [](uint64_t start, double ppm, double t) {
    return uwb::wrap40(start + static_cast<uint64_t>(std::llround(t * uwb::kTickRateHz * (1.0 + ppm * 1e-6))));
  };
  const auto tof_at = [&](double t) { return tof_s + speed_mps * (t - 0.001) / uwb::kSpeedOfLightAirMps; };
  const double poll = 0.001;
  const double poll_rx = poll + tof_at(poll);
  const double resp_tx = poll_rx + resp_offset_s;
  const double resp_rx = resp_tx + tof_at(resp_tx);
  const double next_poll = poll + cycle_s;
  const double next_rx = next_poll + tof_at(next_poll);
  BroadcastRoundTimes t;
  t.poll_tx = clk(md_start, ppm_md, poll);
  t.resp_rx = clk(md_start, ppm_md, resp_rx);
  t.next_poll_tx = clk(md_start, ppm_md, next_poll);
  t.db = static_cast<uint32_t>(uwb::diff40(clk(ad_start, ppm_ad, resp_tx), clk(ad_start, ppm_ad, poll_rx)));
  t.rb = static_cast<uint64_t>(uwb::diff40(clk(ad_start, ppm_ad, next_rx), clk(ad_start, ppm_ad, resp_tx)));
  return t;
}

int64_t ticks_of(double s) { return static_cast<int64_t>(uwb::seconds_to_ticks(s)); }

TEST(BroadcastTwrRanging, TrueDistanceWithTwentyPpmAndAcrossTheWrap) {
  BroadcastSchedule s;
  for (const uint8_t mds : {uint8_t{1}, uint8_t{8}, uint8_t{128}}) {  // the final one round (1 MD) to ≈ 220 ms (128 MDs, beyond 32 bits) later
    s.mission_drones = mds;
    for (double d : {0.5, 3.0, 12.0}) {
      const double tof = d / uwb::kSpeedOfLightAirMps;
      for (uint8_t i = 0; i < s.anchors; ++i) {
        for (const uint64_t start : {uint64_t{12345}, uwb::kDeviceTimeModulus - uwb::seconds_to_ticks(0.0015)}) {
          const BroadcastRoundTimes t =
              round_times(tof, 20.0, -20.0, start, start + 999, s.response_offset_us(i) * 1e-6, s.cycle_us() * 1e-6);
          float tof_ticks = 0;
          ASSERT_TRUE(broadcast_tof_ticks(t, ticks_of(s.round_us() * 1e-6), ticks_of(2 * s.cycle_us() * 1e-6), &tof_ticks))
              << int(mds) << " MDs";
          // Asymmetric DS-TWR: tick rounding and ToF·(e_A + e_B)/2 only, however long the cycle.
          EXPECT_NEAR(uwb::ticks_to_metres(tof_ticks), d, 0.005) << "d " << d << " AD" << int(i) << " start " << start << " " << int(mds);
        }
      }
    }
  }
}

// The range is that of the poll and the response, not smeared over the cycle: a drone flying away
// at 1 m/s over a 220-ms cycle (128 MDs) moves 22 cm, the range moves < 1 cm from the first
// instants' distance.
TEST(BroadcastTwrRanging, ALongCycleRangesThePollAndTheResponseNotTheFinal) {
  BroadcastSchedule s;
  s.mission_drones = 128;
  const double d = 3.0;
  const BroadcastRoundTimes t = round_times(d / uwb::kSpeedOfLightAirMps, 20.0, -20.0, 1000, 5000,
                                            s.response_offset_us(3) * 1e-6, s.cycle_us() * 1e-6, 1.0);
  float tof = 0;
  ASSERT_TRUE(broadcast_tof_ticks(t, ticks_of(s.round_us() * 1e-6), ticks_of(2 * s.cycle_us() * 1e-6), &tof));
  EXPECT_NEAR(uwb::ticks_to_metres(tof), d, 0.01);
}

TEST(BroadcastTwrRanging, IntervalsThatCannotBelongToOneRoundAreRefused) {
  const BroadcastSchedule s;
  const int64_t max_reply = ticks_of(s.round_us() * 1e-6), max_cycle = ticks_of(2 * s.cycle_us() * 1e-6);
  const BroadcastRoundTimes t = round_times(1e-8, 0, 0, 1000, 2000, 330e-6, s.cycle_us() * 1e-6);
  float tof = 0;
  ASSERT_TRUE(broadcast_tof_ticks(t, max_reply, max_cycle, &tof));
  BroadcastRoundTimes late = t;
  late.rb += static_cast<uint64_t>(ticks_of(0.0003));  // Rb of another poll (a forged one 300 µs off)
  EXPECT_FALSE(broadcast_tof_ticks(late, max_reply, max_cycle, &tof));
  BroadcastRoundTimes long_cycle = t;
  long_cycle.next_poll_tx = uwb::add40(t.poll_tx, ticks_of(3 * s.cycle_us() * 1e-6));  // a skipped round
  long_cycle.rb += static_cast<uint64_t>(ticks_of(2 * s.cycle_us() * 1e-6));
  EXPECT_FALSE(broadcast_tof_ticks(long_cycle, max_reply, max_cycle, &tof));
  BroadcastRoundTimes swapped = t;
  std::swap(swapped.poll_tx, swapped.resp_rx);
  EXPECT_FALSE(broadcast_tof_ticks(swapped, max_reply, max_cycle, &tof));
  BroadcastRoundTimes none = t;
  none.rb = 0;
  EXPECT_FALSE(broadcast_tof_ticks(none, max_reply, max_cycle, &tof));
  EXPECT_FALSE(broadcast_tof_ticks(t, max_reply, int64_t{1} << 37, &tof));  // beyond the 64-bit products' bound
  EXPECT_FALSE(broadcast_tof_ticks(t, max_reply, max_cycle, nullptr));
}

TEST(BroadcastTwrSchedule, RoundsAsShortAsTheAirtimesAllow) {
  BroadcastSchedule s;
  EXPECT_TRUE(s.valid());
  EXPECT_EQ(s.round_us(), 1710u);
  // 8 MDs: ≥ 240 ranges per second per MD with 4 ADs (issue 14 target), with the margin for the
  // four frames a range needs at 1 % loss each (0.99⁴ = 0.96).
  s.mission_drones = 8;
  EXPECT_GE(0.96 * 4.0 * 1e6 / s.cycle_us(), 240.0);
  // The frames' tails, REFERENCE.md §3 (12 B → 178 µs total with the 139-µs preamble).
  EXPECT_NEAR(frame_tail_us(12) + kPreambleAndSfdUs, 178.0, 2.0);
  EXPECT_NEAR(frame_tail_us(20) + kPreambleAndSfdUs, 187.0, 2.0);
  // Each gap: the frame before it ends, the worst turnaround (150 µs), the next preamble.
  const uint32_t response_bytes = uwb::kMinFrameLength + kBroadcastResponsePayload;
  EXPECT_LE(frame_tail_us(uwb::kMinFrameLength + kBroadcastPollPayload) + 150u + kPreambleAndSfdUs, s.reply_us);
  EXPECT_LE(frame_tail_us(response_bytes) + 150u + kPreambleAndSfdUs, s.stagger_us);
  EXPECT_LE(frame_tail_us(response_bytes) + 150u + kPreambleAndSfdUs, s.after_last_us);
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

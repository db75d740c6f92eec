// SPDX-License-Identifier: MIT
// Authenticated broadcast DS-TWR (core/swarm/broadcast_twr/broadcast_auth.hpp, issue 18): a sealed
// response and poll open to what was sent; forged, replayed, unsealed and altered ones are
// rejected by reason; without security nothing changes; the sealed frames fit the sealed schedule.
#include "core/swarm/broadcast_twr/broadcast_auth.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "core/swarm/broadcast_twr/broadcast_frames.hpp"
#include "core/swarm/broadcast_twr/broadcast_schedule.hpp"

namespace landloc::swarm {
namespace {

const uint8_t kKey[16] = {0x2b, 0x7e, 0x15, 0x16, 0x28, 0xae, 0xd2, 0xa6, 0xab, 0xf7, 0x15, 0x88, 0x09, 0xcf, 0x4f, 0x3c};
const uint8_t kWrongKey[16] = {9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9};

std::vector<uint8_t> response_on_air(uint8_t seq, uwb::FrameAuth* auth) {
  BroadcastResponse r;
  r.seq = seq;
  r.position_mm[0] = 1500;
  r.position_mm[1] = -2000;
  r.last_seq = static_cast<uint8_t>(seq - 1);
  r.last_db = 4321;
  r.last_rb = 0xFFFFFFFF01ull;
  std::vector<uint8_t> b(uwb::kMaxFrameLength, 0);
  const size_t n = seal_broadcast(auth, b.data(), encode_broadcast_response(r, 2, 11, b.data(), b.size()), b.size());
  b.resize(n == 0 ? 0 : n + uwb::kFcsLength);
  return b;
}

uint32_t rejected(const uwb::FrameAuth& a, uwb::AuthReject r) { return a.counters().rejected[static_cast<int>(r)]; }

TEST(BroadcastAuth, SealedResponseOpensToWhatWasSentAndReplaysAreRejected) {
  uwb::FrameAuth ad, md;
  ad.set_key(kKey, 1);
  md.set_key(kKey, 1);
  std::vector<uint8_t> first;
  for (uint8_t seq = 1; seq < 4; ++seq) {
    const auto air = response_on_air(seq, &ad);
    if (seq == 1) first = air;
    ASSERT_EQ(air.size(), uwb::kMinFrameLength + kBroadcastResponsePayload + uwb::kAuthTrailerLength);
    EXPECT_EQ(air[3], kBroadcastResponseType | uwb::kAuthFlag);
    uint8_t plain[uwb::kMaxFrameLength];
    size_t n = 0;
    ASSERT_EQ(open_broadcast(&md, kBroadcastResponseType, air.data(), air.size(), plain, &n), BroadcastOpen::Ok);
    BroadcastResponse got;
    uint8_t src = 0, dst = 0;
    ASSERT_EQ(decode_broadcast_response(plain, n, &src, &dst, &got), BroadcastDecodeStatus::Ok);
    EXPECT_EQ(src, 2);
    EXPECT_EQ(dst, 11);
    EXPECT_EQ(got.seq, seq);
    EXPECT_EQ(got.position_mm[1], -2000);
    EXPECT_EQ(got.last_db, 4321u);
    EXPECT_EQ(got.last_rb, 0xFFFFFFFF01ull);
  }
  uint8_t plain[uwb::kMaxFrameLength];
  size_t n = 0;
  EXPECT_EQ(open_broadcast(&md, kBroadcastResponseType, first.data(), first.size(), plain, &n), BroadcastOpen::Rejected);
  EXPECT_EQ(rejected(md, uwb::AuthReject::Replay), 1u);
  // A forger without the key: bad MAC; the same content unsealed: missing tag; one byte altered: bad MAC.
  uwb::FrameAuth forger;
  forger.set_key(kWrongKey, 7);
  const auto forged = response_on_air(9, &forger);
  EXPECT_EQ(open_broadcast(&md, kBroadcastResponseType, forged.data(), forged.size(), plain, &n), BroadcastOpen::Rejected);
  const auto unsealed = response_on_air(10, nullptr);
  EXPECT_EQ(open_broadcast(&md, kBroadcastResponseType, unsealed.data(), unsealed.size(), plain, &n), BroadcastOpen::Rejected);
  auto altered = response_on_air(11, &ad);
  altered[6] ^= 0x01;  // the position
  EXPECT_EQ(open_broadcast(&md, kBroadcastResponseType, altered.data(), altered.size(), plain, &n), BroadcastOpen::Rejected);
  EXPECT_EQ(rejected(md, uwb::AuthReject::BadMac), 2u);
  EXPECT_EQ(rejected(md, uwb::AuthReject::MissingTag), 1u);
  EXPECT_EQ(md.counters().accepted, 3u);
  // Another type is not ours, flagged or not, and is not counted.
  EXPECT_EQ(open_broadcast(&md, kBroadcastPollType, first.data(), first.size(), plain, &n), BroadcastOpen::NotOurs);
  EXPECT_EQ(md.counters().total_rejected(), 4u);
}

TEST(BroadcastAuth, SealedPollOpensOnceAndWithoutSecurityNothingChanges) {
  uwb::FrameAuth md, ad;
  md.set_key(kKey, 3);
  ad.set_key(kKey, 1);
  uint8_t bytes[uwb::kMaxFrameLength] = {};
  const size_t plain_n = encode_broadcast_poll(BroadcastPoll{7}, 10, bytes, sizeof bytes);
  const size_t n = seal_broadcast(&md, bytes, plain_n, sizeof bytes);
  ASSERT_EQ(n, plain_n + uwb::kAuthTrailerLength);
  uint8_t plain[uwb::kMaxFrameLength];
  size_t pn = 0;
  ASSERT_EQ(open_broadcast(&ad, kBroadcastPollType, bytes, n + uwb::kFcsLength, plain, &pn), BroadcastOpen::Ok);
  BroadcastPoll got;
  uint8_t src = 0;
  ASSERT_EQ(decode_broadcast_poll(plain, pn, &src, &got), BroadcastDecodeStatus::Ok);
  EXPECT_EQ(src, 10);
  EXPECT_EQ(got.seq, 7);
  // The same poll again (a replay, e.g. one sent ahead of the MD's next): rejected.
  EXPECT_EQ(open_broadcast(&ad, kBroadcastPollType, bytes, n + uwb::kFcsLength, plain, &pn), BroadcastOpen::Rejected);
  EXPECT_EQ(ad.counters().rejected[static_cast<int>(uwb::AuthReject::Replay)], 1u);
  // Security off: the plain frame passes as it is, a sealed one is another system's frame.
  uint8_t p2[uwb::kMaxFrameLength] = {};
  EXPECT_EQ(seal_broadcast(nullptr, p2, encode_broadcast_poll(BroadcastPoll{7}, 10, p2, sizeof p2), sizeof p2), plain_n);
  EXPECT_EQ(open_broadcast(nullptr, kBroadcastPollType, p2, plain_n + uwb::kFcsLength, plain, &pn), BroadcastOpen::Ok);
  EXPECT_EQ(pn, plain_n + uwb::kFcsLength);
  EXPECT_EQ(open_broadcast(nullptr, kBroadcastPollType, bytes, n + uwb::kFcsLength, plain, &pn), BroadcastOpen::NotOurs);
  // A plain poll to a secured AD: missing tag. Truncated: flagged but shorter than the trailer.
  EXPECT_EQ(open_broadcast(&ad, kBroadcastPollType, p2, plain_n + uwb::kFcsLength, plain, &pn), BroadcastOpen::Rejected);
  EXPECT_EQ(ad.counters().rejected[static_cast<int>(uwb::AuthReject::MissingTag)], 1u);
  EXPECT_EQ(open_broadcast(&ad, kBroadcastPollType, bytes, uwb::kMinFrameLength + 3, plain, &pn), BroadcastOpen::Rejected);
  EXPECT_EQ(ad.counters().rejected[static_cast<int>(uwb::AuthReject::Truncated)], 1u);
}

// The airtime and MCU budget of broadcast_schedule.hpp with security on: the sealed poll ends, the
// AD's turnaround, the poll's verification, the response's seal and its 139-µs programming fit the
// reply; the sealed response (35 B), the 150-µs turnaround and the next preamble fit the stagger
// and the gap to the next poll; the schedule grows only with security, ≤ 10 % (issue 18).
TEST(BroadcastAuth, SealedFramesFitTheSealedScheduleWhichGrowsOnlyWithSecurity) {
  const BroadcastSchedule plain{};
  const BroadcastSchedule sealed = sealed_broadcast_schedule(plain);
  ASSERT_TRUE(sealed.valid());
  // mcu_instructions at 168 MHz: frame_verify_poll 4 606 (28 µs), a 2-block response ≈ 8 700 (52 µs).
  constexpr uint32_t kTurnaroundUs = 150, kPollVerifyUs = 28, kResponseMacUs = 52;
  const uint32_t response_bytes = broadcast_air_bytes(uwb::kMinFrameLength + kBroadcastResponsePayload, true);
  const uint32_t poll_bytes = broadcast_air_bytes(uwb::kMinFrameLength + kBroadcastPollPayload, true);
  EXPECT_EQ(response_bytes, 35u);
  EXPECT_EQ(poll_bytes, 19u);
  // A response's MAC input (header + payload + freshness) is two AES blocks, a poll's one.
  EXPECT_LE(uwb::kHeaderLength + kBroadcastResponsePayload + uwb::kFreshnessLength, 32u);
  EXPECT_LE(uwb::kHeaderLength + kBroadcastPollPayload + uwb::kFreshnessLength, 16u);
  EXPECT_LE(frame_tail_us(response_bytes) + kTurnaroundUs + kPreambleAndSfdUs, sealed.stagger_us);
  EXPECT_GT(frame_tail_us(response_bytes) + kTurnaroundUs + kPreambleAndSfdUs, plain.stagger_us);  // it had to grow
  EXPECT_LE(frame_tail_us(response_bytes) + kTurnaroundUs + kPreambleAndSfdUs, sealed.after_last_us);
  EXPECT_LE(frame_tail_us(poll_bytes) + kTurnaroundUs + kPollVerifyUs + kResponseMacUs + kPreambleAndSfdUs, sealed.reply_us);
  EXPECT_EQ(plain.round_us(), 1710u);
  EXPECT_EQ(sealed.round_us(), 1840u);  // +7.6 %: 272 instead of 292 ranges/s per MD at 8 MDs
  EXPECT_LE(sealed.round_us(), plain.round_us() * 1.10);
  for (const uint8_t m : {uint8_t{3}, uint8_t{8}, uint8_t{16}}) {  // (with 1 or 2 ADs the fixed reply dominates: +15 %, +11 %)
    BroadcastSchedule p = plain;
    p.anchors = m;
    EXPECT_LE(sealed_broadcast_schedule(p).round_us(), p.round_us() * 1.10) << int(m) << " ADs";
  }
  EXPECT_EQ(sealed_broadcast_schedule(sealed).round_us(), sealed.round_us());
}

}  // namespace
}  // namespace landloc::swarm

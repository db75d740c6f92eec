// SPDX-License-Identifier: MIT
#include "core/swarm/beacon/beacon_frame.hpp"

#include <gtest/gtest.h>

#include "core/uwb/device_time.hpp"
#include "core/uwb/ranging/twr_payloads.hpp"

namespace landloc::swarm {
namespace {

Beacon full_beacon(uint8_t entries) {
  Beacon b;
  b.seq = 250;
  b.tx_timestamp = uwb::kDeviceTimeMask - 3;  // just before the 40-bit wrap
  const float p[3] = {-2.0f, 1.9994f, 0.031f};
  uwb::position_to_mm(p, b.position_mm);
  b.entry_count = entries;
  for (uint8_t i = 0; i < entries; ++i) {
    b.entries[i].peer_id = static_cast<uint8_t>(i + 1);
    b.entries[i].peer_seq = static_cast<uint8_t>(7 * i);
    b.entries[i].rx_timestamp = (uint64_t{0x9876543210} + i * 1000003ull) & uwb::kDeviceTimeMask;
  }
  return b;
}

TEST(BeaconFrame, RoundTripsAsAUslFrame) {
  for (uint8_t n : {uint8_t{0}, uint8_t{3}, kMaxBeaconPeers}) {
    const Beacon b = full_beacon(n);
    uint8_t bytes[uwb::kMaxFrameLength] = {};
    const size_t len = encode_beacon(b, 2, bytes, sizeof bytes);
    ASSERT_EQ(len, uwb::kHeaderLength + beacon_payload_length(n));
    // A USL frame for everyone: the generic header decodes (0x08 is outside FrameType, so as an
    // unknown type: a TWR node drops it without touching its payload).
    EXPECT_EQ(bytes[0], uwb::kControlByte);
    EXPECT_EQ(bytes[2], uwb::kBroadcastId);
    uwb::Frame g;
    EXPECT_EQ(uwb::decode_frame(bytes, len + uwb::kFcsLength, &g), uwb::DecodeStatus::UnknownType);
    Beacon c;
    uint8_t src = 0;
    ASSERT_EQ(decode_beacon(bytes, len + uwb::kFcsLength, &src, &c), BeaconDecodeStatus::Ok);
    EXPECT_EQ(src, 2);
    EXPECT_EQ(c.seq, b.seq);
    EXPECT_EQ(c.tx_timestamp, b.tx_timestamp);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(c.position_mm[k], b.position_mm[k]);
    ASSERT_EQ(c.entry_count, n);
    for (uint8_t i = 0; i < n; ++i) {
      EXPECT_EQ(c.entries[i].peer_id, b.entries[i].peer_id);
      EXPECT_EQ(c.entries[i].peer_seq, b.entries[i].peer_seq);
      EXPECT_EQ(c.entries[i].rx_timestamp, b.entries[i].rx_timestamp);
      EXPECT_EQ(c.entry_for(b.entries[i].peer_id), &c.entries[i]);
    }
  }
  EXPECT_EQ(beacon_payload_length(kMaxBeaconPeers), 118u);  // fits the USL's 121
}

TEST(BeaconFrame, PositionsTravelAsMillimetres) {
  int16_t mm[3];
  const float p[3] = {1.2345f, -0.0004f, -32.7f};
  ASSERT_TRUE(uwb::position_to_mm(p, mm));
  float back[3];
  position_from_mm(mm, back);
  EXPECT_NEAR(back[0], 1.235f, 1e-6f);
  EXPECT_EQ(back[1], 0.0f);
  EXPECT_NEAR(back[2], -32.7f, 1e-4f);
}

TEST(BeaconFrame, MalformedBeaconsAreRejectedByName) {
  uint8_t bytes[uwb::kMaxFrameLength + 1] = {};
  const size_t len = encode_beacon(full_beacon(3), 1, bytes, sizeof bytes);
  const size_t rx_len = len + uwb::kFcsLength;
  Beacon out;
  uint8_t src = 0;
  EXPECT_EQ(decode_beacon(nullptr, rx_len, &src, &out), BeaconDecodeStatus::NullInput);
  EXPECT_EQ(decode_beacon(bytes, rx_len, &src, nullptr), BeaconDecodeStatus::NullInput);
  EXPECT_EQ(decode_beacon(bytes, rx_len, nullptr, &out), BeaconDecodeStatus::NullInput);
  EXPECT_EQ(decode_beacon(bytes, 5, &src, &out), BeaconDecodeStatus::BadLength);
  EXPECT_EQ(decode_beacon(bytes, uwb::kMinFrameLength + 12, &src, &out), BeaconDecodeStatus::BadLength);
  EXPECT_EQ(decode_beacon(bytes, rx_len - 1, &src, &out), BeaconDecodeStatus::BadLength);
  EXPECT_EQ(decode_beacon(bytes, rx_len + 1, &src, &out), BeaconDecodeStatus::BadLength);
  EXPECT_EQ(decode_beacon(bytes, uwb::kMaxFrameLength + 1, &src, &out), BeaconDecodeStatus::BadLength);
  bytes[0] = 0x41;
  EXPECT_EQ(decode_beacon(bytes, rx_len, &src, &out), BeaconDecodeStatus::NotABeacon);
  bytes[0] = uwb::kControlByte;
  bytes[3] = 0x07;
  EXPECT_EQ(decode_beacon(bytes, rx_len, &src, &out), BeaconDecodeStatus::NotABeacon);
  bytes[3] = kBeaconFrameType;
  bytes[uwb::kHeaderLength + 12] = kMaxBeaconPeers + 1;
  EXPECT_EQ(decode_beacon(bytes, rx_len, &src, &out), BeaconDecodeStatus::TooManyEntries);
  Beacon over = full_beacon(3);
  over.entry_count = kMaxBeaconPeers + 1;
  EXPECT_EQ(encode_beacon(over, 1, bytes, sizeof bytes), 0u);
  EXPECT_EQ(encode_beacon(full_beacon(3), 1, bytes, len - 1), 0u);
  EXPECT_STRNE(to_string(BeaconDecodeStatus::BadLength), to_string(BeaconDecodeStatus::TooManyEntries));
}

TEST(BeaconFrame, EveryLengthAndEntryCountDecodesOrIsRejectedWithoutOverrun) {
  uint8_t bytes[uwb::kMaxFrameLength] = {};
  ASSERT_GT(encode_beacon(full_beacon(kMaxBeaconPeers), 1, bytes, sizeof bytes), 0u);
  for (int n = 0; n <= 0xFF; ++n) {
    bytes[uwb::kHeaderLength + 12] = static_cast<uint8_t>(n);
    for (size_t len = 0; len <= uwb::kMaxFrameLength; ++len) {
      Beacon out;
      uint8_t src = 0;
      const BeaconDecodeStatus s = decode_beacon(bytes, len, &src, &out);
      const bool fits = n <= kMaxBeaconPeers && len == uwb::kMinFrameLength + beacon_payload_length(static_cast<uint8_t>(n));
      EXPECT_EQ(s == BeaconDecodeStatus::Ok, fits) << n << " " << len;
    }
  }
}

}  // namespace
}  // namespace landloc::swarm

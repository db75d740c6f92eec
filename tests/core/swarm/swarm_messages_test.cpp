// SPDX-License-Identifier: MIT
// Regressions found by fuzz/frame_decoder_fuzz.cpp: what a swarm decoder accepts must encode back
// to the same payload, also at the edges of the int16 / uint16 millimetre fields.
#include "core/swarm/swarm_messages.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace landloc::swarm {
namespace {

uwb::Frame user_message(std::initializer_list<uint8_t> payload) {
  uwb::Frame f;
  f.type = uwb::FrameType::UserMessage;
  f.payload_length = static_cast<uint8_t>(payload.size());
  std::copy(payload.begin(), payload.end(), f.payload);
  return f;
}

void expect_reencodes(const uwb::Frame& f, const uint8_t* out, uint8_t n) {
  ASSERT_EQ(n, f.payload_length);
  EXPECT_EQ(std::memcmp(out, f.payload, n), 0);
}

TEST(SwarmMessages, CoordinatesAtPlusMinus32767MmReencode) {
  // 32767 × 1e-3f lands a float step above 32.767 m; the encoder used to reject it.
  const uwb::Frame f = user_message({4, 1, 0xFF, 0x7F, 0x01, 0x80, 0x00, 0x00});  // +32767, −32767, 0 mm
  float xyz[kMaxAnchors][3];
  uint8_t count = 0;
  ASSERT_TRUE(decode_asl_coordinates(f, xyz, &count));
  ASSERT_EQ(count, 1);
  uint8_t out[uwb::kMaxPayloadLength];
  expect_reencodes(f, out, encode_asl_coordinates(xyz, count, out));
}

TEST(SwarmMessages, CoordinateMinus32768IsRejected) {
  // The fuzzer's input: no encoder writes −32768 mm (0x8000), so it marks a corrupted frame.
  const uwb::Frame f = user_message({4, 1, 0x00, 0x00, 0x00, 0x80, 0x00, 0x00});
  float xyz[kMaxAnchors][3] = {{7.0f, 7.0f, 7.0f}};
  uint8_t count = 99;
  EXPECT_FALSE(decode_asl_coordinates(f, xyz, &count));
  EXPECT_EQ(count, 99);
  EXPECT_EQ(xyz[0][0], 7.0f);
}

TEST(SwarmMessages, ReportDistanceOf65535MmReencodes) {
  const uwb::Frame f = user_message({3, 2, 2, 0, 0xFF, 0xFF, 1, 0x00, 0x00});  // 65.535 m, 0 m
  uint8_t from = 0, count = 0;
  AslPairReport pairs[kMaxAnchors];
  ASSERT_TRUE(decode_asl_report(f, &from, pairs, &count));
  ASSERT_EQ(count, 2);
  uint8_t out[uwb::kMaxPayloadLength];
  expect_reencodes(f, out, encode_asl_report(from, pairs, count, out));
}

TEST(SwarmMessages, EncodersStillRejectWhatDoesNotFit) {
  uint8_t out[uwb::kMaxPayloadLength];
  const float far[1][3] = {{32.768f, 0.0f, 0.0f}};
  EXPECT_EQ(encode_asl_coordinates(far, 1, out), 0);
  const float nan[1][3] = {{0.0f, __builtin_nanf(""), 0.0f}};
  EXPECT_EQ(encode_asl_coordinates(nan, 1, out), 0);
  const AslPairReport too_far[] = {{1, 65.536f}};
  EXPECT_EQ(encode_asl_report(0, too_far, 1, out), 0);
  const AslPairReport negative[] = {{1, -0.001f}};
  EXPECT_EQ(encode_asl_report(0, negative, 1, out), 0);
}

}  // namespace
}  // namespace landloc::swarm

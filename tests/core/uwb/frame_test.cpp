// SPDX-License-Identifier: MIT
#include "core/uwb/frame.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace landloc::uwb {
namespace {

// The radio hands over header + payload followed by its 2 FCS bytes.
std::vector<uint8_t> on_air(const Frame& f) {
  std::vector<uint8_t> b(kMaxFrameLength + 8, 0xAA);
  const size_t n = encode_frame(f, b.data(), b.size());
  b.resize(n + kFcsLength);
  return b;
}

class FrameRoundTrip : public ::testing::TestWithParam<uint8_t> {};

TEST_P(FrameRoundTrip, EveryTypeRoundTrips) {
  Frame f;
  f.src = 3;
  f.dst = 9;
  f.type = static_cast<FrameType>(GetParam());
  f.payload_length = static_cast<uint8_t>(GetParam() * 7);
  for (int i = 0; i < f.payload_length; ++i) f.payload[i] = static_cast<uint8_t>(i * 31 + 1);
  const auto bytes = on_air(f);
  ASSERT_EQ(bytes.size(), size_t{6} + f.payload_length);
  EXPECT_EQ(bytes[0], 0xDE);
  Frame g;
  ASSERT_EQ(decode_frame(bytes.data(), bytes.size(), &g), DecodeStatus::Ok);
  EXPECT_EQ(g.src, 3);
  EXPECT_EQ(g.dst, 9);
  EXPECT_EQ(g.type, f.type);
  ASSERT_EQ(g.payload_length, f.payload_length);
  for (int i = 0; i < f.payload_length; ++i) EXPECT_EQ(g.payload[i], f.payload[i]);
}
INSTANTIATE_TEST_SUITE_P(AllTypes, FrameRoundTrip, ::testing::Range<uint8_t>(1, 8));

TEST(Frame, MaximumPayloadIs121Bytes) {
  Frame f;
  f.type = FrameType::UserMessage;
  f.payload_length = kMaxPayloadLength;
  const auto bytes = on_air(f);
  EXPECT_EQ(bytes.size(), kMaxFrameLength);
  Frame g;
  EXPECT_EQ(decode_frame(bytes.data(), bytes.size(), &g), DecodeStatus::Ok);
  EXPECT_EQ(g.payload_length, 121);
  f.payload_length = 122;
  uint8_t out[200];
  EXPECT_EQ(encode_frame(f, out, sizeof out), 0u);
}

TEST(Frame, EncodeRefusesASmallBuffer) {
  Frame f;
  f.payload_length = 10;
  uint8_t out[13];
  EXPECT_EQ(encode_frame(f, out, sizeof out), 0u);
  EXPECT_EQ(encode_frame(f, nullptr, 100), 0u);
}

TEST(Frame, EachRejectionHasItsOwnCode) {
  Frame g;
  const uint8_t ok[6] = {0xDE, 1, 2, 0x07, 0, 0};
  EXPECT_EQ(decode_frame(ok, 6, &g), DecodeStatus::Ok);
  EXPECT_EQ(decode_frame(nullptr, 6, &g), DecodeStatus::NullInput);
  EXPECT_EQ(decode_frame(ok, 6, nullptr), DecodeStatus::NullInput);
  EXPECT_EQ(decode_frame(ok, 5, &g), DecodeStatus::TooShort);
  EXPECT_EQ(decode_frame(ok, 0, &g), DecodeStatus::TooShort);
  std::vector<uint8_t> big(128, 0);
  big[0] = 0xDE;
  big[3] = 0x07;
  EXPECT_EQ(decode_frame(big.data(), big.size(), &g), DecodeStatus::TooLong);
  const uint8_t foreign[6] = {0x41, 1, 2, 0x07, 0, 0};
  EXPECT_EQ(decode_frame(foreign, 6, &g), DecodeStatus::BadControlByte);
  for (uint8_t type : {uint8_t{0x00}, uint8_t{0x08}, uint8_t{0x7F}, uint8_t{0xFF}}) {
    const uint8_t unknown[6] = {0xDE, 1, 2, type, 0, 0};
    EXPECT_EQ(decode_frame(unknown, 6, &g), DecodeStatus::UnknownType) << int(type);
  }
  // Every code has its own message.
  EXPECT_STRNE(to_string(DecodeStatus::TooShort), to_string(DecodeStatus::TooLong));
  EXPECT_STRNE(to_string(DecodeStatus::BadControlByte), to_string(DecodeStatus::UnknownType));
}

TEST(Frame, DestinationFilterKeepsOwnIdAndBroadcast) {
  Frame f;
  f.dst = 4;
  EXPECT_TRUE(is_for(f, 4));
  EXPECT_FALSE(is_for(f, 5));
  f.dst = kBroadcastId;
  EXPECT_TRUE(is_for(f, 5));
}

}  // namespace
}  // namespace landloc::uwb

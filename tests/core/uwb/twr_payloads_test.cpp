// SPDX-License-Identifier: MIT
#include "core/uwb/ranging/twr_payloads.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace landloc::uwb {
namespace {

TEST(TwrPayloads, PollWithAndWithoutCoordinates) {
  Frame f;
  PollPayload p;
  p.sequence = 42;
  p.method = TwrMethod::DoubleSided4;
  encode_poll(p, &f);
  EXPECT_EQ(f.type, FrameType::RangeInit);
  EXPECT_EQ(f.payload_length, 2);
  PollPayload q;
  ASSERT_EQ(decode_poll(f, &q), PayloadStatus::Ok);
  EXPECT_EQ(q.sequence, 42);
  EXPECT_EQ(q.method, TwrMethod::DoubleSided4);
  EXPECT_FALSE(q.has_position);

  const float pos[3] = {-2.0f, 2.0f, 0.017f};
  p.has_position = true;
  ASSERT_TRUE(position_to_mm(pos, p.position_mm));
  encode_poll(p, &f);
  EXPECT_EQ(f.type, FrameType::RangeInitCoords);
  ASSERT_EQ(decode_poll(f, &q), PayloadStatus::Ok);
  EXPECT_TRUE(q.has_position);
  EXPECT_EQ(q.position_mm[0], -2000);
  EXPECT_EQ(q.position_mm[1], 2000);
  EXPECT_EQ(q.position_mm[2], 17);
  EXPECT_FALSE(q.has_version);
  EXPECT_EQ(f.payload_length, 8);
}

// Issue 15, item 4: a position that may change carries its version in a ninth byte; the 8-byte
// poll is what it was (the paper's systems), and a coordinate poll of any other length is refused.
TEST(TwrPayloads, AVersionedPositionRoundTripsAndTheOldPollIsUnchanged) {
  Frame f;
  PollPayload p;
  p.sequence = 7;
  p.has_position = true;
  p.position_mm[0] = -1234;
  p.has_version = true;
  p.version = 201;
  encode_poll(p, &f);
  EXPECT_EQ(f.type, FrameType::RangeInitCoords);
  EXPECT_EQ(f.payload_length, 9);
  PollPayload q;
  ASSERT_EQ(decode_poll(f, &q), PayloadStatus::Ok);
  EXPECT_TRUE(q.has_version);
  EXPECT_EQ(q.version, 201);
  EXPECT_EQ(q.position_mm[0], -1234);
  f.payload_length = 10;
  EXPECT_EQ(decode_poll(f, &q), PayloadStatus::WrongLength);
  // A version without a position is not sent: a plain RangeInit.
  p.has_position = false;
  encode_poll(p, &f);
  EXPECT_EQ(f.type, FrameType::RangeInit);
  EXPECT_EQ(f.payload_length, 2);
}

TEST(TwrPayloads, ResponseFinalResultRoundTrip) {
  Frame f;
  encode_response({7, 0xFFFFFFF0u, 0x00000010u}, &f);
  ResponsePayload r;
  ASSERT_EQ(decode_response(f, &r), PayloadStatus::Ok);
  EXPECT_EQ(r.sequence, 7);
  EXPECT_EQ(r.poll_rx, 0xFFFFFFF0u);
  EXPECT_EQ(r.resp_tx, 0x10u);

  encode_final({8, 1u, 2u, 0xDEADBEEFu}, true, &f);
  EXPECT_EQ(f.type, FrameType::Final4);
  FinalPayload fin;
  ASSERT_EQ(decode_final(f, &fin), PayloadStatus::Ok);
  EXPECT_EQ(fin.final_tx, 0xDEADBEEFu);
  encode_final({8, 1u, 2u, 3u}, false, &f);
  EXPECT_EQ(f.type, FrameType::Final3);

  encode_result({9, 3.25f}, &f);
  ResultPayload res;
  ASSERT_EQ(decode_result(f, &res), PayloadStatus::Ok);
  EXPECT_EQ(res.range_m, 3.25f);
}

TEST(TwrPayloads, RejectsWrongTypeLengthAndFields) {
  Frame f;
  encode_response({1, 2, 3}, &f);
  PollPayload p;
  EXPECT_EQ(decode_poll(f, &p), PayloadStatus::WrongType);
  FinalPayload fin;
  EXPECT_EQ(decode_final(f, &fin), PayloadStatus::WrongType);
  f.payload_length = 8;
  ResponsePayload r;
  EXPECT_EQ(decode_response(f, &r), PayloadStatus::WrongLength);

  encode_poll({1, TwrMethod::SingleSided, false, {0, 0, 0}}, &f);
  f.payload[1] = 3;  // no such method
  EXPECT_EQ(decode_poll(f, &p), PayloadStatus::BadField);
  f.payload_length = 8;  // RangeInit must be 2 bytes
  EXPECT_EQ(decode_poll(f, &p), PayloadStatus::WrongLength);

  encode_result({1, std::numeric_limits<float>::quiet_NaN()}, &f);
  ResultPayload res;
  EXPECT_EQ(decode_result(f, &res), PayloadStatus::BadField);
}

TEST(TwrPayloads, PositionOutsideInt16MillimetresIsRefused) {
  int16_t mm[3];
  const float ok[3] = {32.767f, -32.767f, 0.0f};
  EXPECT_TRUE(position_to_mm(ok, mm));
  const float far[3] = {40.0f, 0.0f, 0.0f};
  EXPECT_FALSE(position_to_mm(far, mm));
  const float nan[3] = {0.0f, std::numeric_limits<float>::quiet_NaN(), 0.0f};
  EXPECT_FALSE(position_to_mm(nan, mm));
}

}  // namespace
}  // namespace landloc::uwb

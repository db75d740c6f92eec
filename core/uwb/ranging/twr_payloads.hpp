// SPDX-License-Identifier: MIT
// Payloads of the ranging frames, little-endian, fixed length per type. Timestamps are the low
// 32 bits of the 40-bit device time (intervals are taken modulo 2^32).
//   RangeInit        seq, method                              2 bytes
//   RangeInitCoords  seq, method, x, y, z (int16 mm)          8 bytes
//                    … , version (uint8)                    9 bytes: a position that may change (issue 15, item 4)
//   Response         seq, poll_rx, resp_tx                    9 bytes
//   Final3 / Final4  seq, poll_tx, resp_rx, final_tx         13 bytes
//   Result4          seq, range (float32 m)                   5 bytes
#pragma once

#include <cstdint>

#include "core/uwb/frame.hpp"
#include "core/uwb/ranging/twr_types.hpp"

namespace landloc::uwb {

enum class PayloadStatus : uint8_t { Ok = 0, WrongType, WrongLength, BadField };

struct PollPayload {
  uint8_t sequence = 0;
  TwrMethod method = TwrMethod::DoubleSided3;
  bool has_position = false;
  int16_t position_mm[3] = {0, 0, 0};
  bool has_version = false;  // with a position only: which solution of a survey it is
  uint8_t version = 0;
};

struct ResponsePayload {
  uint8_t sequence = 0;
  uint32_t poll_rx = 0;
  uint32_t resp_tx = 0;
};

struct FinalPayload {
  uint8_t sequence = 0;
  uint32_t poll_tx = 0;
  uint32_t resp_rx = 0;
  uint32_t final_tx = 0;
};

struct ResultPayload {
  uint8_t sequence = 0;
  float range_m = 0.0f;
};

// Metres to the int16-millimetre field; false when outside ±32.767 m or not finite.
bool position_to_mm(const float position_m[3], int16_t out_mm[3]);

// Each encoder sets frame->type and the payload; src/dst are the caller's.
void encode_poll(const PollPayload& poll, Frame* frame);
void encode_response(const ResponsePayload& response, Frame* frame);
void encode_final(const FinalPayload& final_msg, bool report_back, Frame* frame);
void encode_result(const ResultPayload& result, Frame* frame);

PayloadStatus decode_poll(const Frame& frame, PollPayload* out);
PayloadStatus decode_response(const Frame& frame, ResponsePayload* out);
PayloadStatus decode_final(const Frame& frame, FinalPayload* out);  // Final3 or Final4
PayloadStatus decode_result(const Frame& frame, ResultPayload* out);

}  // namespace landloc::uwb

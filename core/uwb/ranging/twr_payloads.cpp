// SPDX-License-Identifier: MIT
#include "core/uwb/ranging/twr_payloads.hpp"

#include <cstring>

#include "core/uwb/wire_bytes.hpp"

namespace landloc::uwb {
namespace {

constexpr uint8_t kPollLength = 2;
constexpr uint8_t kPollCoordsLength = 8;
constexpr uint8_t kPollCoordsVersionLength = 9;
constexpr uint8_t kResponseLength = 9;
constexpr uint8_t kFinalLength = 13;
constexpr uint8_t kResultLength = 5;


}  // namespace

bool position_to_mm(const float position_m[3], int16_t out_mm[3]) {
  for (int i = 0; i < 3; ++i) {
    const float mm = position_m[i] * 1000.0f;
    // NaN fails both comparisons and is rejected too.
    if (!(mm >= -32767.0f && mm <= 32767.0f)) return false;
    out_mm[i] = static_cast<int16_t>(mm < 0.0f ? mm - 0.5f : mm + 0.5f);
  }
  return true;
}

void encode_poll(const PollPayload& poll, Frame* frame) {
  frame->type = poll.has_position ? FrameType::RangeInitCoords : FrameType::RangeInit;
  frame->payload[0] = poll.sequence;
  frame->payload[1] = static_cast<uint8_t>(poll.method);
  frame->payload_length = kPollLength;
  if (poll.has_position) {
    for (int i = 0; i < 3; ++i) put_i16(&frame->payload[2 + 2 * i], poll.position_mm[i]);
    frame->payload_length = kPollCoordsLength;
    if (poll.has_version) {
      frame->payload[8] = poll.version;
      frame->payload_length = kPollCoordsVersionLength;
    }
  }
}

void encode_response(const ResponsePayload& response, Frame* frame) {
  frame->type = FrameType::Response;
  frame->payload[0] = response.sequence;
  put_u32(&frame->payload[1], response.poll_rx);
  put_u32(&frame->payload[5], response.resp_tx);
  frame->payload_length = kResponseLength;
}

void encode_final(const FinalPayload& final_msg, bool report_back, Frame* frame) {
  frame->type = report_back ? FrameType::Final4 : FrameType::Final3;
  frame->payload[0] = final_msg.sequence;
  put_u32(&frame->payload[1], final_msg.poll_tx);
  put_u32(&frame->payload[5], final_msg.resp_rx);
  put_u32(&frame->payload[9], final_msg.final_tx);
  frame->payload_length = kFinalLength;
}

void encode_result(const ResultPayload& result, Frame* frame) {
  frame->type = FrameType::Result4;
  frame->payload[0] = result.sequence;
  uint32_t bits = 0;
  std::memcpy(&bits, &result.range_m, sizeof bits);
  put_u32(&frame->payload[1], bits);
  frame->payload_length = kResultLength;
}

PayloadStatus decode_poll(const Frame& frame, PollPayload* out) {
  const bool coords = frame.type == FrameType::RangeInitCoords;
  if (!coords && frame.type != FrameType::RangeInit) return PayloadStatus::WrongType;
  const bool versioned = coords && frame.payload_length == kPollCoordsVersionLength;
  if (frame.payload_length != (coords ? kPollCoordsLength : kPollLength) && !versioned) return PayloadStatus::WrongLength;
  if (frame.payload[1] >= kTwrMethodCount) return PayloadStatus::BadField;
  out->sequence = frame.payload[0];
  out->method = static_cast<TwrMethod>(frame.payload[1]);
  out->has_position = coords;
  for (int i = 0; i < 3; ++i) out->position_mm[i] = coords ? get_i16(&frame.payload[2 + 2 * i]) : int16_t{0};
  out->has_version = versioned;
  out->version = versioned ? frame.payload[8] : uint8_t{0};
  return PayloadStatus::Ok;
}

PayloadStatus decode_response(const Frame& frame, ResponsePayload* out) {
  if (frame.type != FrameType::Response) return PayloadStatus::WrongType;
  if (frame.payload_length != kResponseLength) return PayloadStatus::WrongLength;
  out->sequence = frame.payload[0];
  out->poll_rx = get_u32(&frame.payload[1]);
  out->resp_tx = get_u32(&frame.payload[5]);
  return PayloadStatus::Ok;
}

PayloadStatus decode_final(const Frame& frame, FinalPayload* out) {
  if (frame.type != FrameType::Final3 && frame.type != FrameType::Final4) return PayloadStatus::WrongType;
  if (frame.payload_length != kFinalLength) return PayloadStatus::WrongLength;
  out->sequence = frame.payload[0];
  out->poll_tx = get_u32(&frame.payload[1]);
  out->resp_rx = get_u32(&frame.payload[5]);
  out->final_tx = get_u32(&frame.payload[9]);
  return PayloadStatus::Ok;
}

PayloadStatus decode_result(const Frame& frame, ResultPayload* out) {
  if (frame.type != FrameType::Result4) return PayloadStatus::WrongType;
  if (frame.payload_length != kResultLength) return PayloadStatus::WrongLength;
  const uint32_t bits = get_u32(&frame.payload[1]);
  float range = 0.0f;
  std::memcpy(&range, &bits, sizeof range);
  // A NaN or infinite range is a corrupted frame, not a measurement.
  if (!(range > -1e6f && range < 1e6f)) return PayloadStatus::BadField;
  out->sequence = frame.payload[0];
  out->range_m = range;
  return PayloadStatus::Ok;
}

}  // namespace landloc::uwb

// SPDX-License-Identifier: MIT
#include "core/swarm/broadcast_twr/broadcast_frames.hpp"

#include "core/uwb/device_time.hpp"
#include "core/uwb/frame.hpp"
#include "core/uwb/wire_bytes.hpp"

namespace landloc::swarm {
namespace {

size_t header(uint8_t* out, uint8_t src, uint8_t dst, uint8_t type) {
  out[0] = uwb::kControlByte;
  out[1] = src;
  out[2] = dst;
  out[3] = type;
  return uwb::kHeaderLength;
}

// The payload of a frame of `type`: nullptr (and *status) when it is not one.
const uint8_t* payload_of(const uint8_t* data, size_t frame_length, uint8_t type, size_t* payload_length,
                          BroadcastDecodeStatus* status) {
  if (data == nullptr) {
    *status = BroadcastDecodeStatus::NullInput;
    return nullptr;
  }
  if (frame_length < uwb::kMinFrameLength || frame_length > uwb::kMaxFrameLength) {
    *status = usl_type_of(data, frame_length) == type ? BroadcastDecodeStatus::BadLength : BroadcastDecodeStatus::NotOurs;
    return nullptr;
  }
  if (data[0] != uwb::kControlByte || data[3] != type) {
    *status = BroadcastDecodeStatus::NotOurs;
    return nullptr;
  }
  *payload_length = frame_length - uwb::kMinFrameLength;
  *status = BroadcastDecodeStatus::Ok;
  return data + uwb::kHeaderLength;
}

}  // namespace

const char* to_string(BroadcastDecodeStatus status) {
  switch (status) {
    case BroadcastDecodeStatus::Ok: return "ok";
    case BroadcastDecodeStatus::NullInput: return "null input";
    case BroadcastDecodeStatus::NotOurs: return "not a frame of this type";
    case BroadcastDecodeStatus::BadLength: return "bad length";
  }
  return "?";
}

uint8_t usl_type_of(const uint8_t* data, size_t frame_length) {
  if (data == nullptr || frame_length < uwb::kMinFrameLength || data[0] != uwb::kControlByte) return 0;
  return data[3];
}

size_t encode_broadcast_poll(const BroadcastPoll& poll, uint8_t src, uint8_t* out, size_t capacity) {
  if (out == nullptr || capacity < uwb::kHeaderLength + kBroadcastPollPayload) return 0;
  size_t n = header(out, src, uwb::kBroadcastId, kBroadcastPollType);
  out[n++] = poll.seq;
  return n;
}

size_t encode_broadcast_response(const BroadcastResponse& r, uint8_t src, uint8_t dst, uint8_t* out, size_t capacity) {
  if (out == nullptr || capacity < uwb::kHeaderLength + kBroadcastResponsePayload) return 0;
  const size_t n = header(out, src, dst, kBroadcastResponseType);
  uint8_t* p = out + n;
  p[0] = r.seq;
  for (int k = 0; k < 3; ++k) uwb::put_u16(p + 1 + 2 * k, static_cast<uint16_t>(r.position_mm[k]));
  p[7] = r.last_seq;
  uwb::put_u32(p + 8, r.last_db);
  uwb::put_u40(p + 12, uwb::wrap40(r.last_rb));
  return n + kBroadcastResponsePayload;
}

BroadcastDecodeStatus decode_broadcast_poll(const uint8_t* data, size_t frame_length, uint8_t* src, BroadcastPoll* out) {
  size_t len = 0;
  BroadcastDecodeStatus s = BroadcastDecodeStatus::Ok;
  const uint8_t* p = payload_of(data, frame_length, kBroadcastPollType, &len, &s);
  if (p == nullptr) return s;
  if (len != kBroadcastPollPayload || out == nullptr) return BroadcastDecodeStatus::BadLength;
  if (src != nullptr) *src = data[1];
  out->seq = p[0];
  return BroadcastDecodeStatus::Ok;
}

BroadcastDecodeStatus decode_broadcast_response(const uint8_t* data, size_t frame_length, uint8_t* src, uint8_t* dst,
                                                BroadcastResponse* out) {
  size_t len = 0;
  BroadcastDecodeStatus s = BroadcastDecodeStatus::Ok;
  const uint8_t* p = payload_of(data, frame_length, kBroadcastResponseType, &len, &s);
  if (p == nullptr) return s;
  if (len != kBroadcastResponsePayload || out == nullptr) return BroadcastDecodeStatus::BadLength;
  if (src != nullptr) *src = data[1];
  if (dst != nullptr) *dst = data[2];
  out->seq = p[0];
  for (int k = 0; k < 3; ++k) out->position_mm[k] = static_cast<int16_t>(uwb::get_u16(p + 1 + 2 * k));
  out->last_seq = p[7];
  out->last_db = uwb::get_u32(p + 8);
  out->last_rb = uwb::get_u40(p + 12);
  return BroadcastDecodeStatus::Ok;
}

}  // namespace landloc::swarm

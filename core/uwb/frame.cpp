// SPDX-License-Identifier: MIT
#include "core/uwb/frame.hpp"

namespace landloc::uwb {

const char* to_string(DecodeStatus status) {
  switch (status) {
    case DecodeStatus::Ok: return "ok";
    case DecodeStatus::NullInput: return "no input buffer";
    case DecodeStatus::TooShort: return "frame shorter than header + FCS (6 bytes)";
    case DecodeStatus::TooLong: return "frame longer than 127 bytes";
    case DecodeStatus::BadControlByte: return "control byte is not 0xDE (foreign frame)";
    case DecodeStatus::UnknownType: return "unknown message type";
  }
  return "invalid status";
}

DecodeStatus decode_frame(const uint8_t* data, size_t frame_length, Frame* out) {
  if (data == nullptr || out == nullptr) return DecodeStatus::NullInput;
  if (frame_length < kMinFrameLength) return DecodeStatus::TooShort;
  if (frame_length > kMaxFrameLength) return DecodeStatus::TooLong;
  if (data[0] != kControlByte) return DecodeStatus::BadControlByte;
  if (!is_known_frame_type(data[3])) return DecodeStatus::UnknownType;
  out->src = data[1];
  out->dst = data[2];
  out->type = static_cast<FrameType>(data[3]);
  const size_t n = frame_length - kMinFrameLength;
  out->payload_length = static_cast<uint8_t>(n);
  for (size_t i = 0; i < n; ++i) out->payload[i] = data[kHeaderLength + i];
  return DecodeStatus::Ok;
}

size_t encode_frame(const Frame& frame, uint8_t* out, size_t capacity) {
  const size_t n = frame.payload_length;
  if (out == nullptr || n > kMaxPayloadLength || capacity < kHeaderLength + n) return 0;
  out[0] = kControlByte;
  out[1] = frame.src;
  out[2] = frame.dst;
  out[3] = static_cast<uint8_t>(frame.type);
  for (size_t i = 0; i < n; ++i) out[kHeaderLength + i] = frame.payload[i];
  return kHeaderLength + n;
}

}  // namespace landloc::uwb

// SPDX-License-Identifier: MIT
// USL frame: 0xDE | src | dst | type | payload, followed by the 2-byte FCS the radio appends
// (paper §III-B, REFERENCE.md §2). Payload length = frame length − 6; a DW1000 frame is at most
// 127 bytes, so a payload holds at most 121.
#pragma once

#include <cstddef>
#include <cstdint>

namespace landloc::uwb {

inline constexpr uint8_t kControlByte = 0xDE;   // fixed across every USL device; filters foreign frames
inline constexpr uint8_t kBroadcastId = 0xFF;
inline constexpr size_t kHeaderLength = 4;
inline constexpr size_t kFcsLength = 2;
inline constexpr size_t kMaxFrameLength = 127;   // IEEE 802.15.4 aMaxPHYPacketSize, FCS included
inline constexpr size_t kMinFrameLength = kHeaderLength + kFcsLength;
inline constexpr size_t kMaxPayloadLength = kMaxFrameLength - kMinFrameLength;

enum class FrameType : uint8_t {
  RangeInitCoords = 0x01,  // poll carrying the sender's position (int16 mm x, y, z)
  RangeInit = 0x02,        // poll without coordinates
  Response = 0x03,         // responder's reply to a poll
  Final3 = 0x04,           // DS-TWR 3-way final: the responder computes the range
  Final4 = 0x05,           // DS-TWR 4-way final: the responder computes it and reports it back
  Result4 = 0x06,          // DS-TWR 4-way result: the range, sent back to the initiator
  UserMessage = 0x07,      // application payload (send_msg / send_msg_wait_rsp / wait_msg)
};
inline constexpr size_t kFrameTypeCount = 8;  // types are 1..7; index 0 unused

constexpr bool is_known_frame_type(uint8_t type) { return type >= 0x01 && type <= 0x07; }

struct Frame {
  uint8_t src = 0;
  uint8_t dst = 0;
  FrameType type = FrameType::UserMessage;
  uint8_t payload_length = 0;
  uint8_t payload[kMaxPayloadLength] = {};
};

enum class DecodeStatus : uint8_t {
  Ok = 0,
  NullInput,       // no buffer
  TooShort,        // fewer than 6 bytes: no room for header + FCS
  TooLong,         // more than 127 bytes
  BadControlByte,  // byte 0 is not 0xDE: a foreign frame
  UnknownType,     // type byte names no USL message
};
const char* to_string(DecodeStatus status);

// Decode a frame as the radio delivers it: `frame_length` counts the 2 FCS bytes, which are
// not interpreted (the radio has checked them). Never reads past `frame_length` − 2 bytes.
DecodeStatus decode_frame(const uint8_t* data, size_t frame_length, Frame* out);

// Write header + payload (no FCS) into `out`; returns the number of bytes written, or 0 when the
// payload is longer than 121 bytes or `capacity` is too small.
size_t encode_frame(const Frame& frame, uint8_t* out, size_t capacity);

// Destination filter: a node keeps frames sent to its id or to the broadcast id.
constexpr bool is_for(const Frame& frame, uint8_t own_id) {
  return frame.dst == own_id || frame.dst == kBroadcastId;
}

}  // namespace landloc::uwb

// SPDX-License-Identifier: MIT
// The two frames of chained broadcast DS-TWR (broadcast_schedule.hpp), USL frames 0xDE | src |
// dst | type | payload, + the 2-byte FCS. Device times are 40-bit DW1000 ticks, intervals taken
// with the wrap-safe diff40, as the beacons do.
//   Poll     MD → 0xFF   0x09: seq u8                                                   1 B
//   Response AD → MD     0x0A: seq u8 | position int16 mm x,y,z | last_seq u8 |
//                              last_db u32 | last_rb u40                               17 B
// There is no final: the MD's next poll is the final of its previous round. The response to it
// carries the AD's two intervals of that round (its own clock): Db = its response TX − the poll's
// RX, Rb = this poll's RX − that response's TX; last_seq names the round, last_rb 0 means none.
// The MD has the other two (Ra, Da) and ranges (broadcast_ranging.hpp; broadcast_initiator.hpp
// says why the MD computes).
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/swarm/broadcast_twr/broadcast_schedule.hpp"

namespace landloc::swarm {

// Types 0x09–0x0A of the 0x08–0x0F kept for scalable ranging (beacon_frame.hpp: 0x08; 0x0B was
// the unchained form's final, no longer sent). Like the beacon they stay out of uwb::FrameType:
// the broadcast roles own the radio, no Node dispatches them.
inline constexpr uint8_t kBroadcastPollType = 0x09;
inline constexpr uint8_t kBroadcastResponseType = 0x0A;
inline constexpr size_t kBroadcastPollPayload = 1;
inline constexpr size_t kBroadcastResponsePayload = 17;

struct BroadcastPoll {
  uint8_t seq = 0;
};

struct BroadcastResponse {
  uint8_t seq = 0;                  // the poll it answers
  int16_t position_mm[3] = {0, 0, 0};
  uint8_t last_seq = 0;             // the MD's round the two intervals belong to
  uint32_t last_db = 0;             // AD ticks: that round's response TX − its poll's RX
  uint64_t last_rb = 0;             // AD ticks (40 bit): this poll's RX − that response's TX; 0: none
};

enum class BroadcastDecodeStatus : uint8_t {
  Ok = 0,
  NullInput,
  NotOurs,         // not a USL frame, or another type than asked for
  BadLength,       // length does not match the type
};
const char* to_string(BroadcastDecodeStatus status);

// The USL type byte of a received frame, or 0 when it is not a USL frame of ≥ 4 bytes + FCS.
uint8_t usl_type_of(const uint8_t* data, size_t frame_length);

// Encoders write header + payload (no FCS) into `out` and return the length, 0 on a bad argument.
size_t encode_broadcast_poll(const BroadcastPoll& poll, uint8_t src, uint8_t* out, size_t capacity);
size_t encode_broadcast_response(const BroadcastResponse& r, uint8_t src, uint8_t dst, uint8_t* out, size_t capacity);

// Decoders read a frame as the radio delivers it (`frame_length` counts the FCS), never past
// frame_length − 2 bytes; `src` and `dst` receive the header's ids.
BroadcastDecodeStatus decode_broadcast_poll(const uint8_t* data, size_t frame_length, uint8_t* src, BroadcastPoll* out);
BroadcastDecodeStatus decode_broadcast_response(const uint8_t* data, size_t frame_length, uint8_t* src, uint8_t* dst,
                                                BroadcastResponse* out);

}  // namespace landloc::swarm

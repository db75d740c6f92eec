// SPDX-License-Identifier: MIT
// The three frames of broadcast DS-TWR (broadcast_schedule.hpp), USL frames 0xDE | src | dst |
// type | payload, + the 2-byte FCS. Timestamps are full 40-bit device times (5 bytes,
// little-endian), intervals taken with the wrap-safe diff40, as the beacons do.
//   Poll     MD → 0xFF   0x09: seq u8                                                  1 B
//   Response AD → MD     0x0A: seq u8 | position int16 mm x,y,z | last_seq u8 | last_range u16 mm
//                                                                                      10 B
//   Final    MD → 0xFF   0x0B: seq u8 | poll_tx 5 B | final_tx 5 B | n u8 |
//                              n × (ad id u8, resp_rx 5 B)                       12 + 6n B
// The response returns the range the AD computed from this MD's previous round (see
// broadcast_responder.hpp for why the AD computes it): last_seq names that round.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/swarm/broadcast_twr/broadcast_schedule.hpp"

namespace landloc::swarm {

// Types 0x09–0x0B of the 0x08–0x0F kept for scalable ranging (beacon_frame.hpp: 0x08). Like the
// beacon they stay out of uwb::FrameType: the broadcast roles own the radio, no Node dispatches them.
inline constexpr uint8_t kBroadcastPollType = 0x09;
inline constexpr uint8_t kBroadcastResponseType = 0x0A;
inline constexpr uint8_t kBroadcastFinalType = 0x0B;
inline constexpr size_t kBroadcastPollPayload = 1;
inline constexpr size_t kBroadcastResponsePayload = 10;
inline constexpr size_t kBroadcastFinalFixed = 12;
inline constexpr size_t kBroadcastFinalEntry = 6;
inline constexpr uint16_t kNoRangeMm = 0xFFFF;

struct BroadcastPoll {
  uint8_t seq = 0;
};

struct BroadcastResponse {
  uint8_t seq = 0;                  // the poll it answers
  int16_t position_mm[3] = {0, 0, 0};
  uint8_t last_seq = 0;             // the round last_range_mm was measured in
  uint16_t last_range_mm = kNoRangeMm;  // kNoRangeMm: no range to return
};

struct BroadcastFinalEntry {
  uint8_t ad_id = 0;
  uint64_t resp_rx = 0;  // when the MD received that AD's response, MD device time
};

struct BroadcastFinal {
  uint8_t seq = 0;
  uint64_t poll_tx = 0;
  uint64_t final_tx = 0;
  uint8_t entry_count = 0;
  BroadcastFinalEntry entries[kMaxBroadcastAnchors] = {};
  const BroadcastFinalEntry* entry_for(uint8_t ad_id) const;
};

enum class BroadcastDecodeStatus : uint8_t {
  Ok = 0,
  NullInput,
  NotOurs,         // not a USL frame, or another type than asked for
  BadLength,       // length does not match the type (or its entry count)
  TooManyEntries,
};
const char* to_string(BroadcastDecodeStatus status);

// The USL type byte of a received frame, or 0 when it is not a USL frame of ≥ 4 bytes + FCS.
uint8_t usl_type_of(const uint8_t* data, size_t frame_length);

// Encoders write header + payload (no FCS) into `out` and return the length, 0 on a bad argument.
size_t encode_broadcast_poll(const BroadcastPoll& poll, uint8_t src, uint8_t* out, size_t capacity);
size_t encode_broadcast_response(const BroadcastResponse& r, uint8_t src, uint8_t dst, uint8_t* out, size_t capacity);
size_t encode_broadcast_final(const BroadcastFinal& f, uint8_t src, uint8_t* out, size_t capacity);

// Decoders read a frame as the radio delivers it (`frame_length` counts the FCS), never past
// frame_length − 2 bytes; `src` and `dst` receive the header's ids.
BroadcastDecodeStatus decode_broadcast_poll(const uint8_t* data, size_t frame_length, uint8_t* src, BroadcastPoll* out);
BroadcastDecodeStatus decode_broadcast_response(const uint8_t* data, size_t frame_length, uint8_t* src, uint8_t* dst,
                                                BroadcastResponse* out);
BroadcastDecodeStatus decode_broadcast_final(const uint8_t* data, size_t frame_length, uint8_t* src, BroadcastFinal* out);

}  // namespace landloc::swarm

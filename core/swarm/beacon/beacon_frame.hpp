// SPDX-License-Identifier: MIT
// The beacon a landed anchor-drone broadcasts in its slot (issue 14; the "swarm ranging" idea of
// Shan et al., INFOCOM 2021: every message carries the RX times of the sender's neighbours' last
// messages). A USL frame 0xDE | src | 0xFF | 0x08 | payload, + the 2-byte FCS:
//   seq u8 | tx_timestamp 5 B | position int16 mm x, y, z | n u8 | n × (peer id u8, peer seq u8,
//   rx_timestamp 5 B)
// Timestamps are full 40-bit device times, little-endian: a receiver takes intervals with the
// wrap-safe diff40, so an exchange may span more than the 67 ms of the 32-bit low word.
// The USL's 121 payload bytes hold 15 entries (118 bytes): at most 16 anchors beacon together.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/uwb/frame.hpp"

namespace landloc::swarm {

// Type byte 0x08, the first of 0x08–0x0F kept for scalable ranging. It stays out of
// uwb::FrameType, whose values index the Node's dispatch table: beacons never go through a Node
// (the beacon roles own the radio), and a Node in TWR mode drops one as of an unknown type.
inline constexpr uint8_t kBeaconFrameType = 0x08;
inline constexpr size_t kBeaconFixedLength = 1 + 5 + 6 + 1;
inline constexpr size_t kBeaconEntryLength = 1 + 1 + 5;
inline constexpr uint8_t kMaxBeaconPeers =
    static_cast<uint8_t>((uwb::kMaxPayloadLength - kBeaconFixedLength) / kBeaconEntryLength);  // 15
inline constexpr uint8_t kMaxBeaconAnchors = kMaxBeaconPeers + 1;

struct BeaconEntry {
  uint8_t peer_id = 0;
  uint8_t peer_seq = 0;          // the sequence number of the peer's beacon heard last
  uint64_t rx_timestamp = 0;     // when it was heard, sender's device time (40 bit)
};

struct Beacon {
  uint8_t seq = 0;
  uint64_t tx_timestamp = 0;     // this beacon's own TX timestamp, sender's device time (40 bit)
  int16_t position_mm[3] = {0, 0, 0};
  uint8_t entry_count = 0;
  BeaconEntry entries[kMaxBeaconPeers] = {};

  // The entry about `peer_id`, or nullptr.
  const BeaconEntry* entry_for(uint8_t peer_id) const;
};

enum class BeaconDecodeStatus : uint8_t {
  Ok = 0,
  NullInput,      // no buffer
  NotABeacon,     // not a USL frame (control byte), or of another type
  BadLength,      // shorter than a beacon, longer than 127 bytes, or not matching its entry count
  TooManyEntries, // more entries than a beacon can carry
};
const char* to_string(BeaconDecodeStatus status);

// Payload bytes of a beacon with `entries` entries.
constexpr size_t beacon_payload_length(uint8_t entries) { return kBeaconFixedLength + size_t{entries} * kBeaconEntryLength; }

// Write the frame (header + payload, no FCS) into `out`; returns its length, or 0 when `beacon`
// has too many entries or `capacity` is too small.
size_t encode_beacon(const Beacon& beacon, uint8_t src_id, uint8_t* out, size_t capacity);
// Read a frame as the radio delivers it (`frame_length` counts the 2 FCS bytes). Never reads past
// frame_length − 2 bytes. `src_id` receives the sender's id.
BeaconDecodeStatus decode_beacon(const uint8_t* data, size_t frame_length, uint8_t* src_id, Beacon* out);

// The int16-millimetre position field back to metres (uwb::position_to_mm, twr_payloads.hpp, fills it).
void position_from_mm(const int16_t position_mm[3], float out_m[3]);

}  // namespace landloc::swarm

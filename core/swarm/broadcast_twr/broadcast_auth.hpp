// SPDX-License-Identifier: MIT
// Authenticated broadcast DS-TWR (issue 18). With frame authentication on, the two frames whose
// content the swarm trusts are sealed like the beacons (core/uwb/frame_auth.hpp: type byte |0x80,
// then epoch, counter and an 8-byte AES-CMAC tag after the payload) and verified before use:
//   - the response (0x0A): the AD's position and the range it returns are fused by the MD;
//   - the final (0x0B): its poll TX / final TX / response RX times decide the range an AD
//     computes and returns, and its entries tell each AD which response the MD heard.
// The poll (0x09) stays plain, as the TDMA RangeInit does: it carries a sequence number only, and
// its one use, the RX timestamp, is physical (a MAC cannot stop a relay or an early copy of it,
// README "Security"). A forged poll makes the ADs answer an MD that is not collecting (airtime,
// like any jammer) or re-times an MD's round; no position and no range comes of it, since a range
// needs a verified final and reaches the MD only in a verified response. Sealing it would also put
// 12 more bytes and a ≈ 27 µs verification into the AD's reply turnaround (broadcast_schedule.hpp).
// The roles own the radio (no Node), so they call these two functions with the device's FrameAuth
// (nullptr: security off, every frame plain as before).
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/uwb/frame_auth.hpp"

namespace landloc::swarm {

// `frame` (header + payload, `length` bytes, no FCS) as it goes on the air: unchanged when `auth`
// is nullptr, sealed in place otherwise. Returns the length, 0 when the seal does not fit.
size_t seal_broadcast(uwb::FrameAuth* auth, uint8_t* frame, size_t length, size_t capacity);

enum class BroadcastOpen : uint8_t {
  Ok = 0,
  NotOurs,   // another type (flagged or not), or too short: not this frame, ignored
  Rejected,  // a frame of `type` that failed authentication (by reason in auth->counters())
};

// A received frame (`frame_length` with FCS) of `type` (0x0A or 0x0B), ready for its decoder in
// `plain` (≥ frame_length bytes), `plain_length` with FCS. Without `auth` only the plain type is
// ours (a flagged one is NotOurs, as before); with it only the flagged one passes, verified (an
// unflagged one is Rejected as MissingTag).
BroadcastOpen open_broadcast(uwb::FrameAuth* auth, uint8_t type, const uint8_t* data, size_t frame_length, uint8_t* plain,
                             size_t* plain_length);

// The on-air length (with FCS) of a frame of `plain_bytes_with_fcs` when sealed or not.
constexpr uint32_t broadcast_air_bytes(uint32_t plain_bytes_with_fcs, bool sealed) {
  return plain_bytes_with_fcs + (sealed ? static_cast<uint32_t>(uwb::kAuthTrailerLength) : 0u);
}

}  // namespace landloc::swarm

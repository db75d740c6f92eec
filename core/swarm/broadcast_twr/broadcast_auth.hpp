// SPDX-License-Identifier: MIT
// Authenticated broadcast DS-TWR (issue 18). With frame authentication on, both frames of the
// chained round are sealed like the beacons (core/uwb/frame_auth.hpp: type byte |0x80, then epoch,
// counter and an 8-byte AES-CMAC tag after the payload) and verified before use:
//   - the response (0x0A): the AD's position and its two intervals (Db, Rb) decide the range the
//     MD computes and the anchor it fuses it to;
//   - the poll (0x09): it is also the final of the MD's previous round, so its RX time decides
//     the AD's Rb. Its content is a sequence number, but a forged poll sent just ahead of the
//     genuine one (the schedule is predictable) would move the AD's round and shorten the range;
//     sealed, a poll cannot be made before the MD sends it. What is left is a late copy (a relay,
//     a delayed replay of a poll the AD did not get): it lengthens ranges, which no MAC stops
//     (README "Security"). A verified poll of another MD also re-times an MD's round.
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

// A received frame (`frame_length` with FCS) of `type` (0x09 or 0x0A), ready for its decoder in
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

// SPDX-License-Identifier: MIT
// Authenticated beacons (issue 18): a beacon carries its AD's coordinates and the timestamps the
// listeners' TDoAs and the ADs' beacon ranges are made of, so with frame authentication on it is
// sealed like every trusted frame (core/uwb/frame_auth.hpp: type byte 0x08|0x80, then epoch,
// counter and an 8-byte AES-CMAC tag after the payload) and verified before anything uses it.
// Beacons never pass through a Node, so the beacon roles call these two functions with the
// device's FrameAuth (nullptr: security off, the beacon goes plain as before).
// The trailer takes 12 of the 121 payload bytes: a sealed beacon holds 13 entries, so at most
// kMaxSealedBeaconAnchors ADs beacon together with security on (16 without).
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/swarm/beacon/beacon_frame.hpp"
#include "core/uwb/frame_auth.hpp"

namespace landloc::swarm {

inline constexpr uint8_t kMaxSealedBeaconPeers =
    static_cast<uint8_t>((uwb::kMaxAuthPayloadLength - kBeaconFixedLength) / kBeaconEntryLength);  // 13
inline constexpr uint8_t kMaxSealedBeaconAnchors = kMaxSealedBeaconPeers + 1;

// encode_beacon(), then sealed when `auth` is set. Returns the length (no FCS), 0 when it does
// not fit or `auth` has no key.
size_t encode_sealed_beacon(const Beacon& beacon, uint8_t src_id, uwb::FrameAuth* auth, uint8_t* out, size_t capacity);

enum class BeaconOpen : uint8_t {
  Ok = 0,
  NotABeacon,  // another frame, or a malformed beacon: not ours, ignored
  Rejected,    // a beacon that failed authentication (counted by reason in auth->counters())
};

// decode_beacon() when `auth` is nullptr; otherwise a frame with the beacon type byte (flagged
// or not) must pass auth->open_encoded() first (an unsealed beacon is MissingTag).
BeaconOpen open_beacon(uwb::FrameAuth* auth, const uint8_t* data, size_t frame_length, uint8_t* src_id, Beacon* out);

}  // namespace landloc::swarm

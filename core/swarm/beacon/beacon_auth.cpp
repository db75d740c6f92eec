// SPDX-License-Identifier: MIT
#include "core/swarm/beacon/beacon_auth.hpp"

namespace landloc::swarm {

size_t encode_sealed_beacon(const Beacon& beacon, uint8_t src_id, uwb::FrameAuth* auth, uint8_t* out, size_t capacity) {
  const size_t n = encode_beacon(beacon, src_id, out, capacity);
  if (n == 0 || auth == nullptr) return n;
  return auth->seal_encoded(out, n, capacity);
}

BeaconOpen open_beacon(uwb::FrameAuth* auth, const uint8_t* data, size_t frame_length, uint8_t* src_id, Beacon* out) {
  if (auth == nullptr) {
    return decode_beacon(data, frame_length, src_id, out) == BeaconDecodeStatus::Ok ? BeaconOpen::Ok : BeaconOpen::NotABeacon;
  }
  if (data == nullptr || frame_length < uwb::kMinFrameLength || data[0] != uwb::kControlByte ||
      (data[3] & static_cast<uint8_t>(~uwb::kAuthFlag)) != kBeaconFrameType) {
    return BeaconOpen::NotABeacon;
  }
  uint8_t plain[uwb::kMaxFrameLength];
  size_t plain_length = 0;
  const uwb::OpenResult r = auth->open_encoded(data, frame_length, plain, &plain_length);
  if (r.status == uwb::OpenStatus::Rejected) return BeaconOpen::Rejected;
  if (r.status != uwb::OpenStatus::Ok) return BeaconOpen::NotABeacon;
  // Authentic but malformed: only a key holder could have sent it; ignored like any bad beacon.
  return decode_beacon(plain, plain_length, src_id, out) == BeaconDecodeStatus::Ok ? BeaconOpen::Ok : BeaconOpen::NotABeacon;
}

}  // namespace landloc::swarm

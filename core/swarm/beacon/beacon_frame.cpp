// SPDX-License-Identifier: MIT
#include "core/swarm/beacon/beacon_frame.hpp"

#include "core/uwb/device_time.hpp"
#include "core/uwb/wire_bytes.hpp"

namespace landloc::swarm {

const BeaconEntry* Beacon::entry_for(uint8_t peer_id) const {
  for (uint8_t i = 0; i < entry_count && i < kMaxBeaconPeers; ++i) {
    if (entries[i].peer_id == peer_id) return &entries[i];
  }
  return nullptr;
}

const char* to_string(BeaconDecodeStatus status) {
  switch (status) {
    case BeaconDecodeStatus::Ok: return "ok";
    case BeaconDecodeStatus::NullInput: return "no buffer";
    case BeaconDecodeStatus::NotABeacon: return "not a beacon";
    case BeaconDecodeStatus::BadLength: return "beacon length does not match its entry count";
    case BeaconDecodeStatus::TooManyEntries: return "beacon carries more entries than fit";
  }
  return "unknown";
}

size_t encode_beacon(const Beacon& beacon, uint8_t src_id, uint8_t* out, size_t capacity) {
  const size_t length = uwb::kHeaderLength + beacon_payload_length(beacon.entry_count);
  if (out == nullptr || beacon.entry_count > kMaxBeaconPeers || capacity < length) return 0;
  out[0] = uwb::kControlByte;
  out[1] = src_id;
  out[2] = uwb::kBroadcastId;
  out[3] = kBeaconFrameType;
  uint8_t* p = out + uwb::kHeaderLength;
  p[0] = beacon.seq;
  uwb::put_u40(p + 1, uwb::wrap40(beacon.tx_timestamp));
  for (int k = 0; k < 3; ++k) uwb::put_i16(p + 6 + 2 * k, beacon.position_mm[k]);
  p[12] = beacon.entry_count;
  p += kBeaconFixedLength;
  for (uint8_t i = 0; i < beacon.entry_count; ++i, p += kBeaconEntryLength) {
    p[0] = beacon.entries[i].peer_id;
    p[1] = beacon.entries[i].peer_seq;
    uwb::put_u40(p + 2, uwb::wrap40(beacon.entries[i].rx_timestamp));
  }
  return length;
}

BeaconDecodeStatus decode_beacon(const uint8_t* data, size_t frame_length, uint8_t* src_id, Beacon* out) {
  if (data == nullptr || out == nullptr || src_id == nullptr) return BeaconDecodeStatus::NullInput;
  if (frame_length < uwb::kMinFrameLength) return BeaconDecodeStatus::BadLength;
  if (data[0] != uwb::kControlByte || data[3] != kBeaconFrameType) return BeaconDecodeStatus::NotABeacon;
  if (frame_length > uwb::kMaxFrameLength) return BeaconDecodeStatus::BadLength;
  const size_t payload_length = frame_length - uwb::kMinFrameLength;
  if (payload_length < kBeaconFixedLength) return BeaconDecodeStatus::BadLength;
  const uint8_t* p = data + uwb::kHeaderLength;
  const uint8_t n = p[12];
  if (n > kMaxBeaconPeers) return BeaconDecodeStatus::TooManyEntries;
  if (payload_length != beacon_payload_length(n)) return BeaconDecodeStatus::BadLength;
  *src_id = data[1];
  // Five bytes hold exactly 40 bits: every decoded timestamp is a valid device time.
  out->seq = p[0];
  out->tx_timestamp = uwb::get_u40(p + 1);
  for (int k = 0; k < 3; ++k) out->position_mm[k] = uwb::get_i16(p + 6 + 2 * k);
  out->entry_count = n;
  p += kBeaconFixedLength;
  for (uint8_t i = 0; i < n; ++i, p += kBeaconEntryLength) {
    out->entries[i].peer_id = p[0];
    out->entries[i].peer_seq = p[1];
    out->entries[i].rx_timestamp = uwb::get_u40(p + 2);
  }
  return BeaconDecodeStatus::Ok;
}

void position_from_mm(const int16_t position_mm[3], float out_m[3]) {
  for (int k = 0; k < 3; ++k) out_m[k] = static_cast<float>(position_mm[k]) * 0.001f;
}

}  // namespace landloc::swarm

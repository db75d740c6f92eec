// SPDX-License-Identifier: MIT
#include "core/swarm/swarm_messages.hpp"

namespace landloc::swarm {
namespace {

bool is_kind(const uwb::Frame& f, SwarmMessage kind) {
  return f.type == uwb::FrameType::UserMessage && f.payload_length >= 1 && f.payload[0] == static_cast<uint8_t>(kind);
}
void put_u16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}
uint16_t get_u16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
// The range is checked on what rounding gives, ±32767 mm: a decoded coordinate (raw × 1e-3f) can lie
// a float step beyond ±32.767 m and must still encode (found by fuzz/frame_decoder_fuzz.cpp).
bool to_mm(float m, int16_t* out) {
  const float mm = m * 1000.0f;
  if (!(mm > -32767.5f && mm < 32767.5f)) return false;
  *out = static_cast<int16_t>(mm < 0 ? mm - 0.5f : mm + 0.5f);
  return true;
}

}  // namespace

uint8_t encode_md_count(uint8_t n, uint8_t* out) {
  out[0] = static_cast<uint8_t>(SwarmMessage::MdCount);
  out[1] = n;
  return 2;
}

uint8_t encode_asl_start(uint8_t copy, uint8_t* out) {
  out[0] = static_cast<uint8_t>(SwarmMessage::AslStart);
  out[1] = copy;
  return 2;
}

uint8_t encode_asl_report(uint8_t from, const AslPairReport* pairs, uint8_t count, uint8_t* out) {
  if (count > kMaxAnchors) return 0;
  out[0] = static_cast<uint8_t>(SwarmMessage::AslReport);
  out[1] = from;
  out[2] = count;
  for (uint8_t k = 0; k < count; ++k) {
    const float mm = pairs[k].mean_distance_m * 1000.0f;
    if (!(mm > -0.5f && mm < 65535.5f)) return 0;  // on the rounded value, as to_mm()
    out[3 + 3 * k] = pairs[k].peer;
    put_u16(&out[4 + 3 * k], static_cast<uint16_t>(mm + 0.5f));
  }
  return static_cast<uint8_t>(3 + 3 * count);
}

uint8_t encode_asl_coordinates(const float (*xyz_m)[3], uint8_t count, uint8_t* out) {
  if (count > kMaxAnchors) return 0;
  out[0] = static_cast<uint8_t>(SwarmMessage::AslCoordinates);
  out[1] = count;
  for (uint8_t k = 0; k < count; ++k) {
    for (int a = 0; a < 3; ++a) {
      int16_t mm = 0;
      if (!to_mm(xyz_m[k][a], &mm)) return 0;
      put_u16(&out[2 + 6 * k + 2 * a], static_cast<uint16_t>(mm));
    }
  }
  return static_cast<uint8_t>(2 + 6 * count);
}

bool decode_md_count(const uwb::Frame& f, uint8_t* n) {
  if (!is_kind(f, SwarmMessage::MdCount) || f.payload_length != 2 || f.payload[1] == 0) return false;
  *n = f.payload[1];
  return true;
}

bool decode_asl_start(const uwb::Frame& f, uint8_t* copy) {
  if (!is_kind(f, SwarmMessage::AslStart) || f.payload_length != 2) return false;
  *copy = f.payload[1];
  return true;
}

bool decode_asl_report(const uwb::Frame& f, uint8_t* from, AslPairReport* pairs, uint8_t* count) {
  if (!is_kind(f, SwarmMessage::AslReport) || f.payload_length < 3) return false;
  const uint8_t n = f.payload[2];
  if (n > kMaxAnchors || f.payload_length != 3 + 3 * n) return false;
  *from = f.payload[1];
  for (uint8_t k = 0; k < n; ++k) {
    pairs[k].peer = f.payload[3 + 3 * k];
    pairs[k].mean_distance_m = static_cast<float>(get_u16(&f.payload[4 + 3 * k])) * 1e-3f;
  }
  *count = n;
  return true;
}

bool decode_asl_coordinates(const uwb::Frame& f, float (*xyz_m)[3], uint8_t* count) {
  if (!is_kind(f, SwarmMessage::AslCoordinates) || f.payload_length < 2) return false;
  const uint8_t n = f.payload[1];
  if (n > kMaxAnchors || f.payload_length != 2 + 6 * n) return false;
  for (uint8_t k = 0; k < n; ++k) {
    for (int a = 0; a < 3; ++a) {
      // −32768 is the one int16 no encoder writes (the field is ±32767 mm): a corrupted frame.
      // Checked before anything is written, so a rejected frame leaves the output untouched.
      if (get_u16(&f.payload[2 + 6 * k + 2 * a]) == 0x8000u) return false;
    }
  }
  for (uint8_t k = 0; k < n; ++k) {
    for (int a = 0; a < 3; ++a) {
      xyz_m[k][a] = static_cast<float>(static_cast<int16_t>(get_u16(&f.payload[2 + 6 * k + 2 * a]))) * 1e-3f;
    }
  }
  *count = n;
  return true;
}

}  // namespace landloc::swarm

// SPDX-License-Identifier: MIT
// Little-endian fields of USL frame payloads (the DW1000 and the Loco deck put multi-byte fields
// LSB first; 40-bit device timestamps take 5 bytes). One place, so every frame encoder and
// decoder reads and writes the same way.
#pragma once

#include <cstdint>

namespace landloc::uwb {

inline void put_u16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}
inline uint16_t get_u16(const uint8_t* p) { return static_cast<uint16_t>(uint16_t{p[0]} | (uint16_t{p[1]} << 8)); }
inline void put_i16(uint8_t* p, int16_t v) { put_u16(p, static_cast<uint16_t>(v)); }
inline int16_t get_i16(const uint8_t* p) { return static_cast<int16_t>(get_u16(p)); }

inline void put_u32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
inline uint32_t get_u32(const uint8_t* p) {
  return uint32_t{p[0]} | (uint32_t{p[1]} << 8) | (uint32_t{p[2]} << 16) | (uint32_t{p[3]} << 24);
}

// A 40-bit DW1000 timestamp; bits above 40 of `v` are not written.
inline void put_u40(uint8_t* p, uint64_t v) {
  for (int i = 0; i < 5; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
inline uint64_t get_u40(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 0; i < 5; ++i) v |= uint64_t{p[i]} << (8 * i);
  return v;
}

}  // namespace landloc::uwb

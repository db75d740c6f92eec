// SPDX-License-Identifier: MIT
// Unaligned little-endian integers of 1 to 8 bytes (the uSD log's byte order, data/README §4).
#pragma once

#include <cstddef>
#include <cstdint>

namespace landloc::io {

inline uint64_t load_le(const uint8_t* p, size_t n) {
  uint64_t v = 0;
  for (size_t i = n; i-- > 0;) v = v << 8 | p[i];
  return v;
}

// Writes the low `n` bytes of `v` at `p`; returns the byte after them.
inline uint8_t* store_le(uint64_t v, uint8_t* p, size_t n) {
  for (size_t i = 0; i < n; ++i, v >>= 8) *p++ = static_cast<uint8_t>(v & 0xFFu);
  return p;
}

}  // namespace landloc::io

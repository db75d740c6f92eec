// SPDX-License-Identifier: MIT
// CRC-32 of zlib / IEEE 802.3: reflected polynomial 0xEDB88320, initial value and final XOR
// 0xFFFFFFFF (the checksum that ends a Crazyflie uSD log, data/README §4).
#pragma once

#include <cstdint>
#include <span>

namespace landloc::io {

// The CRC of `bytes`; chains like zlib: crc32(b, crc32(a)) == crc32(a followed by b).
uint32_t crc32(std::span<const uint8_t> bytes, uint32_t previous = 0);

}  // namespace landloc::io

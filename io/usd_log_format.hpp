// SPDX-License-Identifier: MIT
// Fixed sizes of the Crazyflie uSD event-log format (data/README §4).
#pragma once

#include <cstddef>
#include <cstdint>

namespace landloc::io {

inline constexpr uint8_t kUsdMagic = 0xBC;
inline constexpr size_t kUsdFixedHeaderBytes = 5;  // magic, uint16 version, uint16 event count
inline constexpr size_t kUsdIdBytes = 2;           // an event id, in a definition and a record
inline constexpr size_t kUsdCrcBytes = 4;          // the CRC-32 that ends the file
// A record's timestamp: uint64 µs in version 2, uint32 ms in version 1.
inline constexpr size_t usd_timestamp_bytes(uint16_t version) { return version == 1 ? 4 : 8; }

}  // namespace landloc::io

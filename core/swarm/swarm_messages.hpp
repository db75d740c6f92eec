// SPDX-License-Identifier: MIT
// Swarm messages ride in USL UserMessage frames; the first payload byte says which one.
//   MdCount         kind, n                                  (AD0 → all: number of mission-drones)
//   AslStart        kind, copy                               (AD0 → ADs: start; copy k of the repeats)
//   AslReport       kind, from, count, count × (peer, mean distance mm uint16)
//   AslCoordinates  kind, count, count × (x, y, z int16 mm)   (AD0 → ADs, frame of AD0)
#pragma once

#include <cstdint>

#include "core/uwb/frame.hpp"

namespace landloc::swarm {

enum class SwarmMessage : uint8_t { MdCount = 1, AslStart = 2, AslReport = 3, AslCoordinates = 4 };

inline constexpr uint8_t kMaxAnchors = 16;

struct AslPairReport {
  uint8_t peer = 0;
  float mean_distance_m = 0.0f;
};

// Encoders return the payload length written into `out` (≤ 121), 0 if it does not fit.
uint8_t encode_md_count(uint8_t n, uint8_t* out);
uint8_t encode_asl_start(uint8_t copy, uint8_t* out);
uint8_t encode_asl_report(uint8_t from, const AslPairReport* pairs, uint8_t count, uint8_t* out);
uint8_t encode_asl_coordinates(const float (*xyz_m)[3], uint8_t count, uint8_t* out);

// Decoders: false on a wrong kind, a wrong length or a value out of range.
bool decode_md_count(const uwb::Frame& f, uint8_t* n);
bool decode_asl_start(const uwb::Frame& f, uint8_t* copy);
bool decode_asl_report(const uwb::Frame& f, uint8_t* from, AslPairReport* pairs, uint8_t* count);
bool decode_asl_coordinates(const uwb::Frame& f, float (*xyz_m)[3], uint8_t* count);

}  // namespace landloc::swarm

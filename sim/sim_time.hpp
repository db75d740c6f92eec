// SPDX-License-Identifier: MIT
// Simulated time: integer picoseconds since the start of the run (2^63 ps ≈ 106 days).
#pragma once

#include <cmath>
#include <cstdint>

namespace landloc::sim {

using SimTime = int64_t;  // picoseconds

inline constexpr SimTime kPicosecondsPerSecond = 1'000'000'000'000;
constexpr SimTime from_seconds(double s) { return static_cast<SimTime>(std::llround(s * 1e12)); }
constexpr SimTime from_microseconds(double us) { return static_cast<SimTime>(std::llround(us * 1e6)); }
constexpr double to_seconds(SimTime t) { return static_cast<double>(t) * 1e-12; }

}  // namespace landloc::sim

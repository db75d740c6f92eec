// SPDX-License-Identifier: MIT
// DW1000 device time: a 40-bit counter of 1/(128 * 499.2 MHz) ticks (REFERENCE.md §3).
#pragma once

#include <cstdint>

namespace landloc::uwb {

// 128 * 499.2 MHz: the DW1000 timestamp clock (≈ 15.65 ps per tick).
inline constexpr double kTickRateHz = 128.0 * 499.2e6;
inline constexpr double kTickSeconds = 1.0 / kTickRateHz;
inline constexpr float kTickSecondsF = static_cast<float>(kTickSeconds);

// Speed of light in air (the constant that reproduces MILUV's ranges, data/README §6).
inline constexpr double kSpeedOfLightAirMps = 299702547.0;
inline constexpr float kMetresPerTickF = static_cast<float>(kSpeedOfLightAirMps * kTickSeconds);

inline constexpr int kDeviceTimeBits = 40;
inline constexpr uint64_t kDeviceTimeMask = (uint64_t{1} << kDeviceTimeBits) - 1;
inline constexpr uint64_t kDeviceTimeModulus = uint64_t{1} << kDeviceTimeBits;

// Delayed TX/RX ignore the low 9 bits of the programmed time: 512-tick (8.0 ns) steps.
inline constexpr uint64_t kDelayedTxGranularityTicks = 512;
inline constexpr uint64_t kDelayedTxLowMask = kDelayedTxGranularityTicks - 1;

// One "UWB microsecond" (uus) = 65536 ticks ≈ 1.026 µs: the unit of DW1000 delays and timeouts.
inline constexpr uint64_t kTicksPerUus = 65536;

constexpr uint64_t wrap40(uint64_t ticks) { return ticks & kDeviceTimeMask; }

// t + delta on the 40-bit circle; delta may be negative.
constexpr uint64_t add40(uint64_t ticks, int64_t delta_ticks) {
  return wrap40(ticks + static_cast<uint64_t>(delta_ticks));
}

// Signed difference later − earlier on the 40-bit circle, in [−2^39, 2^39).
// Correct as long as the two instants are less than ≈ 8.6 s apart.
constexpr int64_t diff40(uint64_t later, uint64_t earlier) {
  const uint64_t d = wrap40(later - earlier);
  return d >= (kDeviceTimeModulus >> 1) ? static_cast<int64_t>(d) - static_cast<int64_t>(kDeviceTimeModulus)
                                        : static_cast<int64_t>(d);
}

// Frames carry the low 32 bits of a timestamp; intervals are taken modulo 2^32 (67.2 ms), which
// is right for any interval shorter than that, across a wrap of either counter.
constexpr uint32_t low32(uint64_t ticks) { return static_cast<uint32_t>(ticks & 0xFFFFFFFFu); }
constexpr uint32_t interval32(uint32_t later, uint32_t earlier) { return later - earlier; }

// The instant a delayed TX really happens: the programmed time with its low 9 bits cleared.
constexpr uint64_t delayed_tx_instant(uint64_t programmed_ticks) {
  return wrap40(programmed_ticks & ~kDelayedTxLowMask);
}

// The TX timestamp the DW1000 will report for a delayed TX: truncated time + TX antenna delay.
// A responder embeds this value in the frame it is about to send, so it must be exact.
constexpr uint64_t predicted_tx_timestamp(uint64_t programmed_ticks, uint16_t tx_antenna_delay_ticks) {
  return wrap40(delayed_tx_instant(programmed_ticks) + tx_antenna_delay_ticks);
}

constexpr uint64_t uus_to_ticks(uint32_t uus) { return uint64_t{uus} * kTicksPerUus; }

constexpr float ticks_to_seconds(float ticks) { return ticks * kTickSecondsF; }
constexpr float ticks_to_metres(float ticks) { return ticks * kMetresPerTickF; }

// Nearest whole tick count of a non-negative duration in seconds.
constexpr uint64_t seconds_to_ticks(double seconds) {
  return static_cast<uint64_t>(seconds * kTickRateHz + 0.5);
}

}  // namespace landloc::uwb

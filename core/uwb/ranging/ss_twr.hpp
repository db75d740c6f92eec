// SPDX-License-Identifier: MIT
// Single-sided TWR: poll (A→B), response (B→A) carrying B's reply interval.
//   ToF = (Ra − Db) / 2,  Ra = resp_rx − poll_tx (A's clock), Db = resp_tx − poll_rx (B's clock).
// Uncorrected, a relative clock error e between the two crystals biases ToF by ≈ ½·Db·e
// (REFERENCE.md §3: 20 ppm over 330 µs ≈ 1 m). With the receiver's carrier-integrator estimate
// o = (f_B − f_A)/f_A, B's interval converts to A's clock as Db / (1 + o).
#pragma once

#include <cstdint>

namespace landloc::uwb {

// ToF in ticks of the initiator's clock. `clock_offset_ppm` is o in ppm (0 disables the
// correction). Intervals are 32-bit modular differences, so either counter may have wrapped.
// Returns false when the intervals cannot belong to one exchange (|Ra − Db| ≥ 2^29 ticks).
inline bool ss_twr_tof_ticks(uint32_t round_a, uint32_t reply_b, float clock_offset_ppm, float* tof_ticks) {
  const int64_t x = static_cast<int64_t>(round_a) - static_cast<int64_t>(reply_b);
  if (x >= (int64_t{1} << 29) || x <= -(int64_t{1} << 29) || tof_ticks == nullptr) return false;
  const float o = clock_offset_ppm * 1e-6f;
  const float correction = static_cast<float>(reply_b) * (o / (1.0f + o));
  *tof_ticks = 0.5f * (static_cast<float>(x) + correction);
  return true;
}

}  // namespace landloc::uwb
